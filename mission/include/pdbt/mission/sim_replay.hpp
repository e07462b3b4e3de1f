#pragma once
// Counterexample replay (`pdbt sim --replay`, `pdbt mission`): replays traces of the model
// checker in the simulation (sim/replay.hpp) and renders the results. Nothing here prints or
// exits; callers print the strings and map the outcome to their exit codes.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdbt/bt/trace.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/mc/result.hpp"
#include "pdbt/mission/outcome.hpp"
#include "pdbt/sim/replay.hpp"
#include "pdbt/sim/sim_mission.hpp"

namespace pdbt::mission {

/// The replay of one counterexample of a model-checking result.
struct CounterexampleReplay {
  std::string property;
  std::vector<logic::Diagnostic> diagnostics;  // why it could not be replayed (then no result)
  std::optional<sim::ReplayResult> result;
};

/// Replays every violated property's counterexample of `properties` (checker results of the
/// same mission, e.g. McResult::properties), in order. Properties without a trace are skipped.
std::vector<CounterexampleReplay> replay_counterexamples(
    const sim::SimMission& mission, const std::vector<mc::PropertyResult>& properties,
    const sim::ReplayOptions& options = {});

/// The verdict of a replay (docs/simulation.md): violated when the violation reproduced in the
/// physics world, holds when the run followed the trace and the property held, unknown when the
/// run departed from the trace and the property held (inconclusive). For a witness of a
/// `reachable` property: holds when witnessed in the run, unknown when not.
Outcome replay_outcome(const sim::ReplayResult& result);

/// { "property", "trace_ticks", "reproduced", "reproduced_tick", "witness", "cause",
///   "also_violated",
///   "followed", "forced": [ EVENT ], "divergence": EVENT | null, "ending", "ticks", "time_s",
///   "distance_m" } with EVENT = { "tick", "what", "subject", "world", "trace", "message" }.
nlohmann::json replay_json(const sim::ReplayResult& result);
/// The same in words, one line per forced value (at most `max_events`).
std::string replay_text(const sim::ReplayResult& result, std::size_t max_events = 20);

}  // namespace pdbt::mission
