// `pdbt run MISSION --script S.json [--format text|json] [--trace-out FILE] [--nodes
// all|leaves|none] [--max-memory MB] [--tick-mode once|exactly_once]`: runs the policy-gated
// tree under a script and prints every tick (docs/mission-format.md). Exit 0: the run ended
// normally; 1: a tick hit a BT.CPP logic error or never ended; 2: input; 3: stopped by
// --max-memory.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <optional>

#include "command.hpp"
#include "path_options.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/run_script.hpp"
#include "pdbt/bt/trace.hpp"
#include "pdbt/bt/trace_stream.hpp"
#include "pdbt/mission/mission_file.hpp"
#include "tick_mode_option.hpp"

namespace pdbt::cli {
namespace {

struct RunArgs {
  std::string mission;
  std::string script;
  std::string format = "text";
  std::string trace_out;
  std::string nodes = "all";
  std::uint64_t max_memory_mb = 4096;
  std::string tick_mode;
};

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : " ") + s;
  return out.empty() ? "-" : out;
}

void print_tick(const bt::TraceTick& t, const bt::Tree& tree, const std::string& nodes) {
  std::cout << "tick " << t.tick << "  root " << bt::to_string(t.root);
  if (!t.root_ticks.empty()) {  // tickOnce ticked the root again after a wake-up
    std::cout << "  (root ticks:";
    for (bt::Status s : t.root_ticks) std::cout << " " << bt::to_string(s);
    std::cout << ")";
  }
  std::cout << "\n";
  std::cout << "  facts: " << joined(t.facts) << "   orders: " << joined(t.orders) << "\n";
  std::cout << "  fired: " << joined(t.fired) << "\n";
  std::string statuses;
  for (const auto& [a, s] : t.statuses) statuses += (statuses.empty() ? "" : " ") + a + "=" + s;
  std::cout << "  statuses: " << (statuses.empty() ? "-" : statuses) << "\n";
  for (const auto& [p, q] : t.conflicts) std::cout << "  conflict: " << p << " vs " << q << "\n";
  for (const auto& e : t.executed)
    std::cout << "  executed: " << e.action << " by " << e.path << "\n";
  for (const auto& g : t.gated)
    std::cout << "  gated: " << g.action << " (" << g.status << ") at " << g.path << "\n";
  for (const auto& h : t.halted) std::cout << "  halted: " << h.path << "\n";
  if (!t.variables.empty()) {
    std::string vars;
    for (const auto& [k, v] : t.variables) vars += (vars.empty() ? "" : " ") + k + "=" + v;
    std::cout << "  variables: " << vars << "\n";
  }
  if (nodes != "none") {
    for (const auto& n : t.nodes) {
      if (nodes == "leaves" && tree.nodes[static_cast<std::size_t>(n.id)].child_count != 0)
        continue;
      std::cout << "    " << bt::to_string(n.status)
                << std::string(9 - std::string(bt::to_string(n.status)).size(), ' ') << n.path
                << "\n";
    }
  }
  if (!t.error.empty()) std::cout << "  error: " << t.error << "\n";
}

// Prints (and writes) each tick as it is run, so that memory does not grow with the run.
int run(const RunArgs& args) {
  auto mission = pdbt::mission::load_mission(args.mission);
  print(mission.diagnostics);
  if (!mission.ok()) return kExitInput;
  apply_tick_mode(args.tick_mode, *mission.value);
  auto script = bt::load_run_script_file(args.script, *mission.value);
  print(script.diagnostics);
  if (!script.ok()) return kExitInput;
  std::ofstream trace_file;
  std::optional<bt::TraceStreamWriter> to_file, to_stdout;
  if (!args.trace_out.empty()) {
    trace_file.open(args.trace_out, std::ios::binary);
    if (!trace_file) {
      std::cerr << args.trace_out << ": error: cannot write the trace\n";
      return kExitInput;
    }
    to_file.emplace(trace_file);
  }
  if (args.format == "json") to_stdout.emplace(std::cout);
  bt::Trace header;
  bt::TraceTick last;
  auto sink = [&](const bt::Trace& trace, const bt::TraceTick& tick) {
    if (to_file) to_file->tick(trace, tick);
    if (to_stdout) {
      to_stdout->tick(trace, tick);
    } else {
      print_tick(tick, mission.value->tree, args.nodes);
    }
    if (tick.tick == 1) header = trace;
    last = tick;
  };
  const std::string stopped =
      bt::run_mission(*mission.value, **script.value, sink, args.max_memory_mb);
  if (to_file) to_file->finish(header);
  if (to_stdout) {
    to_stdout->finish(header);
  } else if (stopped.empty()) {
    std::cout << "run ended at tick " << last.tick << ": root " << bt::to_string(last.root) << "\n";
  }
  if (trace_file.is_open() && !trace_file.flush()) {
    std::cerr << args.trace_out << ": error: cannot write the trace\n";
    return kExitInput;
  }
  if (!stopped.empty()) {
    std::cerr << "pdbt run: unknown: the run " << stopped << "\n";
    return kExitUnknown;
  }
  return !last.error.empty() ? kExitFindings : kExitOk;
}

const CommandRegistration registration{
    "run", "Run a mission's policy-gated tree under a script and print every tick",
    [](CLI::App& app) {
      auto args = std::make_shared<RunArgs>();
      app.add_option("MISSION", args->mission, "mission file (.json)")->required();
      app.add_option("--script", args->script,
                     "run script: facts, orders and leaf outcomes per tick")
          ->required();
      app.add_option("--format", args->format, "output format")
          ->check(CLI::IsMember({"text", "json"}))
          ->capture_default_str();
      app.add_option("--trace-out", args->trace_out,
                     "also write the trace (docs/trace-format.md) to FILE")
          ->check(output_file());
      app.add_option("--nodes", args->nodes, "which node returns to print in text")
          ->check(CLI::IsMember({"all", "leaves", "none"}))
          ->capture_default_str();
      app.add_option("--max-memory", args->max_memory_mb,
                     "stop with 'unknown' above MB of memory (default 4096; 0: none)");
      add_tick_mode(app, args->tick_mode);
      add_allow_outside(app);
      return [args] { return run(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
