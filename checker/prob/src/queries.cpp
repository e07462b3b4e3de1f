// The model's properties for the probabilistic ones (queries.hpp).
#include "queries.hpp"

#include <algorithm>

#include "pdbt/logic/suggest.hpp"
#include "pdbt/prob/diagnostic_codes.hpp"

namespace pdbt::prob::detail {
namespace {

void error(std::vector<logic::Diagnostic>& diags, const logic::SourceLocation& at,
           std::string message, std::string suggestion = {}) {
  diags.push_back(
      {logic::Severity::Error, at, std::move(message), std::move(suggestion), codes::kProperty});
}

// Adds an always / respond property of `from` to the model's set, with a counter of its own.
int add_violation(const bt::PropertySet& from, const bt::Property& property, Queries& q) {
  bt::Property copy = property;
  if (copy.counter >= 0) {
    copy.counter = static_cast<int>(q.properties.counter_limits.size());
    q.properties.counter_limits.push_back(
        from.counter_limits[static_cast<std::size_t>(property.counter)]);
  }
  q.properties.properties.push_back(std::move(copy));
  q.targets.push_back(
      {static_cast<int>(q.properties.properties.size()) - 1, bt::TickOutcome::Violated});
  return static_cast<int>(q.targets.size()) - 1;
}

}  // namespace

logic::Result<Queries> compile_queries(const bt::LoadedMission& mission) {
  logic::Result<Queries> result;
  auto& diags = result.diagnostics;
  const bt::PropertyScope scope = mission.property_scope();
  auto all = bt::compile_properties(mission.mission.properties, scope, mission.mission.builtins);
  diags = all.diagnostics;
  if (!all.ok()) return result;
  Queries q;
  std::vector<std::string> names;
  for (const auto& p : all.value->properties) names.push_back(p.name);
  std::vector<std::pair<std::string, int>> violations;  // property name -> target
  for (const bt::ProbPropertySource& p : mission.mission.probabilistic_properties) {
    if (std::find(names.begin(), names.end(), p.name) != names.end()) {
      error(diags, p.location, "property name '" + p.name + "' is used twice");
      continue;
    }
    names.push_back(p.name);
    if (p.form == bt::ProbForm::Violation) {
      const auto& props = all.value->properties;
      auto it = std::find_if(props.begin(), props.end(), [&](auto& x) { return x.name == p.of; });
      if (it == props.end()) {
        std::vector<std::string> known;
        for (const auto& x : props) known.push_back(x.name);
        error(diags, p.of_location, "unknown property '" + p.of + "'",
              logic::closest_name(p.of, known));
        continue;
      }
      if (it->form == bt::PropertyForm::Reachable) {
        error(diags, p.of_location,
              "'" + p.of +
                  "' is a reachable property: a run cannot violate it; use \"probability\" with "
                  "\"reach\"");
        continue;
      }
      auto seen = std::find_if(violations.begin(), violations.end(),
                               [&](auto& v) { return v.first == p.of; });
      const int target =
          seen != violations.end() ? seen->second : add_violation(*all.value, *it, q);
      if (seen == violations.end()) violations.emplace_back(p.of, target);
      q.target_of.push_back(target);
      continue;
    }
    auto formula = bt::parse_formula(p.formula, scope, p.formula_location);
    diags.insert(diags.end(), formula.diagnostics.begin(), formula.diagnostics.end());
    if (!formula.ok()) continue;
    bt::Property reach;
    reach.name = p.name;
    reach.form = bt::PropertyForm::Reachable;
    reach.formula = std::move(*formula.value);
    reach.location = p.location;
    q.properties.properties.push_back(std::move(reach));
    q.targets.push_back(
        {static_cast<int>(q.properties.properties.size()) - 1, bt::TickOutcome::Witnessed});
    q.target_of.push_back(static_cast<int>(q.targets.size()) - 1);
  }
  if (!logic::has_errors(diags)) result.value = std::move(q);
  return result;
}

}  // namespace pdbt::prob::detail
