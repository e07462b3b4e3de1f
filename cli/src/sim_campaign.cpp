// Campaigns of `pdbt sim`: many seeds (in parallel, optionally one shard of them) and the merge
// of shards, reported as one table or JSON document.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "outcome_exit.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/mission/sim_conformance.hpp"
#include "pdbt/sim/campaign.hpp"
#include "pdbt/sim/report.hpp"
#include "sim_command.hpp"

namespace pdbt::cli::sim_command {
namespace {

using pdbt::mission::CampaignConformance;
using pdbt::mission::CheckedCampaign;
using pdbt::mission::conformance_json;
using pdbt::mission::conformance_text;
using pdbt::mission::run_checked_campaign;

void progress_bar(int done, int total) {
  int width = 40, filled = total > 0 ? done * width / total : width;
  std::fprintf(stderr, "\r[%s%s] %d/%d", std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
}

int report_campaign(const SimArgs& args, const sim::CampaignResult& campaign,
                    const CampaignConformance* conformance = nullptr) {
  nlohmann::json j = sim::campaign_json(campaign);
  if (conformance) j["conformance"] = conformance_json(*conformance);
  if (!args.campaign_out.empty() && !write_file(args.campaign_out, j.dump(1) + "\n")) {
    return kExitInput;
  }
  if (args.format == "json") {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << sim::campaign_table(campaign);
    if (conformance) std::cout << conformance_text(*conformance);
  }
  bool violated = std::any_of(campaign.runs.begin(), campaign.runs.end(),
                              [](const sim::RunSummary& r) { return !r.violated.empty(); });
  auto capped = std::count_if(campaign.runs.begin(), campaign.runs.end(),
                              [](const auto& r) { return r.ending == sim::Ending::MemoryLimit; });
  if (capped > 0 && !violated) {
    std::cerr << "pdbt sim: unknown: " << capped << " of " << campaign.runs.size()
              << " runs stopped above --max-memory " << args.max_memory_mb << " MB\n";
    return kExitUnknown;
  }
  return with_conformance(violated ? kExitFindings : kExitOk,
                          !conformance || conformance->conforms());
}

}  // namespace

int campaign(const SimArgs& args, const sim::SimMission& mission) {
  sim::CampaignOptions options;
  options.first_seed = args.seed;
  options.runs = args.runs;
  options.jobs = std::max(1, args.jobs);
  options.max_memory_mb = args.max_memory_mb;
  int k = 0, n = 0;
  char slash = 0;
  std::istringstream shard(args.shard);
  if (!(shard >> k >> slash >> n) || slash != '/' || n < 1 || k < 1 || k > n) {
    std::cerr << "pdbt sim: error: --shard must be K/N with 1 <= K <= N, got '" << args.shard
              << "'\n";
    return kExitInput;
  }
  options.shard = k - 1;
  options.shard_count = n;
  if (isatty(STDERR_FILENO)) options.progress = progress_bar;
  if (args.check_conformance) {
    CheckedCampaign checked = run_checked_campaign(mission, args.mission, options);
    return report_campaign(args, checked.campaign, &checked.conformance);
  }
  return report_campaign(args, sim::run_campaign(mission, args.mission, options));
}

int merge(const SimArgs& args) {
  std::vector<sim::CampaignResult> shards;
  for (const auto& file : args.merge) {
    std::vector<logic::Diagnostic> unread;
    auto text = logic::read_input_file(file, unread);
    print(unread);
    if (!text) return kExitInput;
    auto shard = sim::read_campaign(*text, file);
    print(shard.diagnostics);
    if (!shard.ok()) return kExitInput;
    shards.push_back(std::move(*shard.value));
  }
  auto merged = sim::merge_campaigns(shards);
  print(merged.diagnostics);
  if (!merged.ok()) return kExitInput;
  return report_campaign(args, *merged.value);
}

}  // namespace pdbt::cli::sim_command
