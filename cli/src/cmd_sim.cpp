// `pdbt sim MISSION [--seed S] [--trace-out F] [--svg-out DIR] [--format text|json]`: one run of
// the mission in the Box2D world (docs/simulation.md); exit 0 when every property held, 1 when
// one was violated, 2 on input errors.
// `pdbt sim MISSION --runs N [--jobs J] [--shard K/N] [--campaign-out F]`: a campaign of N seeds.
// `pdbt sim --merge A.json B.json ...`: combines campaign shards.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "pdbt/sim/campaign.hpp"
#include "pdbt/sim/report.hpp"
#include "pdbt/sim/sim_mission.hpp"

namespace pdbt::cli {
namespace {

struct SimArgs {
  std::string mission;
  std::uint64_t seed = 1;
  std::string trace_out;
  std::string svg_out;
  std::string format = "text";
  int runs = 0;
  int jobs = 1;
  std::string shard = "1/1";
  std::string campaign_out;
  std::vector<std::string> merge;
};

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (out) return true;
  std::cerr << path << ": error: cannot write file\n";
  return false;
}

int single_run(const SimArgs& args, const sim::SimMission& mission) {
  sim::Simulation simulation(mission.model(), mission.config(args.seed));
  sim::SimResult result = simulation.run();
  if (!args.trace_out.empty() &&
      !write_file(args.trace_out, sim::trace_json(result, mission.world, args.seed).dump(1))) {
    return kExitInput;
  }
  if (!args.svg_out.empty()) {
    std::filesystem::create_directories(args.svg_out);
    for (std::size_t f = 0; f < mission.world.floors.size(); ++f) {
      std::string path = args.svg_out + "/" + mission.world.floors[f].name + ".svg";
      if (!write_file(path, sim::floor_svg(result, mission.world, static_cast<int>(f)))) {
        return kExitInput;
      }
    }
  }
  if (args.format == "json") {
    std::cout << sim::summary_json(result, mission.world, args.seed).dump(2) << "\n";
  } else {
    std::cout << sim::summary_text(result, mission.world, args.seed);
  }
  if (result.summary.ending == sim::Ending::Error) return kExitInternal;
  return result.summary.any_violation ? kExitFindings : kExitOk;
}

void progress_bar(int done, int total) {
  int width = 40, filled = total > 0 ? done * width / total : width;
  std::fprintf(stderr, "\r[%s%s] %d/%d", std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
}

int report_campaign(const SimArgs& args, const sim::CampaignResult& campaign) {
  nlohmann::json j = sim::campaign_json(campaign);
  if (!args.campaign_out.empty() && !write_file(args.campaign_out, j.dump(1) + "\n")) {
    return kExitInput;
  }
  if (args.format == "json") {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << sim::campaign_table(campaign);
  }
  bool violated = std::any_of(campaign.runs.begin(), campaign.runs.end(),
                              [](const sim::RunSummary& r) { return !r.violated.empty(); });
  return violated ? kExitFindings : kExitOk;
}

int campaign(const SimArgs& args, const sim::SimMission& mission) {
  sim::CampaignOptions options;
  options.first_seed = args.seed;
  options.runs = args.runs;
  options.jobs = std::max(1, args.jobs);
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
  return report_campaign(args, sim::run_campaign(mission, args.mission, options));
}

int merge(const SimArgs& args) {
  std::vector<sim::CampaignResult> shards;
  for (const auto& file : args.merge) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      std::cerr << file << ": error: cannot read file\n";
      return kExitInput;
    }
    std::ostringstream text;
    text << in.rdbuf();
    auto shard = sim::read_campaign(text.str(), file);
    print(shard.diagnostics);
    if (!shard.ok()) return kExitInput;
    shards.push_back(std::move(*shard.value));
  }
  auto merged = sim::merge_campaigns(shards);
  print(merged.diagnostics);
  if (!merged.ok()) return kExitInput;
  return report_campaign(args, *merged.value);
}

int run(const SimArgs& args) {
  if (!args.merge.empty()) return merge(args);
  if (args.mission.empty()) {
    std::cerr << "pdbt sim: error: a MISSION is required (or --merge FILES)\n";
    return kExitInput;
  }
  auto loaded = sim::load_sim_mission(args.mission);
  print(loaded.diagnostics);
  if (!loaded.ok()) return kExitInput;
  const sim::SimMission& mission = **loaded.value;
  return args.runs > 0 ? campaign(args, mission) : single_run(args, mission);
}

const CommandRegistration registration{
    "sim", "Simulate a mission in a Box2D world: one run, a campaign of runs, or merge shards",
    [](CLI::App& app) {
      auto args = std::make_shared<SimArgs>();
      app.add_option("MISSION", args->mission, "mission file (.json) naming a world");
      app.add_option("--seed", args->seed, "seed of the run (first seed of a campaign)")
          ->capture_default_str();
      app.add_option("--trace-out", args->trace_out, "write the run's trace (with positions)");
      app.add_option("--svg-out", args->svg_out, "write one SVG per floor into DIR");
      app.add_option("--format", args->format, "output format")
          ->check(CLI::IsMember({"text", "json"}))
          ->capture_default_str();
      app.add_option("--runs", args->runs, "run a campaign of N seeds")->check(CLI::PositiveNumber);
      app.add_option("--jobs", args->jobs, "parallel runs in a campaign")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      app.add_option("--shard", args->shard, "run slice K of N of the campaign")
          ->capture_default_str();
      app.add_option("--campaign-out", args->campaign_out, "write the campaign JSON to FILE");
      app.add_option("--merge", args->merge, "merge campaign JSON files (shards)");
      return [args] { return run(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
