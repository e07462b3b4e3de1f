#pragma once
// Random placement of a run's objects from the world's spawn areas, drawn from the run's seed.
#include <cstdint>
#include <vector>

#include "pdbt/sim/world.hpp"

namespace pdbt::sim {

/// For every spawn area in order: whether the object exists (probability), a position uniform
/// in the rectangle (redrawn up to 64 times while inside a wall; the area is skipped if all
/// draws are) and an appearance time uniform in the interval. Same seed, same objects.
std::vector<ObjectState> spawn_objects(const WorldDef& world, std::uint64_t seed);

/// True when `p` lies inside a wall of `floor` (segments as boxes, convex polygons).
bool point_in_wall(const FloorDef& floor, Vec2 p);

}  // namespace pdbt::sim
