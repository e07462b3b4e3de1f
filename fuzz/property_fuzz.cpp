// libFuzzer harness for the property language (docs/verification.md): any text, in the scope of
// the house search mission (its atoms, actions, nodes and variables), gives a formula or located
// diagnostics; a formula must parse again from its written form and evaluate on an idle tick.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_fixture.hpp"
#include "pdbt/bt/property.hpp"

namespace {

bool evaluates_on_an_idle_tick(const pdbt::bt::Formula& formula,
                               const pdbt::bt::LoadedMission& mission) {
  const auto atoms = mission.policies.atoms.size(), actions = mission.policies.actions.size();
  const std::vector<bool> facts(atoms, false), executing(actions, false);
  const std::vector<pdbt::logic::ActionStatus> statuses(actions);
  const std::vector<pdbt::bt::Status> nodes(mission.tree.nodes.size(), pdbt::bt::Status::Idle);
  const std::vector<std::int32_t> blackboard(mission.tree.keys.size(), 0);
  pdbt::bt::TickView view;
  view.facts = &facts;
  view.statuses = &statuses;
  view.executing = &executing;
  view.node_status = nodes.data();
  view.blackboard = blackboard.data();
  return pdbt::bt::evaluate(formula, view);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& mission = pdbt::fuzz::house_mission();
  const auto scope = mission.property_scope();
  auto formula = pdbt::bt::parse_formula(pdbt::fuzz::as_text(data, size), scope, {"fuzz", 1, 1});
  if (!formula.ok()) return 0;
  const auto text = pdbt::bt::to_text(*formula.value, formula.value->root, scope);
  if (!pdbt::bt::parse_formula(text, scope, {"fuzz", 1, 1}).ok()) __builtin_trap();
  (void)evaluates_on_an_idle_tick(*formula.value, mission);
  return 0;
}
