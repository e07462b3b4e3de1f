#pragma once
// Conformance of simulated runs to the abstract model, for the CLI (`pdbt sim
// --check-conformance`, `pdbt mission`): the simulation records each run's trace and the
// checker (checker/conformance.hpp) steps it on the model. Nothing here prints or exits.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdbt/mc/conformance.hpp"
#include "pdbt/sim/campaign.hpp"
#include "pdbt/sim/sim_mission.hpp"

namespace pdbt::mission {

/// Checks one simulated run (recorded with its trace) against the mission's model.
mc::ConformanceResult check_run_conformance(const sim::SimMission& mission,
                                            const sim::SimResult& run);

struct RunConformance {
  std::uint64_t seed = 0;
  mc::ConformanceResult result;
};

struct CampaignConformance {
  int runs = 0;                           // runs checked
  int conforming = 0;                     // runs without deviation
  std::vector<RunConformance> deviating;  // the other runs, by seed

  bool conforms() const { return deviating.empty(); }
};

/// A campaign (like sim::run_campaign) whose every run is also checked for conformance, in the
/// same pass (the runs record their traces).
struct CheckedCampaign {
  sim::CampaignResult campaign;
  CampaignConformance conformance;
};
CheckedCampaign run_checked_campaign(const sim::SimMission& mission,
                                     const std::string& mission_file,
                                     const sim::CampaignOptions& options);

/// Re-runs the runs of a finished campaign (by seed, in `jobs` threads; at most `max_runs`,
/// the first seeds) and checks each one.
CampaignConformance check_campaign_conformance(const sim::SimMission& mission,
                                               const sim::CampaignResult& campaign, int jobs = 1,
                                               int max_runs = 1 << 30);

/// { "conforms", "ticks", "ticks_checked", "stopped", "deviations": [ { "tick", "field",
///   "node", "model", "run", "message" } ] }
nlohmann::json conformance_json(const mc::ConformanceResult& result);
/// { "runs", "conforming", "deviating": [ { "seed", ...conformance_json } ] }
nlohmann::json conformance_json(const CampaignConformance& result);
/// In words: "conformance: 612 ticks, every tick a step of the model" or the deviations.
std::string conformance_text(const mc::ConformanceResult& result, std::size_t max = 10);
std::string conformance_text(const CampaignConformance& result, std::size_t max = 10);

}  // namespace pdbt::mission
