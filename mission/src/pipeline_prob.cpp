// The probabilistic step of the pipeline: the mission's probabilistic properties, answered as
// `pdbt verify --probabilistic` answers them, and the curve of each bounded one for the report.
#include "pdbt/mission/probabilistic_summary.hpp"
#include "pdbt/mission/reach_curve.hpp"
#include "pdbt/prob/check.hpp"
#include "pdbt/prob/diagnostic_codes.hpp"
#include "pdbt/prob/report.hpp"
#include "pipeline_run.hpp"

namespace pdbt::mission::detail {

using nlohmann::json;

namespace {

// A cap or the deadline leaves the answer open; any other error is the model's or the
// properties' (as `verify --probabilistic` exits 3 or 2).
std::string failure_verdict(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) {
    if (d.severity == logic::Severity::Error && d.code != prob::codes::kLimit) return "failed";
  }
  return "unknown";
}

std::string verdict_of(prob::Verdict verdict) {
  switch (verdict) {
    case prob::Verdict::Violated:
      return "violated";
    case prob::Verdict::Unknown:
      return "unknown";
    case prob::Verdict::Holds:
      return "holds";
    case prob::Verdict::None:
      break;
  }
  return "computed";  // no threshold: numbers, no verdict
}

json curves_json(const std::vector<ReachCurve>& curves) {
  json out = json::array();
  for (const ReachCurve& c : curves) {
    out.push_back({{"name", c.name}, {"within", c.within}, {"min", c.min}, {"max", c.max}});
  }
  return out;
}

std::string size_text(const prob::ProbReport& r) {
  int violated = 0;
  for (const auto& a : r.properties) violated += a.verdict == prob::Verdict::Violated;
  return std::string(r.mdp ? "MDP" : "DTMC") + ", " + std::to_string(r.states) + " states, " +
         std::to_string(r.edges) + " transitions, " + std::to_string(r.properties.size()) +
         " properties, " + std::to_string(violated) + " above their threshold";
}

}  // namespace

void run_probabilistic(PipelineRun& run, const bt::LoadedMission& loaded) {
  if (loaded.mission.probabilistic_properties.empty()) return;
  const auto start = std::chrono::steady_clock::now();
  prob::ProbOptions options;
  options.build.deadline = mc::Deadline::after(run.options.timeout_seconds);
  options.build.deadline.interrupt = run.options.interrupt;
  options.samples = run.options.samples;
  options.seed = run.options.seed;
  auto checked = prob::check_probabilistic(loaded, options);
  for (const auto& d : checked.diagnostics) run.log(logic::format(d));
  if (!checked.ok()) {
    run.step("probabilistic checking", failure_verdict(checked.diagnostics), ms_since(start),
             "the probabilistic model could not be solved");
    return;
  }
  json report = prob::report_json(*checked.value);
  for (const auto& p : report["properties"])
    run.log("probability " + p["name"].get<std::string>() + ": " + probabilistic_summary(p));
  report["curves"] = curves_json(reach_curves(*checked.value));
  run.report["probabilistic"] = std::move(report);
  run.step("probabilistic checking", verdict_of(prob::overall_verdict(*checked.value)),
           ms_since(start), size_text(*checked.value));
}

}  // namespace pdbt::mission::detail
