// `pdbt sim MISSION [--seed S] [--trace-out F] [--svg-out DIR] [--format text|json]`: one run of
// the mission in the Box2D world (docs/simulation.md); exit 0 when every property held, 1 when
// one was violated, 2 on input errors.
// `pdbt sim MISSION --runs N [--jobs J] [--shard K/N] [--campaign-out F]`: a campaign of N seeds.
// `pdbt sim --merge A.json B.json ...`: combines campaign shards.
// `pdbt sim MISSION --replay TRACE [--no-force]`: a counterexample of `pdbt verify` as a
// scenario; exit 1 when its violation reproduces, 0 when the property held on the trace's
// ticks, 3 when the world departed from the trace and the property held (inconclusive).
// `--check-conformance` (any run, campaign or replay): every tick of the runs is checked to be a
// step of the abstract model; a deviation makes the exit code 1.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "command.hpp"
#include "outcome_exit.hpp"
#include "path_options.hpp"
#include "pdbt/logic/file_name.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/mission/mission_file.hpp"
#include "pdbt/mission/sim_conformance.hpp"
#include "pdbt/mission/sim_replay.hpp"
#include "pdbt/sim/campaign.hpp"
#include "pdbt/sim/report.hpp"
#include "pdbt/sim/sim_mission.hpp"

namespace pdbt::cli {
namespace {

using pdbt::mission::CampaignConformance;
using pdbt::mission::check_run_conformance;
using pdbt::mission::CheckedCampaign;
using pdbt::mission::conformance_json;
using pdbt::mission::conformance_text;
using pdbt::mission::replay_json;
using pdbt::mission::replay_outcome;
using pdbt::mission::replay_text;
using pdbt::mission::run_checked_campaign;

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
  std::string replay;
  bool no_force = false;
  bool check_conformance = false;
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

// --trace-out and --svg-out of one run; false when a file cannot be written.
bool write_run_files(const SimArgs& args, const sim::SimMission& mission,
                     const sim::SimResult& result) {
  if (!args.trace_out.empty() &&
      !write_file(args.trace_out, sim::trace_json(result, mission.world, args.seed).dump(1))) {
    return false;
  }
  if (!args.svg_out.empty()) {
    std::error_code error;
    std::filesystem::create_directories(args.svg_out, error);
    std::vector<std::string> floors;
    for (const auto& floor : mission.world.floors) floors.push_back(floor.name);
    auto names = logic::file_names_for(floors, ".svg");
    for (std::size_t f = 0; f < names.size(); ++f) {
      std::string path = (std::filesystem::path(args.svg_out) / names[f]).string();
      if (!write_file(path, sim::floor_svg(result, mission.world, static_cast<int>(f)))) {
        return false;
      }
    }
  }
  return true;
}

// A non-conforming run turns "ok" into "findings".
int with_conformance(int code, bool conforms) {
  return code == kExitOk && !conforms ? kExitFindings : code;
}

int single_run(const SimArgs& args, const sim::SimMission& mission) {
  sim::Simulation simulation(mission.model(), mission.config(args.seed));
  sim::SimResult result = simulation.run();
  if (!write_run_files(args, mission, result)) return kExitInput;
  std::optional<mc::ConformanceResult> conformance;
  if (args.check_conformance) conformance = check_run_conformance(mission, result);
  if (args.format == "json") {
    nlohmann::json j = sim::summary_json(result, mission.world, args.seed);
    if (conformance) j["conformance"] = conformance_json(*conformance);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << sim::summary_text(result, mission.world, args.seed);
    if (conformance) std::cout << conformance_text(*conformance);
  }
  if (result.summary.ending == sim::Ending::Error) return kExitInternal;
  int code = result.summary.any_violation ? kExitFindings : kExitOk;
  return with_conformance(code, !conformance || conformance->conforms());
}

int replay_run(const SimArgs& args, const sim::SimMission& mission) {
  auto trace = sim::load_replay_trace(mission, args.replay);
  print(trace.diagnostics);
  if (!trace.ok()) return kExitInput;
  sim::ReplayOptions options;
  options.force = !args.no_force;
  options.seed = args.seed;
  auto replayed = sim::replay(mission, *trace.value, options);
  print(replayed.diagnostics);
  if (!replayed.ok()) return kExitInput;
  const sim::ReplayResult& r = *replayed.value;
  if (!write_run_files(args, mission, r.run)) return kExitInput;
  std::optional<mc::ConformanceResult> conformance;
  if (args.check_conformance) conformance = check_run_conformance(mission, r.run);
  if (args.format == "json") {
    nlohmann::json j = replay_json(r);
    if (conformance) j["conformance"] = conformance_json(*conformance);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << replay_text(r);
    if (conformance) std::cout << conformance_text(*conformance);
  }
  if (r.run.summary.ending == sim::Ending::Error) return kExitInternal;
  return with_conformance(exit_code_of(replay_outcome(r)), !conformance || conformance->conforms());
}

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
  return with_conformance(violated ? kExitFindings : kExitOk,
                          !conformance || conformance->conforms());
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

int run(const SimArgs& args) {
  if (!args.merge.empty()) return merge(args);
  if (args.mission.empty()) {
    std::cerr << "pdbt sim: error: a MISSION is required (or --merge FILES)\n";
    return kExitInput;
  }
  auto loaded = pdbt::mission::load_sim_mission(args.mission);
  print(loaded.diagnostics);
  if (!loaded.ok()) return kExitInput;
  const sim::SimMission& mission = **loaded.value;
  if (!args.replay.empty()) {
    if (args.runs > 0) {
      std::cerr
          << "pdbt sim: error: --replay replays one trace; it cannot be combined with --runs\n";
      return kExitInput;
    }
    return replay_run(args, mission);
  }
  return args.runs > 0 ? campaign(args, mission) : single_run(args, mission);
}

const CommandRegistration registration{
    "sim", "Simulate a mission in a Box2D world: one run, a campaign of runs, or merge shards",
    [](CLI::App& app) {
      auto args = std::make_shared<SimArgs>();
      app.add_option("MISSION", args->mission, "mission file (.json) naming a world");
      app.add_option("--seed", args->seed, "seed of the run (first seed of a campaign)")
          ->capture_default_str();
      app.add_option("--trace-out", args->trace_out, "write the run's trace (with positions)")
          ->check(output_file());
      app.add_option("--svg-out", args->svg_out, "write one SVG per floor into DIR")
          ->check(output_folder());
      app.add_option("--format", args->format, "output format")
          ->check(CLI::IsMember({"text", "json"}))
          ->capture_default_str();
      app.add_option("--runs", args->runs, "run a campaign of N seeds")->check(CLI::PositiveNumber);
      app.add_option("--jobs", args->jobs, "parallel runs in a campaign")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      app.add_option("--shard", args->shard, "run slice K of N of the campaign")
          ->capture_default_str();
      app.add_option("--campaign-out", args->campaign_out, "write the campaign JSON to FILE")
          ->check(output_file());
      app.add_option("--merge", args->merge, "merge campaign JSON files (shards)");
      app.add_option("--replay", args->replay,
                     "replay a counterexample trace (pdbt verify --trace-out) as a scenario");
      app.add_flag("--no-force", args->no_force,
                   "replay without forcing leaf outcomes, gates and facts to the trace's");
      app.add_flag("--check-conformance", args->check_conformance,
                   "check that every tick of the runs is a step of the abstract model");
      add_allow_outside(app);
      return [args] { return run(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
