#pragma once
// Counterexample replay (docs/simulation.md, "Replaying a counterexample"): a trace of the
// mission (a `pdbt verify --trace-out` counterexample or witness, or any trace in the shared
// format) becomes a scenario in the physics world, and the run-time monitors say whether the
// trace's property fails (or is witnessed) there too.
//
// The scenario, tick by tick (the trace's tick k is the simulation's tick k):
//   * objects: the world's own objects and spawns are left out; when a class atom of the trace
//     becomes true (its most specific classes, with their attributes), an object of that class
//     appears 0.5 m in front of the robot and is known at once (in view); when the trace no
//     longer has it, it is removed. A picked-up object is gone like in any run.
//   * orders: the operator atoms take the trace's orders (the mission's operator script is
//     replaced; HumanInstructions still get their scripted answers, which the next rule may
//     overrule).
//   * forcing (ReplayOptions::force, the default): where the world gives something else than
//     the trace — a skill's leaf outcome (from the trace's oracle answers, else its node
//     returns), a Nav2 gate, a fact the objects cannot make (Door, Door.opened, atoms set by
//     effects) — the trace's value is used and the forcing is reported (tick, node or atom,
//     what the world gave, what the trace needs). The run stops after the trace's last tick.
//   * free replay (force = false): nothing is forced; the world's values are used, so the run
//     departs from the trace where physics and the abstraction disagree; it goes on after the
//     trace's last tick (scenario frozen) until the mission ends or its time limit.
// The result says whether the trace's property (trace extra "property"; absent: any property)
// is violated (a `reachable` one: witnessed) by the monitors, where the physics world first
// departs from the trace (the first forcing, or the first tick whose record differs), and
// whether the recorded run equals the trace on every tick the trace has.
#include <optional>
#include <string>
#include <vector>

#include "pdbt/bt/trace.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/sim/sim_mission.hpp"
#include "pdbt/sim/simulation.hpp"

namespace pdbt::sim {

struct ReplayOptions {
  bool force = true;
  std::uint64_t seed = 1;  // detection noise (objects of the trace are known without it)
};

/// A value of the run the trace did not have.
struct ReplayEvent {
  int tick = 0;
  std::string what;     // "outcome", "gate", "fact", or a trace field ("nodes", "facts", ...)
  std::string subject;  // node path or atom name
  std::string world;    // what the physics world gave
  std::string trace;    // what the trace has
  std::string message;  // the whole event in one sentence
};

struct ReplayResult {
  std::string property;  // the trace's property ("" when the trace names none)
  int trace_ticks = 0;
  bool reproduced = false;  // the property is violated (reachable: witnessed) in the run
  bool witness = false;     // the property is `reachable`: the trace is a witness, not a violation
  int reproduced_tick = 0;  // where the monitors fired, 0 = not
  std::string cause;        // the monitors' explanation
  std::vector<std::string> also_violated;  // other properties violated in the run
  std::vector<ReplayEvent> forced;         // every forcing (force mode)
  std::optional<ReplayEvent> divergence;   // first departure of the world from the trace
  std::optional<ReplayEvent> difference;   // first tick whose record differs from the trace's
  bool followed = false;                   // the recorded run equals the trace on all of its ticks
  SimResult run;                           // the whole simulated run (trace included)
};

/// Why a trace cannot be replayed on a mission; `pointer` says where in the trace's JSON
/// ("/ticks/3/facts/1"), for load_replay_trace to locate it.
struct ReplayIssue {
  std::string pointer;
  std::string message;
};

/// Checks that `trace` belongs to `mission`: the node table is the mission tree's, ticks count
/// 1, 2, ..., facts and orders are the policy set's atoms under the right heading, node ids
/// exist, oracle answers are within the leaves' bindings, variables and the property exist.
std::vector<ReplayIssue> check_replay_trace(const SimMission& mission, const bt::Trace& trace);

/// Replays `trace` on `mission`. Issues of check_replay_trace are errors (located at the
/// trace's `mission` name, pointers in the message); nothing else fails.
logic::Result<ReplayResult> replay(const SimMission& mission, const bt::Trace& trace,
                                   const ReplayOptions& options = {});

/// Reads a trace file and checks it against `mission`: syntax and format errors and the
/// issues of check_replay_trace, located (file:line:col).
logic::Result<bt::Trace> load_replay_trace(const SimMission& mission, const std::string& path);

}  // namespace pdbt::sim
