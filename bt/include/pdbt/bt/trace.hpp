#pragma once
// THE trace format (docs/trace-format.md), shared by `pdbt run` (scripted executor runs), the
// model checker's counterexamples and the simulation. A trace is JSON:
//   { "format": "pdbt-trace", "version": 1, "source": "run" | "verify" | "sim", "mission": "...",
//     "nodes": [ { "id": 0, "path": "HouseSearch/Entry", "node": "Fallback" }, ... ],
//     "ticks": [ TICK, ... ], "result": { "root": "SUCCESS", "ticks": 12 }, "extra": {...} }
//   TICK = { "tick": 1, "time": 0.1?, "facts": ["Door"], "orders": ["operatorSaysMove"],
//            "fired": ["ObligateMove"], "statuses": { "move": "obliged", ... },
//            "conflicts": [["P", "Q"]], "root": "RUNNING", "root_ticks": ["RUNNING", ...]?,
//            "nodes": [ { "id": 3, "path": "...", "status": "SUCCESS" }, ... ],   (return order)
//            "executed": [ { "action": "move", "id": 7, "path": "..." } ],
//            "gated": [ { "action": "move", "id": 9, "path": "...", "status": "forbidden" } ],
//            "halted": [ { "id": 7, "path": "..." } ], "variables": { "location": "Room1" },
//            "error": "...", "extra": {...} }
// `facts` and `orders` list the atoms that hold at the tick (operator atoms under `orders`).
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/status.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/evaluator.hpp"

namespace pdbt::bt {

struct TraceNodeRef {
  int id = -1;
  std::string path;
};

struct TraceReturn {
  int id = -1;
  std::string path;
  Status status = Status::Idle;
};

struct TraceAction {
  std::string action;
  int id = -1;  // the action node
  std::string path;
  std::string status;  // gated: the effective status that stopped it ("forbidden", "conflict")
};

struct TraceTick {
  int tick = 1;
  std::optional<double> time;  // seconds since the start (simulation)
  std::vector<std::string> facts;
  std::vector<std::string> orders;
  std::vector<std::string> fired;
  std::vector<std::pair<std::string, std::string>> statuses;  // action -> "obliged", ...
  std::vector<std::pair<std::string, std::string>> conflicts;
  Status root = Status::Idle;
  /// Tick mode once, when the root was ticked more than once: its return of each inner tick
  /// (the last is `root`); empty otherwise.
  std::vector<Status> root_ticks;
  std::vector<TraceReturn> nodes;
  std::vector<TraceAction> executed;
  std::vector<TraceAction> gated;
  std::vector<TraceNodeRef> halted;
  std::vector<std::pair<std::string, std::string>> variables;  // name -> value name or number
  std::string error;
  nlohmann::json extra;  // producer-specific (positions, ...); null when absent
};

struct Trace {
  std::string source = "run";
  std::string mission;
  std::vector<TraceNodeRef> nodes;  // the node table: id -> path (and "node" = its ID)
  std::vector<std::string> node_ids;
  std::vector<TraceTick> ticks;
  nlohmann::json extra;
};

nlohmann::json to_json(const Trace& trace);
/// Reads a trace; errors are located in `file`.
logic::Result<Trace> read_trace(std::string_view text, const std::string& file);
logic::Result<Trace> read_trace_file(const std::string& path);

/// Builds trace ticks from executor ticks with the names of a loaded mission.
class TraceRecorder {
 public:
  explicit TraceRecorder(const LoadedMission& mission, std::string source = "run");

  /// Records one tick: the tick's facts (orders included), the policy evaluation the gate used,
  /// the executor's result and the state after the tick (for the variables).
  TraceTick& record(int tick, const logic::Valuation& facts, const logic::Evaluation& evaluation,
                    const TickResult& result, const TreeState& after);
  Trace& trace() { return trace_; }

 private:
  const LoadedMission* mission_;
  Trace trace_;
};

}  // namespace pdbt::bt
