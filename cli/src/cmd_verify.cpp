// `pdbt verify MISSION.json [--engine explicit|bmc|kind|pdr|auto] [--jobs N] [--depth N]
//  [--max-states N] [--max-memory MB] [--timeout S] [--format text|json] [--trace-out FILE]
//  [--show-invariant] [--progress] [--tick-mode once|exactly_once] [--probabilistic [--samples N]
//  [--seed S]]`
// (docs/verification.md):
// checks every property of the mission on the abstract model of its policy-gated tree
// (mission/verification.hpp), or with --probabilistic its probabilistic properties on the
// DTMC / MDP (verify_probabilistic.hpp). Exit 0 all hold, 1 some violated, 2 input error, 3
// some unknown.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "abandoned_exit.hpp"
#include "command.hpp"
#include "interrupt.hpp"
#include "outcome_exit.hpp"
#include "path_options.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/property.hpp"
#include "pdbt/mc/trace.hpp"
#include "pdbt/mission/mission_file.hpp"
#include "pdbt/mission/verification.hpp"
#include "tick_mode_option.hpp"
#include "verify_probabilistic.hpp"

namespace pdbt::cli {
namespace {

struct VerifyArgs {
  std::string mission;
  std::string engine = "auto";
  mission::VerifyOptions options;
  std::string format = "text";
  std::string trace_out;
  std::string tick_mode;
  bool progress = false;
  bool show_invariant = false;
  bool probabilistic = false;
  ProbabilisticArgs prob;
};

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

// auto: the portfolio, each property decided by the first engine that settles it.
mission::Engine engine_of(const std::string& name) {
  if (name == "bmc") return mission::Engine::Bmc;
  if (name == "kind") return mission::Engine::KInduction;
  if (name == "pdr") return mission::Engine::Pdr;
  if (name == "explicit") return mission::Engine::Explicit;
  return mission::Engine::Auto;
}

bool write_trace(const VerifyArgs& args, const bt::LoadedMission& loaded,
                 const mc::McResult& result) {
  const mc::PropertyResult* first = mission::first_counterexample(result);
  if (args.trace_out.empty() || !first) return true;
  std::ofstream out(args.trace_out);
  if (!out) {
    std::cerr << args.trace_out << ": error: cannot write the trace\n";
    return false;
  }
  out << bt::to_json(mc::to_trace(loaded, *first)).dump(2) << "\n";
  return true;
}

int run_verify(VerifyArgs args) {
  auto loaded = pdbt::mission::load_mission(args.mission);
  print(loaded.diagnostics);
  if (!loaded.ok()) return kExitInput;
  apply_tick_mode(args.tick_mode, *loaded.value);
  const bt::LoadedMission& m = *loaded.value;
  if (args.probabilistic) {
    args.prob.format = args.format;
    args.prob.max_states = args.options.max_states;
    args.prob.timeout_seconds = args.options.timeout_seconds;
    args.prob.trace_out = args.trace_out;
    return run_probabilistic(m, args.prob);
  }
  auto properties =
      bt::compile_properties(m.mission.properties, m.property_scope(), m.mission.builtins);
  print(properties.diagnostics);
  if (!properties.ok()) return kExitInput;
  // Said, not silently skipped: they are answered by another command line.
  if (const std::size_t n = m.mission.probabilistic_properties.size(); n > 0)
    std::cerr << "pdbt verify: note: " << n << " probabilistic propert"
              << (n == 1 ? "y is" : "ies are") << " checked only with --probabilistic\n";
  args.options.engine = engine_of(args.engine);
  InterruptScope interrupt;
  args.options.interrupt = interrupt.flag();
  if (progress_wanted(args.progress)) {
    args.options.progress = [](const mc::Progress& p) {
      std::cerr << "verify: " << mission::progress_text(p) << std::endl;
    };
  }
  auto verified = mission::verify_mission(m, *properties.value, args.mission, args.options);
  print(verified.diagnostics);
  if (!verified.ok()) return kExitInput;
  mc::McResult& result = *verified.value;
  if (!args.show_invariant) {
    for (auto& r : result.properties) r.invariant.clear();
  }
  if (!write_trace(args, m, result)) return end_now_if_abandoned(result.stats, kExitInput);
  if (args.format == "json") {
    std::cout << mission::verification_json(m, *properties.value, args.mission, result).dump(2)
              << "\n";
  } else {
    std::cout << mission::verification_text(m, *properties.value, args.mission, result);
  }
  return end_now_if_abandoned(result.stats, exit_code_of(mission::outcome_of(result)));
}

const CommandRegistration kVerify{
    "verify", "model-check a mission's properties on its policy-gated tree",
    [](CLI::App& app) -> CommandRunner {
      auto args = std::make_shared<VerifyArgs>();
      app.add_option("mission", args->mission, "mission file (mission.json)")->required();
      app.add_option("--engine", args->engine, "explicit | bmc | kind | pdr | auto (default)")
          ->check(CLI::IsMember({"explicit", "bmc", "kind", "pdr", "auto"}));
      app.add_option("--jobs", args->options.jobs,
                     "auto: engine threads, 1 explicit, 2 adds kind, 3 pdr, 4 bmc (default: cores)")
          ->check(CLI::PositiveNumber);
      app.add_option("--depth", args->options.depth, "bound the search to N ticks (0: unbounded)")
          ->check(CLI::NonNegativeNumber);
      app.add_option("--max-states", args->options.max_states,
                     "stop with 'unknown' after N states");
      app.add_option("--max-memory", args->options.max_memory_mb,
                     "stop with 'unknown' above MB of states");
      app.add_option("--timeout", args->options.timeout_seconds,
                     "stop with 'unknown' after S seconds, every engine (default: none)")
          ->check(CLI::NonNegativeNumber);
      app.add_option("--format", args->format, "text (default) | json")
          ->check(CLI::IsMember({"text", "json"}));
      app.add_option("--trace-out", args->trace_out,
                     "write the first counterexample (docs/trace-format.md) to FILE")
          ->check(output_file());
      app.add_flag("--show-invariant", args->show_invariant,
                   "print the inductive invariant of every property PDR proved");
      app.add_flag("--progress", args->progress,
                   "a progress line on stderr about once a second (default: when a terminal)");
      add_tick_mode(app, args->tick_mode);
      app.add_flag("--probabilistic", args->probabilistic,
                   "the probabilistic properties on the mission's DTMC / MDP");
      app.add_option("--samples", args->prob.samples,
                     "with --probabilistic: also N Monte Carlo runs (99 % intervals)")
          ->check(CLI::PositiveNumber);
      app.add_option("--seed", args->prob.seed, "with --samples: the random seed (default 1)");
      add_allow_outside(app);
      return [args] { return run_verify(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
