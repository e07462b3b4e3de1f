#include "pdbt/sim/spawn.hpp"

#include <cmath>

#include "geometry.hpp"
#include "pdbt/sim/rng.hpp"

namespace pdbt::sim {

namespace {
constexpr std::uint64_t kPlacementStream = 1;
constexpr int kPlacementAttempts = 64;

bool in_convex(const std::vector<Vec2>& poly, Vec2 p) {
  int sign = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    double c = cross(sub(poly[(i + 1) % poly.size()], poly[i]), sub(p, poly[i]));
    int s = c > 0 ? 1 : (c < 0 ? -1 : 0);
    if (s != 0 && sign != 0 && s != sign) return false;
    if (s != 0) sign = s;
  }
  return true;
}
}  // namespace

bool point_in_wall(const FloorDef& floor, Vec2 p) {
  for (const auto& wall : floor.walls) {
    if (wall.points.size() == 2) {
      if (point_segment_distance(p, wall.points[0], wall.points[1]) <= wall.thickness_m / 2) {
        return true;
      }
    } else if (in_convex(wall.points, p)) {
      return true;
    }
  }
  return false;
}

std::vector<ObjectState> spawn_objects(const WorldDef& world, std::uint64_t seed) {
  Rng rng = Rng::stream(seed, kPlacementStream);
  std::vector<ObjectState> out;
  for (const auto& area : world.spawn_areas) {
    int floor = 0;
    for (std::size_t f = 0; f < world.floors.size(); ++f) {
      if (world.floors[f].name == area.floor) floor = static_cast<int>(f);
    }
    // Every area consumes the same number of draws, so areas do not shift each other's.
    bool exists = rng.chance(area.probability);
    double time = rng.uniform(area.appears_from_s, area.appears_until_s);
    std::optional<Vec2> at;
    for (int i = 0; i < kPlacementAttempts; ++i) {
      Vec2 p{rng.uniform(area.min.x, area.max.x), rng.uniform(area.min.y, area.max.y)};
      if (!at && !point_in_wall(world.floors[floor], p)) at = p;
    }
    if (!exists || !at) continue;
    ObjectState o{area.object, floor, false};
    o.def.at = *at;
    o.def.appears_at_s = time;
    o.def.location = area.location;
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace pdbt::sim
