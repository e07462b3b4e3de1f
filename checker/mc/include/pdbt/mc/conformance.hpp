#pragma once
// Conformance of a concrete run to the abstract model (docs/simulation.md, "Conformance"): is
// every tick of a recorded run (a `pdbt sim` trace, a `pdbt run` trace, any trace in the shared
// format) a step the abstract model of the mission (docs/verification.md) allows?
//
// The checker replays the run on the model, tick by tick, from the model's initial state:
//   1. facts and orders: every name is a policy atom, operator atoms are listed under `orders`
//      and nothing else is; the valuation is a situation (axioms and constraints hold, which the
//      model requires of every environment choice); atoms with dynamics `never`, `fixed`,
//      `sticky` keep the value the model gives them (their value after the previous tick's
//      effects; `never` false at tick 1; `fixed` chosen at tick 1); a run that measured the
//      policies' numbers (`extra.numbers`, as the simulation records them) gives the comparison
//      atoms their truth, and each value must lie in its declared range, agree with the atoms
//      the tick lists and, like every tick's comparison atoms, fall in one of the regions the
//      model gives the number (docs/verification.md, "Numbers"); a held number's value follows
//      its dynamics (initial interval, a leaf's set, else a drop from the previous value);
//   2. the policy evaluator's fired policies, effective statuses and conflicts on those facts;
//   3. the bt/ executor ticks the root once from the model's tree state with the gate, its
//      oracle answering each open leaf with the outcome the run's trace shows for it; an outcome
//      outside the leaf's binding is a deviation;
//   4. the tick's node returns (in order), root status, executed, gated and halted nodes, the
//      mission variables after the tick (effects) and the executor error must equal the run's;
//   5. a run whose root returned SUCCESS/FAILURE (mission without "repeat") has no further tick.
// Names are compared as the shared TraceRecorder writes them, so the check is independent of
// who produced the trace. Once the run's tree behaviour departs from the model (step 3 or 4),
// the model's state no longer describes the run and checking stops at that tick; deviations of
// steps 1 and 2 do not change the model's state and checking goes on.
//
// The abstraction's semantics come from the bt/ executor and the logic/ evaluator themselves
// (the same code the model checker's McModel uses), so "conforms" means: the model checker
// explored this run. Thread-safe for distinct calls; no printing, no exits.
#include <string>
#include <vector>

#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/trace.hpp"

namespace pdbt::mc {

/// One way a tick of the run is not a step of the model.
struct ConformanceDeviation {
  int tick = 0;          // the run's tick (1, 2, ...)
  std::string field;     // "facts", "orders", "numbers", "regions", "dynamics", "situation",
                         // "fired", "statuses",
                         // "conflicts", "outcome", "nodes", "root", "executed", "gated",
                         // "halted", "variables", "error", "length", "node-table"
  std::string node;      // the node's path when one node is concerned
  std::string expected;  // what the model allows / computes
  std::string actual;    // what the run did
  std::string message;   // the whole deviation in one sentence
};

struct ConformanceOptions {
  int max_deviations = 50;  // stop collecting after this many
};

struct ConformanceResult {
  int ticks = 0;          // ticks in the run
  int ticks_checked = 0;  // ticks checked before the end or the tick where checking stopped
  bool stopped = false;   // checking stopped early: the run's tree left the model's state
  std::vector<ConformanceDeviation> deviations;

  bool conforms() const { return deviations.empty(); }
};

/// Checks `run` against the model of `mission` (its tree, bindings, policies and dynamics).
/// The run's node table must be the mission tree's (same ids and paths), else one
/// "node-table" deviation and nothing else is checked.
ConformanceResult check_conformance(const bt::LoadedMission& mission, const bt::Trace& run,
                                    const ConformanceOptions& options = {});

/// "tick 12: outcome of HouseSearch/.../PickUp: FAILURE is not allowed by its binding ..."
std::string describe(const ConformanceDeviation& deviation);

}  // namespace pdbt::mc
