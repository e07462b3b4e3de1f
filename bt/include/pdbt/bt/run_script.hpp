#pragma once
// Scripted runs of a mission (`pdbt run MISSION --script S.json`, docs/mission-format.md
// "Run scripts"): per tick, the facts and operator orders that change and the outcomes of
// leaves; everything the script sets stays until it sets it again.
//   { "ticks": [ { "tick": 1, "facts": { "Door": true }, "orders": { "operatorSaysMove": true },
//                  "outcomes": { "MoveTowardsFrontDoor": "RUNNING" }, "gates": { "rate": false } },
//                ... ],
//     "default_outcome": "SUCCESS", "max_ticks": 1000 }
// Outcome keys name a node by path, by name attribute, or by ID (every instance); the most
// specific wins. A leaf the script does not name returns `default_outcome` when its binding
// allows it, else the first of SUCCESS, RUNNING, FAILURE it allows. Facts are closed under the
// ontology's implications (Weapon -> DangerousObject) before the policies are evaluated.
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/trace.hpp"
#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::bt {

struct RunScript;  // opaque: the parsed script

/// Parses and checks a script against a loaded mission (unknown atoms, nodes, statuses are
/// located errors with suggestions).
logic::Result<std::shared_ptr<const RunScript>> load_run_script(std::string_view text,
                                                                const std::string& file,
                                                                const LoadedMission& mission);
logic::Result<std::shared_ptr<const RunScript>> load_run_script_file(const std::string& path,
                                                                     const LoadedMission& mission);

/// Receives each tick as soon as it has run, with the trace's header (source, mission, node
/// table; its `ticks` stay empty). The tick is gone after the call.
using TickSink = std::function<void(const Trace& header, const TraceTick& tick)>;

/// Runs the mission under the script until the root returns SUCCESS or FAILURE (the mission's
/// `repeat` restarts the tree instead) or max_ticks. Deterministic. Keeps no tick: memory does
/// not grow with the run, but the sink's may: with `max_memory_mb` (0: none) the run stops
/// once the process's resident memory exceeds it (logic::MemoryCap). Returns why it stopped
/// early ("stopped at tick T at N MB of memory (--max-memory M)"), empty when it ran to its end.
std::string run_mission(const LoadedMission& mission, const RunScript& script, const TickSink& sink,
                        std::uint64_t max_memory_mb = 0);

/// The same run, collected into one trace.
Trace run_mission(const LoadedMission& mission, const RunScript& script);

/// Sets every atom implied by a true atom through the ontology's axioms (Sub -> Super, C.a -> C).
void close_under_axioms(const logic::PolicySet& policies, logic::Valuation& facts);

}  // namespace pdbt::bt
