// The static steps of the pipeline: the policy check and the tree lint.
#include "pdbt/bt/lint.hpp"
#include "pdbt/mission/mission_report.hpp"
#include "pdbt/policy/checker.hpp"
#include "pdbt/policy/report.hpp"
#include "pipeline_run.hpp"

namespace pdbt::mission::detail {

using nlohmann::json;

void run_policy_check(PipelineRun& run, const logic::PolicySet& policies) {
  auto start = std::chrono::steady_clock::now();
  policy::CheckResult result = policy::check(policies, {});
  if (result.internal_error) throw std::runtime_error(*result.internal_error);
  json check = json::parse(policy::to_json(policies, result));
  run.report["policies"] = policies_json(policies);
  run.report["policies"]["check"] = check;
  run.report["ontology"] = ontology_json(policies);
  run.step("policy check", policy::to_string(result.status), ms_since(start),
           std::to_string(policies.policies.size()) + " policies, " +
               std::to_string(result.conflicts.size()) + " conflicts/overrides, " +
               std::to_string(result.findings.size()) + " findings, " +
               std::to_string(result.stats.queries) + " Z3 queries");
}

// Lint findings are warnings about the tree's design (e.g. two children of a reactive node
// that can both be RUNNING); they are reported, and only a tree that does not load fails.
void run_lint(PipelineRun& run, const bt::LoadedMission& loaded) {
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

}  // namespace pdbt::mission::detail
