// The model-checking step of the pipeline and the replay of its counterexamples.
#include "pdbt/bt/trace.hpp"
#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/model.hpp"
#include "pdbt/mc/trace.hpp"
#include "pdbt/mission/sim_replay.hpp"
#include "pdbt/mission/verification.hpp"
#include "pipeline_run.hpp"

namespace pdbt::mission::detail {

using nlohmann::json;

void run_model_checking(PipelineRun& run, const bt::LoadedMission& loaded,
                        const bt::PropertySet& properties) {
  auto start = std::chrono::steady_clock::now();
  auto model = mc::McModel::create(mc::spec_of(loaded, properties));
  if (!model.ok()) {
    for (const auto& d : model.diagnostics) run.log(logic::format(d));
    run.step("model checking", "unknown", ms_since(start), "the model could not be built");
    return;
  }
  mc::ExplicitOptions options;
  options.max_states = run.options.max_states;
  options.deadline = mc::Deadline::after(run.options.timeout_seconds);
  options.deadline.interrupt = run.options.interrupt;
  if (run.options.progress) {
    options.progress = [&run](const mc::Progress& p) {
      run.options.progress("model checking: " + progress_text(p));
    };
  }
  mc::McResult result = mc::check_explicit(**model.value, options);
  json props = json::array();
  for (const auto& p : result.properties) {
    std::string verdict = mc::to_string(p.verdict);
    props.push_back({{"name", p.name},
                     {"verdict", verdict},
                     {"bound", p.bound ? json(*p.bound) : json()},
                     {"engine", result.stats.engine},
                     {"states", result.stats.states},
                     {"depth", p.trace ? json(p.trace->steps.size()) : json(result.stats.depth)},
                     {"time_ms", result.stats.seconds * 1000},
                     {"message", p.message},
                     {"trace", p.trace ? bt::to_json(mc::to_trace(loaded, p)) : json()}});
    run.note(p.bound && p.verdict == mc::Verdict::Holds ? "unknown" : verdict);
    run.log("property " + p.name + ": " + verdict + (p.message.empty() ? "" : " — " + p.message));
  }
  run.report["properties"] = props;
  int violated = 0;
  for (const auto& p : result.properties) violated += p.verdict == mc::Verdict::Violated;
  run.step("model checking", violated ? "violated" : (result.stats.complete ? "holds" : "unknown"),
           ms_since(start),
           std::to_string(result.stats.states) + " states, depth " +
               std::to_string(result.stats.depth) + ", " + std::to_string(violated) + " of " +
               std::to_string(result.properties.size()) + " properties violated");
  run.model_checking = std::move(result);
}

namespace {

json* property_entry(PipelineRun& run, const std::string& name) {
  for (auto& p : run.report["properties"]) {
    if (p.value("name", "") == name) return &p;
  }
  return nullptr;
}

}  // namespace

// Each counterexample is turned into a simulation scenario. A replay informs (does the
// violation happen in the physics world too?); the verdict itself is the model checker's.
void run_replays(PipelineRun& run, const sim::SimMission& mission) {
  if (!run.model_checking) return;
  auto start = std::chrono::steady_clock::now();
  std::vector<CounterexampleReplay> replays =
      replay_counterexamples(mission, run.model_checking->properties);
  int reproduced = 0, forced = 0, failed = 0;
  for (const CounterexampleReplay& r : replays) {
    json* entry = property_entry(run, r.property);
    if (!r.result) {
      ++failed;
      std::string why = r.diagnostics.empty() ? "no result" : logic::format(r.diagnostics[0]);
      if (entry) (*entry)["replay"] = {{"verdict", "not run"}, {"message", why}};
      run.log("replay " + r.property + ": not run — " + why);
      continue;
    }
    reproduced += r.result->reproduced;
    forced += static_cast<int>(r.result->forced.size());
    std::string verdict = r.result->reproduced ? "reproduced" : "diverged";
    if (entry) {
      (*entry)["replay"] = {{"verdict", verdict},
                            {"message", replay_text(*r.result, 5)},
                            {"details", replay_json(*r.result)}};
    }
    run.log("replay " + r.property + ": " + verdict);
  }
  std::string verdict = replays.empty()                                  ? "skipped"
                        : reproduced == static_cast<int>(replays.size()) ? "reproduced"
                                                                         : "diverged";
  run.step("counterexample replay", verdict, ms_since(start),
           std::to_string(replays.size()) + " counterexamples, " + std::to_string(reproduced) +
               " reproduced, " + std::to_string(forced) + " values forced" +
               (failed ? ", " + std::to_string(failed) + " not replayable" : ""));
}

}  // namespace pdbt::mission::detail
