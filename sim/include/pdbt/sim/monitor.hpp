#pragma once
// Run-time monitors of a simulated run. A monitor sees every tree tick (its facts, statuses,
// node returns, executed actions, the robot) and every physics step, and reports one outcome
// per property it watches. The mission's properties (bt/property.hpp, built-ins included) plug
// in through PropertySetMonitor; MotionGateMonitor watches the physical side of the gate.
#include <memory>
#include <string>
#include <vector>

#include "pdbt/bt/property.hpp"
#include "pdbt/sim/robot.hpp"
#include "pdbt/sim/world.hpp"

namespace pdbt::bt {
class RunMonitor;
}

namespace pdbt::sim {

struct RobotPose {
  int floor = 0;
  Vec2 at;
  double heading_rad = 0.0;
  double speed_mps = 0.0;
};

struct PropertyOutcome {
  enum class Verdict { Held, Violated, Witnessed, NotWitnessed };
  std::string name;
  std::string description;
  Verdict verdict = Verdict::Held;
  int tick = 0;  // of the violation or witness
  double time_s = 0.0;
  int floor = 0;
  Vec2 at;  // robot position then
  std::string cause;
};
const char* to_string(PropertyOutcome::Verdict verdict);  // "held", "violated", ...

struct MonitorContext {
  int tick = 0;
  double time_s = 0.0;
  RobotPose pose;               // at the tick, before its physics
  bool move_forbidden = false;  // some motion action is forbidden or in conflict
  const bt::TickView& view;
  const World& world;
  const Robot& robot;
  bool last = false;  // the run ends with this tick
};

class Monitor {
 public:
  virtual ~Monitor() = default;
  /// After every tree tick, in order.
  virtual void on_tick(const MonitorContext& context) = 0;
  /// After every physics step of `dt` seconds; `move_forbidden` as decided at the last tick.
  virtual void on_physics_step(const Robot& robot, double dt, bool move_forbidden) {
    (void)robot, (void)dt, (void)move_forbidden;
  }
  /// Appends one outcome per watched property.
  virtual void outcomes(std::vector<PropertyOutcome>& out) const = 0;
};

/// Evaluates a mission's PropertySet on every tick (bt::RunMonitor) and locates each first
/// violation or witness at the robot's pose.
class PropertySetMonitor : public Monitor {
 public:
  PropertySetMonitor(const bt::PropertySet& properties, bt::PropertyScope scope);
  ~PropertySetMonitor() override;
  void on_tick(const MonitorContext& context) override;
  void outcomes(std::vector<PropertyOutcome>& out) const override;

 private:
  std::unique_ptr<bt::RunMonitor> monitor_;
  std::vector<PropertyOutcome> located_;  // per property: where its record was first set
};

/// "motion-stops-when-forbidden": the distance the robot travels while motion is forbidden,
/// per forbidden interval, must not exceed the braking distance from full speed at the
/// emergency deceleration (plus 1 cm). Reports the total distance as well.
class MotionGateMonitor : public Monitor {
 public:
  explicit MotionGateMonitor(const RobotDef& robot);
  void on_tick(const MonitorContext& context) override;
  void on_physics_step(const Robot& robot, double dt, bool move_forbidden) override;
  void outcomes(std::vector<PropertyOutcome>& out) const override;
  double total_m() const { return total_m_; }
  double bound_m() const { return bound_m_; }

 private:
  double bound_m_;
  double interval_m_ = 0.0;
  double total_m_ = 0.0;
  double last_odometer_ = 0.0;
  bool started_ = false;
  PropertyOutcome outcome_;
};

}  // namespace pdbt::sim
