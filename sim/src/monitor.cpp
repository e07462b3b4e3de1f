#include "pdbt/sim/monitor.hpp"

#include <cstdio>

#include "pdbt/bt/property_monitor.hpp"

namespace pdbt::sim {

const char* to_string(PropertyOutcome::Verdict verdict) {
  switch (verdict) {
    case PropertyOutcome::Verdict::Held:
      return "held";
    case PropertyOutcome::Verdict::Violated:
      return "violated";
    case PropertyOutcome::Verdict::Witnessed:
      return "witnessed";
    case PropertyOutcome::Verdict::NotWitnessed:
      return "not-witnessed";
  }
  return "?";
}

namespace {
void locate(PropertyOutcome& o, const MonitorContext& c, std::string cause) {
  o.tick = c.tick;
  o.time_s = c.time_s;
  o.floor = c.pose.floor;
  o.at = c.pose.at;
  o.cause = std::move(cause);
}
}  // namespace

PropertySetMonitor::PropertySetMonitor(const bt::PropertySet& properties, bt::PropertyScope scope)
    : monitor_(std::make_unique<bt::RunMonitor>(properties, std::move(scope))) {
  for (const auto& p : properties.properties) {
    PropertyOutcome o;
    o.name = p.name;
    o.description = p.description();
    o.verdict = p.form == bt::PropertyForm::Reachable ? PropertyOutcome::Verdict::NotWitnessed
                                                      : PropertyOutcome::Verdict::Held;
    located_.push_back(o);
  }
}

PropertySetMonitor::~PropertySetMonitor() = default;

void PropertySetMonitor::on_tick(const MonitorContext& context) {
  monitor_->tick(context.view, context.last);
  const auto& records = monitor_->records();
  for (std::size_t i = 0; i < records.size(); ++i) {
    PropertyOutcome& o = located_[i];
    if (o.tick != 0) continue;
    if (records[i].violated_at != 0) {
      o.verdict = PropertyOutcome::Verdict::Violated;
      locate(o, context, records[i].cause);
    } else if (records[i].witnessed_at != 0) {
      o.verdict = PropertyOutcome::Verdict::Witnessed;
      locate(o, context, records[i].cause);
    }
  }
}

void PropertySetMonitor::outcomes(std::vector<PropertyOutcome>& out) const {
  out.insert(out.end(), located_.begin(), located_.end());
}

MotionGateMonitor::MotionGateMonitor(const RobotDef& robot)
    : bound_m_(robot.max_speed_mps * robot.max_speed_mps / (2 * robot.max_brake_mps2) + 0.01) {
  outcome_.name = "motion-stops-when-forbidden";
  char text[128];
  std::snprintf(text, sizeof text, "distance moved while move is forbidden <= %.3f m per interval",
                bound_m_);
  outcome_.description = text;
}

void MotionGateMonitor::on_tick(const MonitorContext& context) {
  if (!context.move_forbidden) interval_m_ = 0.0;
  if (outcome_.verdict == PropertyOutcome::Verdict::Held && interval_m_ > bound_m_) {
    outcome_.verdict = PropertyOutcome::Verdict::Violated;
    char text[128];
    std::snprintf(text, sizeof text, "moved %.3f m while move was forbidden", interval_m_);
    locate(outcome_, context, text);
  }
}

void MotionGateMonitor::on_physics_step(const Robot& robot, double, bool move_forbidden) {
  double moved = started_ ? robot.odometer_m() - last_odometer_ : 0.0;
  started_ = true;
  last_odometer_ = robot.odometer_m();
  if (!move_forbidden) return;
  interval_m_ += moved;
  total_m_ += moved;
}

void MotionGateMonitor::outcomes(std::vector<PropertyOutcome>& out) const {
  out.push_back(outcome_);
}

}  // namespace pdbt::sim
