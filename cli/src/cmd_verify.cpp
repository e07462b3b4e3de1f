// `pdbt verify MISSION.json [--engine explicit|bmc|kind|auto] [--depth N] [--max-states N]
//  [--max-memory MB] [--format text|json] [--trace-out FILE]` (docs/verification.md):
// checks every property of the mission on the abstract model of its policy-gated tree.
// Exit 0 all hold, 1 some violated, 2 input error, 3 some unknown.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "command.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/property.hpp"
#include "pdbt/checker/checker.hpp"
#include "pdbt/checker/mc_explicit.hpp"
#include "pdbt/checker/mc_model.hpp"
#include "pdbt/checker/mc_trace.hpp"
#include "pdbt/checker/symbolic.hpp"

namespace pdbt::cli {
namespace {

struct VerifyArgs {
  std::string mission;
  std::string engine = "auto";
  int depth = 0;
  std::uint64_t max_states = 50'000'000;
  std::uint64_t max_memory_mb = 4096;
  std::string format = "text";
  std::string trace_out;
};

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// The atoms that changed from one tick to the next: "+Boobytrap -Weapon".
std::string changes(const std::vector<std::string>& before, const std::vector<std::string>& now) {
  std::string out;
  auto has = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  for (const auto& x : now) {
    if (!has(before, x)) out += " +" + x;
  }
  for (const auto& x : before) {
    if (!has(now, x)) out += " -" + x;
  }
  return out.empty() ? " (unchanged)" : out;
}

void print_trace(const bt::Trace& trace) {
  std::vector<std::string> facts, orders;
  for (const auto& t : trace.ticks) {
    std::cout << "    tick " << t.tick << ": root " << bt::to_string(t.root) << "\n";
    std::cout << "      facts:" << changes(facts, t.facts)
              << "   orders:" << changes(orders, t.orders) << "\n";
    facts = t.facts;
    orders = t.orders;
    if (!t.fired.empty()) {
      std::cout << "      fired:";
      for (const auto& p : t.fired) std::cout << " " << p;
      std::cout << "\n";
    }
    std::cout << "      statuses:";
    for (const auto& [action, status] : t.statuses) std::cout << " " << action << "=" << status;
    std::cout << "\n";
    for (const auto& n : t.nodes) {
      if (n.path.find('/') == std::string::npos && n.id != 0) continue;
      std::cout << "      " << bt::to_string(n.status) << "  " << n.path << "\n";
    }
    for (const auto& a : t.executed) {
      std::cout << "      executed " << a.action << " by " << a.path << "\n";
    }
    for (const auto& a : t.gated) {
      std::cout << "      gated    " << a.action << " (" << a.status << ") at " << a.path << "\n";
    }
    for (const auto& [name, value] : t.variables) {
      std::cout << "      " << name << " = " << value << "\n";
    }
    if (!t.error.empty()) std::cout << "      error: " << t.error << "\n";
  }
}

nlohmann::json pass_json(const checker::McPassStats& p) {
  return {
      {"properties", p.properties},
      {"states", p.states},
      {"transitions", p.transitions},
      {"executor_ticks", p.executor_ticks},
      {"depth", p.depth},
      {"complete", p.complete},
      {"seconds", p.seconds},
      {"store_bytes", p.store_bytes},
      {"bytes_per_state", p.bytes_per_state},
      {"bits_per_state", p.bits_per_state},
      {"stop_reason", p.stop_reason.empty() ? nlohmann::json() : nlohmann::json(p.stop_reason)}};
}

nlohmann::json stats_json(const checker::McStats& s) {
  nlohmann::json passes = nlohmann::json::array();
  for (const auto& p : s.passes) passes.push_back(pass_json(p));
  return {{"engine", s.engine},
          {"states", s.states},
          {"transitions", s.transitions},
          {"executor_ticks", s.executor_ticks},
          {"depth", s.depth},
          {"complete", s.complete},
          {"seconds", s.seconds},
          {"states_per_second", s.states_per_second},
          {"store_bytes", s.store_bytes},
          {"bytes_per_state", s.bytes_per_state},
          {"bits_per_state", s.bits_per_state},
          {"stop_reason", s.stop_reason.empty() ? nlohmann::json() : nlohmann::json(s.stop_reason)},
          {"passes", std::move(passes)}};
}

// One line per search pass when there are several (explicit engine).
void print_passes(const checker::McStats& s) {
  if (s.passes.size() < 2) return;
  for (const auto& p : s.passes) {
    std::string names;
    for (const auto& n : p.properties) names += (names.empty() ? "" : ", ") + n;
    if (names.size() > 60) names = names.substr(0, 57) + "...";
    std::cout << "  pass [" << names << "]: " << p.states << " states, depth " << p.depth
              << (p.complete ? " (complete)" : "") << ", " << fixed(p.seconds, 3) << " s, "
              << fixed(p.seconds > 0 ? double(p.states) / p.seconds : 0, 0) << " states/s, "
              << fixed(p.bytes_per_state, 1) << " bytes/state\n";
  }
}

// A conflict the static checker finds but no run reaches deserves a sentence.
std::string static_conflict_note(const logic::PolicySet& policies,
                                 const checker::PropertyResult& r) {
  if (r.verdict != checker::Verdict::Holds || r.bound) return "";
  checker::CheckOptions options;
  options.timeout_ms = 10000;
  options.findings = false;
  checker::CheckResult check = checker::check(policies, options);
  std::size_t unresolved = 0;
  for (const auto& c : check.conflicts) unresolved += !c.overridden;
  if (unresolved == 0) return "";
  return "the policies have " + std::to_string(unresolved) +
         " unresolved conflict(s) (pdbt check), but no run of this mission reaches one";
}

int run_verify(const VerifyArgs& args) {
  auto loaded = bt::load_mission(args.mission);
  print(loaded.diagnostics);
  if (!loaded.ok()) return kExitInput;
  const bt::LoadedMission& mission = *loaded.value;
  bt::PropertyScope scope = mission.property_scope();
  auto properties =
      bt::compile_properties(mission.mission.properties, scope, mission.mission.builtins);
  print(properties.diagnostics);
  if (!properties.ok()) return kExitInput;
  auto model = checker::McModel::create(checker::spec_of(mission, *properties.value));
  if (!model.ok()) {
    for (auto d : model.diagnostics) {
      d.location.file = args.mission;
      std::cerr << logic::format(d) << "\n";
    }
    return kExitInput;
  }
  checker::McResult result;
  if (args.engine == "bmc" || args.engine == "kind") {
    checker::SymbolicOptions symbolic;
    symbolic.engine =
        args.engine == "kind" ? checker::SymbolicEngine::Kind : checker::SymbolicEngine::Bmc;
    if (args.depth > 0) symbolic.depth = args.depth;
    result = checker::verify_symbolic(**model.value, symbolic);
  } else {
    // auto = explicit: exact and shortest traces; the Z3 engines are asked for explicitly.
    checker::ExplicitOptions options;
    options.max_states = args.max_states;
    options.max_memory_mb = args.max_memory_mb;
    options.max_depth = args.depth;
    result = checker::check_explicit(**model.value, options);
  }

  for (std::size_t i = 0; i < result.properties.size(); ++i) {
    const auto& p = properties.value->properties[i];
    auto& r = result.properties[i];
    if (p.builtin == bt::BuiltinProperty::NoReachableConflict) {
      std::string note = static_conflict_note(mission.policies, r);
      if (!note.empty()) r.message = note;
    }
  }
  bool violated = false, unknown = false;
  for (const auto& r : result.properties) {
    violated = violated || r.verdict == checker::Verdict::Violated;
    unknown = unknown || r.verdict == checker::Verdict::Unknown;
  }
  if (!args.trace_out.empty()) {
    const checker::PropertyResult* first = nullptr;
    for (const auto& r : result.properties) {
      if (!first && r.verdict == checker::Verdict::Violated && r.trace) first = &r;
    }
    if (first) {
      std::ofstream out(args.trace_out);
      if (!out) {
        std::cerr << args.trace_out << ": error: cannot write the trace\n";
        return kExitInput;
      }
      out << bt::to_json(checker::to_trace(mission, *first)).dump(2) << "\n";
    }
  }

  const checker::McStats& s = result.stats;
  if (args.format == "json") {
    nlohmann::json out = {{"mission", args.mission}, {"properties", nlohmann::json::array()}};
    for (std::size_t i = 0; i < result.properties.size(); ++i) {
      const auto& r = result.properties[i];
      const auto& p = properties.value->properties[i];
      out["properties"].push_back(
          {{"name", r.name},
           {"form", bt::to_string(p.form)},
           {"property", p.description()},
           {"verdict", checker::to_string(r.verdict)},
           {"bound", r.bound ? nlohmann::json(*r.bound) : nlohmann::json()},
           {"message", r.message},
           {"trace", r.trace ? bt::to_json(checker::to_trace(mission, r)) : nlohmann::json()}});
    }
    out["stats"] = stats_json(s);
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "verify " << args.mission << " (" << s.engine << " engine)\n";
    for (std::size_t i = 0; i < result.properties.size(); ++i) {
      const auto& r = result.properties[i];
      std::string verdict = checker::to_string(r.verdict);
      if (r.bound) verdict += " up to depth " + std::to_string(*r.bound);
      std::cout << "  " << verdict
                << std::string(verdict.size() < 10 ? 10 - verdict.size() : 1, ' ') << r.name;
      if (r.trace) std::cout << "  [" << r.trace->steps.size() << " ticks]";
      if (!r.message.empty()) std::cout << "  (" << r.message << ")";
      std::cout << "\n";
    }
    std::cout << "states " << s.states << ", transitions " << s.transitions << ", depth " << s.depth
              << (s.complete ? " (complete)" : "") << ", " << fixed(s.seconds, 3) << " s, "
              << fixed(s.states_per_second, 0) << " states/s, " << fixed(s.bytes_per_state, 1)
              << " bytes/state (" << s.bits_per_state << " bits packed)\n";
    print_passes(s);
    if (!s.stop_reason.empty()) std::cout << "search " << s.stop_reason << "\n";
    for (std::size_t i = 0; i < result.properties.size(); ++i) {
      const auto& r = result.properties[i];
      if (!r.trace) continue;
      const auto& p = properties.value->properties[i];
      std::cout << "\n"
                << (r.verdict == checker::Verdict::Violated ? "counterexample" : "witness")
                << " for " << r.name << ": " << p.description() << "\n";
      if (!r.trace->cause.empty()) std::cout << "  " << r.trace->cause << "\n";
      print_trace(checker::to_trace(mission, r));
    }
  }
  if (violated) return kExitFindings;
  return unknown ? kExitUnknown : kExitOk;
}

const CommandRegistration kVerify{
    "verify", "model-check a mission's properties on its policy-gated tree",
    [](CLI::App& app) -> CommandRunner {
      auto args = std::make_shared<VerifyArgs>();
      app.add_option("mission", args->mission, "mission file (mission.json)")->required();
      app.add_option("--engine", args->engine, "explicit | bmc | kind | auto (default)")
          ->check(CLI::IsMember({"explicit", "bmc", "kind", "auto"}));
      app.add_option("--depth", args->depth, "bound the search to N ticks (0: unbounded)")
          ->check(CLI::NonNegativeNumber);
      app.add_option("--max-states", args->max_states, "stop with 'unknown' after N states");
      app.add_option("--max-memory", args->max_memory_mb, "stop with 'unknown' above MB of states");
      app.add_option("--format", args->format, "text (default) | json")
          ->check(CLI::IsMember({"text", "json"}));
      app.add_option("--trace-out", args->trace_out,
                     "write the first counterexample (docs/trace-format.md) to FILE");
      return [args] { return run_verify(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
