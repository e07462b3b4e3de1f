// The per-tick property monitor (property_monitor.hpp).
#include "pdbt/bt/property_monitor.hpp"

namespace pdbt::bt {

MonitorState initial_monitor_state(const PropertySet& properties) {
  MonitorState state;
  state.counters.assign(properties.counter_count(), 0);
  return state;
}

namespace {
// One respond step on counter c (0 = nothing pending, c > 0: oldest trigger c-1 ticks ago).
TickOutcome respond_step(const Property& p, const TickView& view, bool last,
                         std::uint16_t& counter) {
  bool q = evaluate(p.response, view);
  if (counter > 0) ++counter;  // the pending trigger aged by one tick
  if (q) {
    counter = 0;
    return TickOutcome::None;
  }
  if (counter == 0 && evaluate(p.formula, view)) counter = 1;
  if (counter == 0) return TickOutcome::None;
  // Pending and Q false now: the oldest trigger's window t..t+K closes at age K.
  if (counter - 1 >= p.within || last) {
    counter = 0;  // reported; a run monitor keeps going after a violation
    return TickOutcome::Violated;
  }
  return TickOutcome::None;
}
}  // namespace

void monitor_tick(const PropertySet& properties, const TickView& view, bool last,
                  MonitorState& state, MonitorResult& result) {
  result.outcomes.assign(properties.properties.size(), TickOutcome::None);
  result.any_violation = false;
  for (std::size_t i = 0; i < properties.properties.size(); ++i) {
    const Property& p = properties.properties[i];
    TickOutcome outcome = TickOutcome::None;
    switch (p.form) {
      case PropertyForm::Always:
        if (!evaluate(p.formula, view)) outcome = TickOutcome::Violated;
        break;
      case PropertyForm::Reachable:
        if (evaluate(p.formula, view)) outcome = TickOutcome::Witnessed;
        break;
      case PropertyForm::Respond:
        outcome = respond_step(p, view, last, state.counters[static_cast<std::size_t>(p.counter)]);
        break;
    }
    result.outcomes[i] = outcome;
    result.any_violation = result.any_violation || outcome == TickOutcome::Violated;
  }
}

void executed_actions(const Tree& tree, const Status* node_status, std::size_t action_count,
                      std::vector<bool>& executing) {
  executing.assign(action_count, false);
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    int x = tree.nodes[i].leaf.performs;
    if (x < 0 || !tree.nodes[i].is_leaf()) continue;
    Status s = node_status[i];
    if (s == Status::Running || s == Status::Success) executing[static_cast<std::size_t>(x)] = true;
  }
}

namespace {
// The conjuncts of a top-level conjunction that are false (the ones to blame).
void false_conjuncts(const Formula& f, int node, const TickView& view, const PropertyScope& scope,
                     std::string& out) {
  const FormulaNode& n = f.nodes[static_cast<std::size_t>(node)];
  if (n.op == FormulaOp::And) {
    false_conjuncts(f, n.lhs, view, scope, out);
    false_conjuncts(f, n.rhs, view, scope, out);
    return;
  }
  if (evaluate_node(f, node, view)) return;
  if (!out.empty()) out += "; ";
  // !(a & b) false means a & b holds: say so positively.
  if (n.op == FormulaOp::Not) {
    out += to_text(f, n.lhs, scope) + " holds";
  } else {
    out += to_text(f, node, scope) + " is false";
  }
}
}  // namespace

std::string explain(const Property& property, const TickView& view, const PropertyScope& scope,
                    TickOutcome outcome) {
  if (outcome == TickOutcome::Witnessed) return property.formula.text + " holds";
  switch (property.form) {
    case PropertyForm::Always: {
      if (property.builtin == BuiltinProperty::TickTerminates) {
        return "the tick did not end normally: a Repeat/Retry loop ran without returning "
               "RUNNING, or a script threw (the tick's error says which)";
      }
      std::string why;
      false_conjuncts(property.formula, property.formula.root, view, scope, why);
      return why;
    }
    case PropertyForm::Respond:
      return property.formula.text + " was not followed by " + property.response.text + " within " +
             std::to_string(property.within) + " ticks";
    case PropertyForm::Reachable:
      break;
  }
  return "";
}

RunMonitor::RunMonitor(const PropertySet& properties, PropertyScope scope)
    : properties_(&properties),
      scope_(std::move(scope)),
      state_(initial_monitor_state(properties)),
      records_(properties.properties.size()) {}

bool RunMonitor::tick(const TickView& view, bool last) {
  monitor_tick(*properties_, view, last, state_, result_);
  for (std::size_t i = 0; i < records_.size(); ++i) {
    Record& r = records_[i];
    TickOutcome outcome = result_.outcomes[i];
    const Property& p = properties_->properties[i];
    if (outcome == TickOutcome::Violated && r.violated_at == 0) {
      r.violated_at = view.tick;
      r.cause = explain(p, view, scope_, outcome);
    } else if (outcome == TickOutcome::Witnessed && r.witnessed_at == 0) {
      r.witnessed_at = view.tick;
      r.cause = explain(p, view, scope_, outcome);
    }
  }
  return result_.any_violation;
}

}  // namespace pdbt::bt
