#pragma once
// The policies' numbers in a run (docs/world-format.md, "numbers"): each number the policy file
// declares gets its value, at every tick, from one measurement of the world — the battery's
// charge (drained per metre driven and per second), the distance to the nearest known object
// of a class, the temperature from the world's fires, or a constant the operator may change.
// Values are made exact the one way the checker and the model see them: clipped to the
// declared range, an int number rounded down, a real one to the nearest 1/1000.
#include <optional>
#include <string>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/policy_set.hpp"
#include "pdbt/sim/facts.hpp"
#include "pdbt/sim/robot.hpp"
#include "pdbt/sim/world.hpp"

namespace pdbt::sim {

/// What one tick's measurement looks at.
struct MeasureContext {
  const World& world;
  const Robot& robot;
  const std::vector<bool>& known;  // per World::objects(): known to the robot
  double time_s = 0.0;
};

class Measurements {
 public:
  /// Both must outlive this object.
  Measurements(const logic::PolicySet& set, const WorldDef& world);

  /// Errors, each located: a policy number no measurement gives (at its declaration), a
  /// measurement of a number the policies do not declare (with a suggestion), a distance to a
  /// class the ontology does not declare, a distance number whose unit is not "m".
  std::vector<logic::Diagnostic> check() const;

  /// The value of every policy number (PolicySet::numbers order) at this tick, exact as above.
  /// Takes the values set since the last measurement (set_value).
  logic::NumberValues measure(const MeasureContext& context, const FactModel& facts);

  /// The operator's order: a constant number takes `value` from now on. False when `number`
  /// is not a constant measurement.
  bool set_constant(const std::string& number, double value);

  /// A leaf's `sets` on SUCCESS: the next measurement reads `value` for policy number `number`,
  /// as the model's held numbers do; a battery then drains from there, a constant keeps it.
  /// False (nothing changes) when the world measures the number by distance or temperature,
  /// which the geometry decides, or does not measure it.
  bool set_value(int number, double value);

 private:
  // A battery's charge at its last reference point (t = 0, or the measurement after a set).
  struct Charge {
    double value = 0.0, odometer_m = 0.0, time_s = 0.0;
  };

  double raw_value(const MeasureDef& m, const MeasureContext& c, const FactModel& facts) const;
  logic::Rational exact(int number, double value) const;

  const logic::PolicySet* set_;
  const WorldDef* world_;
  std::vector<int> measure_of_;   // per policy number: index into world_->numbers, -1 if none
  std::vector<double> constant_;  // per world measurement: the constant's current value
  std::vector<Charge> charge_;    // per world measurement: a battery's reference point
  std::vector<std::optional<double>> pending_;  // per world measurement: set for the next tick
};

}  // namespace pdbt::sim
