#pragma once
// Building the probabilistic model of a mission over the explicit engine's state space
// (mc::McModel: same ticks, valuations and gate). Per tick from a state:
//   1. the scheduler fixes the unquantified open atoms (u) and the answer of every unquantified
//      leaf and Nav2 gate that may be asked (f): one choice per (u, f) that leaves a valid
//      valuation (identical distributions are kept once). Only the questions the tick can ask
//      under u and the answers already given are enumerated (a leaf asked after another failed
//      needs no answer when that one succeeded), so the choices enumerated are the distinct
//      answer sequences, not the product of every question's answers;
//   2. the quantified open atoms are drawn independently, then conditioned on the ontology
//      axioms and constraints (invalid valuations removed, the rest renormalised);
//   3. every quantified leaf asked draws its outcome by its weights, each time it is asked.
// A state where no choice leaves a valid valuation is an input error naming the state's tick.
#include <cstdint>
#include <vector>

#include "pdbt/bt/property_monitor.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/mc/model.hpp"
#include "pdbt/mc/result.hpp"
#include "pdbt/prob/chain.hpp"
#include "pdbt/prob/spec.hpp"

namespace pdbt::prob {

/// An event a transition can hit: property `property` of the model's PropertySet has
/// `outcome` at that tick (Witnessed for a reach target, Violated for a violation).
struct Target {
  int property = 0;
  bt::TickOutcome outcome = bt::TickOutcome::Witnessed;
};

struct BuildOptions {
  std::uint64_t max_states = 5'000'000;  // 0: no cap
  std::size_t max_choices = 4096;        // scheduler choices enumerated per state (a limit)
  mc::Deadline deadline;
};

struct BuiltChain {
  Chain chain;
  int words = 0;                     // per state
  std::vector<std::int32_t> states;  // state s is words [s * words, (s + 1) * words)
  std::uint64_t transitions = 0;     // model transitions enumerated (before merging)
};

/// Builds the reachable part (transitions of probability > 0) from the initial state; at most
/// kMaxTargets targets. Errors: a state too wide to enumerate, too many scheduler choices, no
/// valid valuation, the state cap or the deadline.
logic::Result<BuiltChain> build_chain(const mc::McModel& model, const ProbSpec& spec,
                                      const std::vector<Target>& targets,
                                      const BuildOptions& options = {});

}  // namespace pdbt::prob
