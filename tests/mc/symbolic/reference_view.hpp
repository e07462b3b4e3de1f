#pragma once
// The brute-force references of the model checking tests (mc_bruteforce_test.cpp,
// engines_agree_test.cpp) step the bt/ executor themselves, independently of McModel; this is
// how both show one executor tick to the property monitors.
#include <vector>

#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/property_monitor.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/evaluator.hpp"

namespace pdbt::symbolic_test {

/// The executing flags of tick result `r`, one per policy action.
inline std::vector<bool> executing_of(const bt::TickResult& r, std::size_t actions) {
  std::vector<bool> executing(actions);
  for (std::size_t x = 0; x < executing.size(); ++x) executing[x] = r.executing[x] != 0;
  return executing;
}

/// The monitors' view of the tick that led to `next` (its tick number `tick`, capped by the
/// caller). Every pointer refers to the arguments, which must outlive the view.
inline bt::TickView reference_view(int tick, const std::vector<bool>& facts,
                                   const logic::Evaluation& evaluation,
                                   const std::vector<bool>& executing, const bt::TickResult& r,
                                   const bt::TreeState& next, const bt::Tree& tree) {
  bt::TickView view;
  view.tick = tick;
  view.facts = &facts;
  view.statuses = &evaluation.status;
  view.any_conflict = !evaluation.unresolved.empty();
  view.executing = &executing;
  view.node_status = r.returned.data();
  view.blackboard = next.words.data() + tree.status_words + tree.memory_words;
  view.tick_ended = r.ok();
  return view;
}

}  // namespace pdbt::symbolic_test
