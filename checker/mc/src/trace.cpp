// Counterexamples as shared traces (mc_trace.hpp).
#include "pdbt/mc/trace.hpp"

namespace pdbt::mc {

bt::Trace to_trace(const bt::LoadedMission& mission, const PropertyResult& property) {
  bt::TraceRecorder recorder(mission, "verify");
  logic::Evaluator evaluator(mission.policies);
  const bt::Tree& tree = mission.tree;
  if (property.trace) {
    for (const TraceStep& step : property.trace->steps) {
      logic::Evaluation evaluation = evaluator.evaluate(step.facts);
      bt::TraceTick& tick =
          recorder.record(step.tick, step.facts, evaluation, step.result, step.after);
      nlohmann::json choices = nlohmann::json::array();
      for (const auto& c : step.choices) {
        nlohmann::json j = {{"id", c.node},
                            {"path", tree.nodes[static_cast<std::size_t>(c.node)].path}};
        if (c.gate) {
          j["gate"] = c.open ? "open" : "closed";
        } else {
          j["outcome"] = bt::to_string(c.outcome);
        }
        choices.push_back(std::move(j));
      }
      tick.extra = {{"oracle", std::move(choices)}};
    }
  }
  bt::Trace trace = recorder.trace();
  trace.extra = {{"property", property.name},
                 {"verdict", to_string(property.verdict)},
                 {"cause", property.trace ? property.trace->cause : ""}};
  return trace;
}

}  // namespace pdbt::mc
