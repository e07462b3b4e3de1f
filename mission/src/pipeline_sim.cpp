// The dynamic steps of the pipeline: the simulation campaign, checked run by run for
// conformance with the abstract model, and the coverage and floor maps of a few runs.
#include <algorithm>

#include "pdbt/mission/mission_report.hpp"
#include "pdbt/sim/campaign.hpp"
#include "pdbt/sim/report.hpp"
#include "pdbt/sim/simulation.hpp"
#include "pipeline_run.hpp"

namespace pdbt::mission::detail {

using nlohmann::json;

namespace {

// A few runs replayed in full give the map plots and which nodes ever ticked.
void add_coverage_and_maps(PipelineRun& run, const sim::SimMission& mission) {
  const bt::Tree& tree = mission.loaded.tree;
  std::vector<bool> ticked(tree.nodes.size(), false);
  json floors = json::array();
  int sample = std::min(run.options.runs, 5);
  for (int i = 0; i < sample; ++i) {
    std::uint64_t seed = run.options.seed + static_cast<std::uint64_t>(i);
    sim::Simulation simulation(mission.model(), mission.config(seed));
    sim::SimResult result = simulation.run();
    for (const auto& t : result.ticks) {
      for (const auto& e : t.events) ticked[static_cast<std::size_t>(e.node)] = true;
    }
    if (i == 0) {
      for (std::size_t f = 0; f < mission.world.floors.size(); ++f) {
        floors.push_back({{"name", mission.world.floors[f].name + " (run with seed " +
                                       std::to_string(seed) + ")"},
                          {"svg", sim::floor_svg(result, mission.world, static_cast<int>(f))}});
      }
    }
  }
  run.report["tree"] = tree_json(tree, mission.loaded.policies, ticked);
  run.report["simulation"]["floors"] = floors;
}

}  // namespace

CheckedRuns run_simulation(PipelineRun& run, const sim::SimMission& mission) {
  auto start = std::chrono::steady_clock::now();
  sim::CampaignOptions options;
  options.first_seed = run.options.seed;
  options.runs = run.options.runs;
  options.jobs = run.options.jobs;
  CheckedCampaign checked = run_checked_campaign(mission, run.options.mission_file, options);
  const sim::CampaignResult& campaign = checked.campaign;
  json c = sim::campaign_json(campaign);
  int completed = 0;
  json times = json::array();
  for (const auto& r : campaign.runs) {
    completed += r.ending == sim::Ending::Success;
    times.push_back(r.time_s);
  }
  json violations = json::array();
  for (auto& [name, v] : c["aggregate"]["violations"].items()) {
    if (v.value("count", 0) == 0) continue;  // the aggregate lists every monitored property
    violations.push_back({{"property", name}, {"count", v["count"]}, {"seeds", v["seeds"]}});
  }
  run.report["simulation"]["runs"] = campaign.runs.size();
  run.report["simulation"]["completed"] = completed;
  run.report["simulation"]["times_s"] = times;
  run.report["simulation"]["violations"] = violations;
  run.report["simulation"]["campaign"] = c;
  add_coverage_and_maps(run, mission);
  double campaign_ms = ms_since(start);
  run.step("simulation campaign", violations.empty() ? "holds" : "violated", campaign_ms,
           std::to_string(campaign.runs.size()) + " runs, " + std::to_string(completed) +
               " completed, " + std::to_string(violations.size()) + " properties violated");
  return {std::move(checked.conformance), campaign_ms};
}

// The runs were checked tick by tick against the abstract model while they ran (same pass as
// the campaign, so the time is the campaign's). A deviating run means the abstraction or the
// bindings do not describe the simulated robot, so the verification above may not apply: that
// fails the mission.
void report_conformance(PipelineRun& run, const CampaignConformance& conformance, double ms) {
  json deviations = json::array();
  for (const RunConformance& r : conformance.deviating) {
    deviations.push_back("seed " + std::to_string(r.seed) + ": " + conformance_text(r.result, 3));
  }
  run.report["conformance"] = {{"checked_runs", conformance.runs},
                               {"conforming", conformance.conforming},
                               {"deviations", deviations},
                               {"details", conformance_json(conformance)}};
  run.step("conformance", conformance.conforms() ? "conforms" : "failed", ms,
           std::to_string(conformance.runs) + " runs checked, " +
               std::to_string(conformance.deviating.size()) + " deviate from the model");
}

}  // namespace pdbt::mission::detail
