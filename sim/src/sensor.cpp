#include "pdbt/sim/sensor.hpp"

#include <cmath>

#include "geometry.hpp"

namespace pdbt::sim {

bool Sensor::in_view(const World& world, const Robot& robot, int floor, Vec2 p) const {
  if (robot.on_stairs() || robot.floor() != floor) return false;
  Vec2 eye = robot.position();
  Vec2 d = sub(p, eye);
  double dist = norm(d);
  if (dist > def_->range_m) return false;
  if (dist > 1e-6 && def_->fov_rad < 2 * M_PI) {
    double off = std::abs(wrap_angle(std::atan2(d.y, d.x) - robot.heading()));
    if (off > def_->fov_rad / 2) return false;
  }
  return world.line_of_sight(floor, eye, p);
}

bool Sensor::door_in_view(const World& world, const Robot& robot, int door) const {
  const DoorStateRt& d = world.doors()[door];
  Vec2 mid = midpoint(d.def->from, d.def->to);
  Vec2 along = sub(d.def->to, d.def->from);
  Vec2 normal = scale(Vec2{-along.y, along.x}, 1.0 / norm(along));
  // The leaf's face towards the robot, just off the leaf so the ray does not hit it.
  double side = dot(sub(robot.position(), mid), normal) >= 0 ? 1.0 : -1.0;
  Vec2 face = add(mid, scale(normal, side * (d.def->thickness_m / 2 + 0.02)));
  return in_view(world, robot, d.floor, face);
}

double Sensor::detection_probability(const std::string& ontology_class) const {
  auto it = def_->detection.find(ontology_class);
  return it == def_->detection.end() ? def_->default_detection : it->second;
}

std::vector<int> Sensor::sense(const World& world, const Robot& robot, double time_s,
                               Rng& rng) const {
  std::vector<int> seen;
  const auto& objects = world.objects();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectState& o = objects[i];
    if (o.def.hidden || !o.present(time_s)) continue;
    if (!in_view(world, robot, o.floor, o.def.at)) continue;
    if (rng.chance(detection_probability(o.def.ontology_class)))
      seen.push_back(static_cast<int>(i));
  }
  return seen;
}

}  // namespace pdbt::sim
