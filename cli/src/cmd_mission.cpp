// `pdbt mission MISSION.json [--runs N] [--out DIR] [--jobs J] [--seed S] [--format text|json]`:
// the whole verification of a mission in one command — policy check, tree lint, model checking
// of every property, a simulation campaign checked for conformance with the abstract model, the
// replay of every counterexample in the simulation — with a one-screen summary and a self-contained
// HTML report (DIR/report.html, plus the same data as DIR/report.json). Exit 0 only if everything
// holds; 1 something is violated or conflicting, 2 input error, 3 something is unknown.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "command.hpp"
#include "mission_report.hpp"
#include "pdbt/bt/lint.hpp"
#include "pdbt/bt/trace.hpp"
#include "pdbt/checker/checker.hpp"
#include "pdbt/checker/mc_explicit.hpp"
#include "pdbt/checker/mc_model.hpp"
#include "pdbt/checker/mc_trace.hpp"
#include "pdbt/checker/report.hpp"
#include "pdbt/sim/campaign.hpp"
#include "pdbt/sim/report.hpp"
#include "pdbt/sim/sim_mission.hpp"
#include "pdbt/sim/simulation.hpp"
#include "report_html.hpp"
#include "sim_conformance.hpp"
#include "sim_replay.hpp"

namespace pdbt::cli {
namespace {

using nlohmann::json;

struct MissionArgs {
  std::string mission;
  int runs = 20;
  int jobs = 2;
  std::uint64_t seed = 1;
  std::string out = "out/mission";
  std::string format = "text";
  std::uint64_t max_states = 100'000;
};

// The verdict of the whole mission: the worst step wins (violated > unknown > holds).
enum class Overall { Holds, Unknown, Violated };

struct MissionRun {
  const MissionArgs& args;
  json report = json::object();
  Overall overall = Overall::Holds;
  std::optional<checker::McResult> model_checking;  // kept for the counterexample replays

  void log(const std::string& line) { report["log"].push_back(line); }
  void note(const std::string& verdict) {
    if (verdict == "violated" || verdict == "conflicting" || verdict == "failed") {
      overall = Overall::Violated;
    } else if (verdict == "unknown" && overall == Overall::Holds) {
      overall = Overall::Unknown;
    }
  }
  void step(const std::string& name, const std::string& verdict, double ms,
            const std::string& size) {
    report["steps"].push_back(
        {{"name", name}, {"verdict", verdict}, {"time_ms", ms}, {"size", size}});
    note(verdict);
    log(name + ": " + verdict + " (" + size + ")");
  }
};

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void run_policy_check(MissionRun& run, const logic::PolicySet& policies) {
  auto start = std::chrono::steady_clock::now();
  checker::CheckResult result = checker::check(policies, {});
  if (result.internal_error) throw std::runtime_error(*result.internal_error);
  json check = json::parse(checker::to_json(policies, result));
  run.report["policies"] = policies_json(policies);
  run.report["policies"]["check"] = check;
  run.report["ontology"] = ontology_json(policies);
  run.step("policy check", checker::to_string(result.status), ms_since(start),
           std::to_string(policies.policies.size()) + " policies, " +
               std::to_string(result.conflicts.size()) + " conflicts/overrides, " +
               std::to_string(result.findings.size()) + " findings, " +
               std::to_string(result.stats.queries) + " Z3 queries");
}

// Lint findings are warnings about the tree's design (e.g. two children of a reactive node
// that can both be RUNNING); they are reported, and only a tree that does not load fails.
void run_lint(MissionRun& run, const bt::LoadedMission& loaded) {
  auto start = std::chrono::steady_clock::now();
  bt::LintOptions options;
  options.policies = &loaded.policies;
  options.mission_keys = static_cast<int>(loaded.mission.variables.size());
  std::vector<bt::LintFinding> findings = bt::lint_tree(loaded.document, loaded.tree, options);
  json diagnostics = json::array();
  bool load_error = false;
  for (const auto& f : findings) {
    const logic::Diagnostic& d = f.diagnostic;
    bool error = d.severity == logic::Severity::Error;
    load_error = load_error || error;
    diagnostics.push_back({{"rule", f.rule},
                           {"severity", error ? "error" : "warning"},
                           {"location", d.location.file + ":" + std::to_string(d.location.line) +
                                            ":" + std::to_string(d.location.column)},
                           {"message", d.message + " [" + f.rule + "]"}});
  }
  run.report["lint"] = {{"diagnostics", diagnostics}};
  std::string verdict = load_error ? "failed" : findings.empty() ? "clean" : "warning";
  run.step("tree lint", verdict, ms_since(start),
           std::to_string(loaded.tree.nodes.size()) + " nodes, " + std::to_string(findings.size()) +
               " findings");
}

void run_model_checking(MissionRun& run, const bt::LoadedMission& loaded,
                        const bt::PropertySet& properties) {
  auto start = std::chrono::steady_clock::now();
  auto model = checker::McModel::create(checker::spec_of(loaded, properties));
  if (!model.ok()) {
    for (const auto& d : model.diagnostics) run.log(logic::format(d));
    run.step("model checking", "unknown", ms_since(start), "the model could not be built");
    return;
  }
  checker::ExplicitOptions options;
  options.max_states = run.args.max_states;
  checker::McResult result = checker::check_explicit(**model.value, options);
  json props = json::array();
  for (const auto& p : result.properties) {
    std::string verdict = checker::to_string(p.verdict);
    props.push_back({{"name", p.name},
                     {"verdict", verdict},
                     {"bound", p.bound ? json(*p.bound) : json()},
                     {"engine", result.stats.engine},
                     {"states", result.stats.states},
                     {"depth", p.trace ? json(p.trace->steps.size()) : json(result.stats.depth)},
                     {"time_ms", result.stats.seconds * 1000},
                     {"message", p.message},
                     {"trace", p.trace ? bt::to_json(checker::to_trace(loaded, p)) : json()}});
    run.note(p.bound && p.verdict == checker::Verdict::Holds ? "unknown" : verdict);
    run.log("property " + p.name + ": " + verdict + (p.message.empty() ? "" : " — " + p.message));
  }
  run.report["properties"] = props;
  int violated = 0;
  for (const auto& p : result.properties) violated += p.verdict == checker::Verdict::Violated;
  run.step("model checking", violated ? "violated" : (result.stats.complete ? "holds" : "unknown"),
           ms_since(start),
           std::to_string(result.stats.states) + " states, depth " +
               std::to_string(result.stats.depth) + ", " + std::to_string(violated) + " of " +
               std::to_string(result.properties.size()) + " properties violated");
  run.model_checking = std::move(result);
}

json* property_entry(MissionRun& run, const std::string& name) {
  for (auto& p : run.report["properties"]) {
    if (p.value("name", "") == name) return &p;
  }
  return nullptr;
}

// Each counterexample is turned into a simulation scenario. A replay informs (does the
// violation happen in the physics world too?); the verdict itself is the model checker's.
void run_replays(MissionRun& run, const sim::SimMission& mission) {
  if (!run.model_checking) return;
  auto start = std::chrono::steady_clock::now();
  std::vector<CounterexampleReplay> replays =
      replay_counterexamples(mission, run.model_checking->properties);
  int reproduced = 0, forced = 0, failed = 0;
  for (const CounterexampleReplay& r : replays) {
    json* entry = property_entry(run, r.property);
    if (!r.result) {
      ++failed;
      std::string why = r.diagnostics.empty() ? "no result" : logic::format(r.diagnostics[0]);
      if (entry) (*entry)["replay"] = {{"verdict", "not run"}, {"message", why}};
      run.log("replay " + r.property + ": not run — " + why);
      continue;
    }
    reproduced += r.result->reproduced;
    forced += static_cast<int>(r.result->forced.size());
    std::string verdict = r.result->reproduced ? "reproduced" : "diverged";
    if (entry) {
      (*entry)["replay"] = {{"verdict", verdict},
                            {"message", replay_text(*r.result, 5)},
                            {"details", replay_json(*r.result)}};
    }
    run.log("replay " + r.property + ": " + verdict);
  }
  std::string verdict = replays.empty()                                  ? "skipped"
                        : reproduced == static_cast<int>(replays.size()) ? "reproduced"
                                                                         : "diverged";
  run.step("counterexample replay", verdict, ms_since(start),
           std::to_string(replays.size()) + " counterexamples, " + std::to_string(reproduced) +
               " reproduced, " + std::to_string(forced) + " values forced" +
               (failed ? ", " + std::to_string(failed) + " not replayable" : ""));
}

// A few runs replayed in full give the map plots and which nodes ever ticked.
void add_coverage_and_maps(MissionRun& run, const sim::SimMission& mission) {
  const bt::Tree& tree = mission.loaded.tree;
  std::vector<bool> ticked(tree.nodes.size(), false);
  json floors = json::array();
  int sample = std::min(run.args.runs, 5);
  for (int i = 0; i < sample; ++i) {
    std::uint64_t seed = run.args.seed + static_cast<std::uint64_t>(i);
    sim::Simulation simulation(mission.model(), mission.config(seed));
    sim::SimResult result = simulation.run();
    for (const auto& t : result.ticks) {
      for (const auto& e : t.events) ticked[static_cast<std::size_t>(e.node)] = true;
    }
    if (i == 0) {
      for (std::size_t f = 0; f < mission.world.floors.size(); ++f) {
        floors.push_back({{"name", mission.world.floors[f].name + " (run with seed " +
                                       std::to_string(seed) + ")"},
                          {"svg", sim::floor_svg(result, mission.world, static_cast<int>(f))}});
      }
    }
  }
  run.report["tree"] = tree_json(tree, mission.loaded.policies, ticked);
  run.report["simulation"]["floors"] = floors;
}

// The runs were checked tick by tick against the abstract model while they ran (same pass as
// the campaign, so the time is the campaign's). A deviating run means the abstraction or the
// bindings do not describe the simulated robot, so the verification above may not apply: that
// fails the mission.
void report_conformance(MissionRun& run, const CampaignConformance& conformance, double ms) {
  json deviations = json::array();
  for (const RunConformance& r : conformance.deviating) {
    deviations.push_back("seed " + std::to_string(r.seed) + ": " + conformance_text(r.result, 3));
  }
  run.report["conformance"] = {{"checked_runs", conformance.runs},
                               {"conforming", conformance.conforming},
                               {"deviations", deviations},
                               {"details", conformance_json(conformance)}};
  run.step("conformance", conformance.conforms() ? "conforms" : "failed", ms,
           std::to_string(conformance.runs) + " runs checked, " +
               std::to_string(conformance.deviating.size()) + " deviate from the model");
}

struct CheckedRuns {
  CampaignConformance conformance;
  double ms = 0;
};

CheckedRuns run_simulation(MissionRun& run, const sim::SimMission& mission) {
  auto start = std::chrono::steady_clock::now();
  sim::CampaignOptions options;
  options.first_seed = run.args.seed;
  options.runs = run.args.runs;
  options.jobs = run.args.jobs;
  CheckedCampaign checked = run_checked_campaign(mission, run.args.mission, options);
  const sim::CampaignResult& campaign = checked.campaign;
  json c = sim::campaign_json(campaign);
  int completed = 0;
  json times = json::array();
  for (const auto& r : campaign.runs) {
    completed += r.ending == sim::Ending::Success;
    times.push_back(r.time_s);
  }
  json violations = json::array();
  for (auto& [name, v] : c["aggregate"]["violations"].items()) {
    if (v.value("count", 0) == 0) continue;  // the aggregate lists every monitored property
    violations.push_back({{"property", name}, {"count", v["count"]}, {"seeds", v["seeds"]}});
  }
  run.report["simulation"]["runs"] = campaign.runs.size();
  run.report["simulation"]["completed"] = completed;
  run.report["simulation"]["times_s"] = times;
  run.report["simulation"]["violations"] = violations;
  run.report["simulation"]["campaign"] = c;
  add_coverage_and_maps(run, mission);
  double campaign_ms = ms_since(start);
  run.step("simulation campaign", violations.empty() ? "holds" : "violated", campaign_ms,
           std::to_string(campaign.runs.size()) + " runs, " + std::to_string(completed) +
               " completed, " + std::to_string(violations.size()) + " properties violated");
  return {std::move(checked.conformance), campaign_ms};
}

const char* overall_text(Overall o) {
  return o == Overall::Holds ? "holds" : o == Overall::Violated ? "violated" : "unknown";
}

int write_and_print(MissionRun& run) {
  run.report["status"] = overall_text(run.overall);
  std::filesystem::create_directories(run.args.out);
  std::ofstream(std::filesystem::path(run.args.out) / "report.json") << run.report.dump(2) << "\n";
  std::ofstream(std::filesystem::path(run.args.out) / "report.html")
      << render_report_html(run.report);
  if (run.args.format == "json") {
    std::cout << run.report.dump(2) << "\n";
  } else {
    std::cout << "pdbt mission " << run.args.mission << ": " << overall_text(run.overall) << "\n";
    for (const auto& s : run.report["steps"]) {
      std::printf("  %-22s %-12s %9.1f ms  %s\n", s["name"].get<std::string>().c_str(),
                  s["verdict"].get<std::string>().c_str(), s["time_ms"].get<double>(),
                  s["size"].get<std::string>().c_str());
    }
    for (const auto& p : run.report.value("properties", json::array())) {
      std::string bound = p["bound"].is_null() ? "" : " up to depth " + p["bound"].dump();
      std::printf("    %-34s %s%s\n", p["name"].get<std::string>().c_str(),
                  p["verdict"].get<std::string>().c_str(), bound.c_str());
    }
    std::cout << "report: " << (std::filesystem::path(run.args.out) / "report.html").string()
              << "\n";
  }
  return run.overall == Overall::Holds      ? kExitOk
         : run.overall == Overall::Violated ? kExitFindings
                                            : kExitUnknown;
}

int run_mission(const MissionArgs& args) {
  auto loaded = sim::load_sim_mission(args.mission);
  for (const auto& d : loaded.diagnostics) std::cerr << logic::format(d) << "\n";
  if (!loaded.ok()) return kExitInput;
  const sim::SimMission& mission = **loaded.value;
  MissionRun run{args, json::object(), Overall::Holds, std::nullopt};
  run.report["mission"] = args.mission;
  run.report["steps"] = json::array();
  run.report["log"] = json::array();
  run_policy_check(run, mission.loaded.policies);
  run_lint(run, mission.loaded);
  run_model_checking(run, mission.loaded, mission.properties);
  CheckedRuns runs = run_simulation(run, mission);
  run_replays(run, mission);
  report_conformance(run, runs.conformance, runs.ms);
  return write_and_print(run);
}

const CommandRegistration kMission{
    "mission", "check, verify and simulate a whole mission; write an HTML report",
    [](CLI::App& app) -> CommandRunner {
      auto args = std::make_shared<MissionArgs>();
      app.add_option("mission", args->mission, "mission file (mission.json)")->required();
      app.add_option("--runs", args->runs, "simulation runs in the campaign (default 20)")
          ->check(CLI::Range(1, 1000000));
      app.add_option("--jobs", args->jobs, "simulation threads (default 2)")
          ->check(CLI::Range(1, 256));
      app.add_option("--seed", args->seed, "seed of the first simulation run (default 1)");
      app.add_option("--out", args->out,
                     "folder for report.html and report.json (default out/mission)");
      app.add_option("--format", args->format, "text (default) | json")
          ->check(CLI::IsMember({"text", "json"}));
      app.add_option("--max-states", args->max_states,
                     "model-checking state cap (default 1e5; beyond it the verdict is unknown)");
      return [args] { return run_mission(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
