#pragma once
// Campaigns: many runs of one mission with consecutive seeds (randomized spawns, appearance
// times and detection noise), in parallel threads, summarised; shards for spreading a campaign
// over machines, and the merge of shards' JSON. Run i of a campaign uses seed first_seed + i, so
// `pdbt sim MISSION --seed S` reproduces any run alone.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/sim/sim_mission.hpp"

namespace pdbt::sim {

struct CampaignOptions {
  std::uint64_t first_seed = 1;
  int runs = 100;
  int jobs = 1;
  int shard = 0;        // this shard, 0-based ...
  int shard_count = 1;  // ... of this many: runs i with i % shard_count == shard
  /// Called from worker threads (serialised) after each run: (done, total).
  std::function<void(int, int)> progress;
  /// When set, every run records its trace and this is called with it from the worker thread
  /// that ran it (concurrently, not serialised): (index in CampaignResult::runs, seed, result).
  std::function<void(std::size_t, std::uint64_t, const SimResult&)> on_run;
  std::uint64_t max_memory_mb = 0;  // every run's SimConfig::max_memory_mb
};

struct RunSummary {
  std::uint64_t seed = 0;
  Ending ending = Ending::TimeLimit;
  int ticks = 0;
  double time_s = 0.0;
  double distance_m = 0.0;
  std::vector<std::string> violated;  // names of violated properties
};

struct CampaignResult {
  std::string mission;
  std::vector<std::string> properties;  // every monitored property, in order
  std::vector<RunSummary> runs;         // sorted by seed
};

/// Runs this shard's part of the campaign; deterministic whatever `jobs` is.
CampaignResult run_campaign(const SimMission& mission, const std::string& mission_file,
                            const CampaignOptions& options);

/// The summary of one finished run.
RunSummary summarize(const SimResult& result, std::uint64_t seed);

/// { "format": "pdbt-campaign", "version": 1, "mission", "properties", "runs": [...],
///   "aggregate": { "runs", "success_rate", "endings", "violations": { name: { "count",
///   "seeds" } }, "time_s": { "min", "median", "p90", "max" }, "distance_m": { "mean" } } }
nlohmann::json campaign_json(const CampaignResult& campaign);
/// Reads campaign JSON (a shard); errors are located in `file`.
logic::Result<CampaignResult> read_campaign(std::string_view text, const std::string& file);
/// Combines shards of one mission: runs are unioned by seed (a seed twice is an error).
logic::Result<CampaignResult> merge_campaigns(const std::vector<CampaignResult>& shards);

/// The summary table for a terminal.
std::string campaign_table(const CampaignResult& campaign);

}  // namespace pdbt::sim
