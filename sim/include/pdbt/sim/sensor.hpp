#pragma once
// The robot's field-of-view sensor: a cone (opening angle, range) around its heading, occluded
// by walls and closed doors (Box2D ray casts), with a per-class detection probability drawn
// from the run's seeded generator on every sensing tick.
#include <vector>

#include "pdbt/sim/rng.hpp"
#include "pdbt/sim/robot.hpp"
#include "pdbt/sim/world.hpp"

namespace pdbt::sim {

class Sensor {
 public:
  explicit Sensor(const SensorDef& def) : def_(&def) {}

  /// True when point `p` on `floor` is inside the cone and in line of sight (the robot sees
  /// nothing while it is on the stairs).
  bool in_view(const World& world, const Robot& robot, int floor, Vec2 p) const;
  /// True when the door's leaf (its middle, on the robot's side) is in view.
  bool door_in_view(const World& world, const Robot& robot, int door) const;
  /// The objects detected on this tick: present at `time_s`, not hidden, in view, and the
  /// detection draw for their class succeeded. One draw per object in view, in object order.
  std::vector<int> sense(const World& world, const Robot& robot, double time_s, Rng& rng) const;

  double detection_probability(const std::string& ontology_class) const;

 private:
  const SensorDef* def_;
};

}  // namespace pdbt::sim
