#pragma once
// Counterexample replay for the CLI (`pdbt sim --replay`, `pdbt mission`): replays traces of the
// model checker in the simulation (sim/replay.hpp) and renders the results. Nothing here
// prints or exits; callers print the strings and return the exit codes.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdbt/bt/trace.hpp"
#include "pdbt/checker/mc_result.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/sim/replay.hpp"
#include "pdbt/sim/sim_mission.hpp"

namespace pdbt::cli {

/// The replay of one counterexample of a model-checking result.
struct CounterexampleReplay {
  std::string property;
  std::vector<logic::Diagnostic> diagnostics;  // why it could not be replayed (then no result)
  std::optional<sim::ReplayResult> result;
};

/// Replays every violated property's counterexample of `properties` (checker results of the
/// same mission, e.g. McResult::properties), in order. Properties without a trace are skipped.
std::vector<CounterexampleReplay> replay_counterexamples(
    const sim::SimMission& mission, const std::vector<checker::PropertyResult>& properties,
    const sim::ReplayOptions& options = {});

/// Exit code of a replay (docs/simulation.md): 1 the violation reproduced in the physics world,
/// 0 the run followed the trace and the property held, 3 the run departed from the trace and
/// the property held (inconclusive). For a witness of a `reachable` property: 0 witnessed in
/// the run, 3 not.
int replay_exit_code(const sim::ReplayResult& result);

/// { "property", "trace_ticks", "reproduced", "reproduced_tick", "witness", "cause",
///   "also_violated",
///   "followed", "forced": [ EVENT ], "divergence": EVENT | null, "ending", "ticks", "time_s",
///   "distance_m" } with EVENT = { "tick", "what", "subject", "world", "trace", "message" }.
nlohmann::json replay_json(const sim::ReplayResult& result);
/// The same in words, one line per forced value (at most `max_events`).
std::string replay_text(const sim::ReplayResult& result, std::size_t max_events = 20);

}  // namespace pdbt::cli
