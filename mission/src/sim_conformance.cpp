// Conformance of simulated runs (sim_conformance.hpp).
#include "pdbt/mission/sim_conformance.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <sstream>
#include <thread>

namespace pdbt::mission {

mc::ConformanceResult check_run_conformance(const sim::SimMission& mission,
                                            const sim::SimResult& run) {
  return mc::check_conformance(mission.loaded, run.trace);
}

namespace {

CampaignConformance collect(std::vector<RunConformance>& runs) {
  CampaignConformance out;
  out.runs = static_cast<int>(runs.size());
  for (auto& r : runs) {
    if (r.result.conforms()) {
      ++out.conforming;
    } else {
      out.deviating.push_back(std::move(r));
    }
  }
  std::sort(out.deviating.begin(), out.deviating.end(),
            [](const RunConformance& a, const RunConformance& b) { return a.seed < b.seed; });
  return out;
}

}  // namespace

CheckedCampaign run_checked_campaign(const sim::SimMission& mission,
                                     const std::string& mission_file,
                                     const sim::CampaignOptions& options) {
  std::vector<RunConformance> runs;
  std::mutex lock;
  sim::CampaignOptions o = options;
  o.on_run = [&](std::size_t, std::uint64_t seed, const sim::SimResult& result) {
    RunConformance r{seed, check_run_conformance(mission, result)};
    std::lock_guard<std::mutex> guard(lock);
    runs.push_back(std::move(r));
  };
  CheckedCampaign out;
  out.campaign = sim::run_campaign(mission, mission_file, o);
  out.conformance = collect(runs);
  return out;
}

CampaignConformance check_campaign_conformance(const sim::SimMission& mission,
                                               const sim::CampaignResult& campaign, int jobs,
                                               int max_runs) {
  std::size_t n = std::min(campaign.runs.size(), static_cast<std::size_t>(std::max(0, max_runs)));
  std::vector<RunConformance> runs(n);
  std::atomic<std::size_t> next{0};
  sim::MissionModel model = mission.model();
  auto worker = [&]() {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      std::uint64_t seed = campaign.runs[i].seed;
      sim::Simulation simulation(model, mission.config(seed));
      while (simulation.step()) {
      }
      runs[i] = {seed, check_run_conformance(mission, simulation.result())};
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  return collect(runs);
}

nlohmann::json conformance_json(const mc::ConformanceResult& r) {
  nlohmann::json deviations = nlohmann::json::array();
  for (const auto& d : r.deviations) {
    deviations.push_back({{"tick", d.tick},
                          {"field", d.field},
                          {"node", d.node},
                          {"model", d.expected},
                          {"run", d.actual},
                          {"message", d.message}});
  }
  return {{"conforms", r.conforms()},
          {"ticks", r.ticks},
          {"ticks_checked", r.ticks_checked},
          {"stopped", r.stopped},
          {"deviations", std::move(deviations)}};
}

nlohmann::json conformance_json(const CampaignConformance& r) {
  nlohmann::json deviating = nlohmann::json::array();
  for (const auto& run : r.deviating) {
    nlohmann::json j = conformance_json(run.result);
    j["seed"] = run.seed;
    deviating.push_back(std::move(j));
  }
  return {{"runs", r.runs}, {"conforming", r.conforming}, {"deviating", std::move(deviating)}};
}

std::string conformance_text(const mc::ConformanceResult& r, std::size_t max) {
  std::ostringstream o;
  if (r.conforms()) {
    o << "conformance: " << r.ticks << " ticks, every tick a step of the abstract model\n";
    return o.str();
  }
  o << "conformance: " << r.deviations.size() << " deviation(s) from the abstract model in "
    << r.ticks_checked << " of " << r.ticks << " ticks checked"
    << (r.stopped ? " (checking stopped: the run left the model's state)" : "") << "\n";
  for (std::size_t i = 0; i < r.deviations.size() && i < max; ++i) {
    o << "  " << mc::describe(r.deviations[i]) << "\n";
  }
  if (r.deviations.size() > max) o << "  ... " << r.deviations.size() - max << " more\n";
  return o.str();
}

std::string conformance_text(const CampaignConformance& r, std::size_t max) {
  std::ostringstream o;
  o << "conformance: " << r.conforming << " of " << r.runs
    << " runs conform to the abstract model\n";
  for (std::size_t i = 0; i < r.deviating.size() && i < max; ++i) {
    const auto& d = r.deviating[i].result.deviations;
    o << "  seed " << r.deviating[i].seed << ": "
      << (d.empty() ? std::string("?") : mc::describe(d.front())) << "\n";
  }
  if (r.deviating.size() > max) o << "  ... " << r.deviating.size() - max << " more runs\n";
  return o.str();
}

}  // namespace pdbt::mission
