// `pdbt sim MISSION [--seed S] [--trace-out F] [--svg-out DIR] [--format text|json]`: one run of
// the mission in the Box2D world (docs/simulation.md); exit 0 when every property held, 1 when
// one was violated, 2 on input errors.
// `pdbt sim MISSION --runs N [--jobs J] [--shard K/N] [--campaign-out F]`: a campaign of N seeds.
// `pdbt sim --merge A.json B.json ...`: combines campaign shards.
// `pdbt sim MISSION --replay TRACE [--no-force]`: a counterexample of `pdbt verify` as a
// scenario; exit 1 when its violation reproduces, 0 when the property held on the trace's
// ticks, 3 when the world departed from the trace and the property held (inconclusive).
// `--max-memory MB` (runs and campaigns): a run whose record outgrows it stops; exit 3.
// `--tick-mode once|exactly_once` replaces the mission's tick mode.
// `--check-conformance` (any run, campaign or replay): every tick of the runs is checked to be a
// step of the abstract model; a deviation makes the exit code 1.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "outcome_exit.hpp"
#include "path_options.hpp"
#include "pdbt/mission/mission_file.hpp"
#include "sim_command.hpp"
#include "tick_mode_option.hpp"

namespace pdbt::cli {
namespace {

using sim_command::SimArgs;

int run(const SimArgs& args) {
  using namespace sim_command;
  if (!args.merge.empty()) return merge(args);
  if (args.mission.empty()) {
    std::cerr << "pdbt sim: error: a MISSION is required (or --merge FILES)\n";
    return kExitInput;
  }
  auto loaded = pdbt::mission::load_sim_mission(args.mission);
  print(loaded.diagnostics);
  if (!loaded.ok()) return kExitInput;
  apply_tick_mode(args.tick_mode, (**loaded.value).loaded);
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
      app.add_option("--max-memory", args->max_memory_mb,
                     "stop a run with 'unknown' above MB of memory (default 4096; 0: none)");
      add_tick_mode(app, args->tick_mode);
      add_allow_outside(app);
      return [args] { return run(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
