// `pdbt lint TREE [--mission M] [--models FILE] [--format text|json|sarif]`: static checks of a
// behavior tree (rules in bt/include/pdbt/bt/lint.hpp). Exit 0: no finding; 1: findings;
// 2: a file cannot be read or parsed.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string_view>

#include "command.hpp"
#include "path_options.hpp"
#include "pdbt/bt/json_form.hpp"
#include "pdbt/bt/lint.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/sarif.hpp"
#include "pdbt/mission/mission_file.hpp"

namespace pdbt::cli {
namespace {

struct LintArgs {
  std::string tree;
  std::string mission;
  std::string models;
  std::string format = "text";
};

// Unreadable files, malformed XML/JSON and XML that is not a BT.CPP file are input errors
// (exit 2); everything else is a finding under the rule bt::lint_rule gives it.
bool is_input_error(const logic::Diagnostic& d) {
  std::string_view code = d.code;
  return d.severity == logic::Severity::Error &&
         (code.starts_with("io/") || code.starts_with("xml/") || code.starts_with("json/"));
}

const char* level(logic::Severity s) {
  return s == logic::Severity::Error ? "error" : s == logic::Severity::Warning ? "warning" : "note";
}

void print_text(const std::vector<bt::LintFinding>& findings) {
  for (const auto& f : findings)
    std::cout << logic::format(f.diagnostic) << " [" << f.rule << "]\n";
  std::cout << findings.size() << " finding" << (findings.size() == 1 ? "" : "s") << "\n";
}

nlohmann::json to_json(const std::vector<bt::LintFinding>& findings) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& f : findings) {
    const auto& d = f.diagnostic;
    nlohmann::json j = {{"rule", f.rule},          {"severity", level(d.severity)},
                        {"message", d.message},    {"file", d.location.file},
                        {"line", d.location.line}, {"column", d.location.column}};
    if (!d.suggestion.empty()) j["suggestion"] = d.suggestion;
    out.push_back(j);
  }
  return {{"findings", out}, {"count", findings.size()}};
}

nlohmann::ordered_json to_sarif(const std::vector<bt::LintFinding>& findings) {
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  for (const auto& f : findings) {
    const auto& d = f.diagnostic;
    std::string text =
        d.message + (d.suggestion.empty() ? "" : " (did you mean '" + d.suggestion + "'?)");
    nlohmann::ordered_json region = {{"startLine", std::max(1, d.location.line)},
                                     {"startColumn", std::max(1, d.location.column)}};
    results.push_back({{"ruleId", f.rule},
                       {"level", level(d.severity)},
                       {"message", {{"text", text}}},
                       {"locations",
                        {{{"physicalLocation",
                           {{"artifactLocation", logic::sarif::artifact_location(d.location.file)},
                            {"region", region}}}}}}});
  }
  nlohmann::ordered_json run{
      {"tool", {{"driver", logic::sarif::driver("pdbt lint", nlohmann::ordered_json::array())}}},
      {"results", results}};
  return logic::sarif::log(run);
}

int run(const LintArgs& args) {
  std::vector<bt::LintFinding> findings;
  auto emit = [&](const std::vector<logic::Diagnostic>& diags) -> bool {
    bool input_error = false;
    for (const auto& d : diags) {
      if (is_input_error(d)) {
        std::cerr << logic::format(d) << "\n";
        input_error = true;
      } else {
        findings.push_back({bt::lint_rule(d), d});
      }
    }
    return input_error;
  };
  std::vector<bt::NodeModel> extra_models;
  if (!args.models.empty()) {
    auto models = bt::load_models_file(args.models);
    if (!models.ok()) {
      for (const auto& d : models.diagnostics) std::cerr << logic::format(d) << "\n";
      return kExitInput;
    }
    extra_models = std::move(*models.value);
  }
  if (!args.mission.empty()) {
    auto mission = pdbt::mission::load_mission(args.mission, args.tree);
    if (emit(mission.diagnostics) || (!mission.ok() && findings.empty())) return kExitInput;
    if (mission.ok()) {
      bt::LintOptions options;
      options.policies = &mission.value->policies;
      options.mission_keys = static_cast<int>(mission.value->mission.variables.size());
      options.models = &extra_models;
      auto more = bt::lint_tree(mission.value->document, mission.value->tree, options);
      findings.insert(findings.end(), more.begin(), more.end());
    }
  } else {
    auto doc = bt::load_tree_file(args.tree);
    if (emit(doc.diagnostics)) return kExitInput;
    if (doc.ok()) {
      auto tree = bt::build_tree(*doc.value);
      emit(tree.diagnostics);
      if (tree.ok()) {
        bt::LintOptions options;
        options.models = &extra_models;
        auto more = bt::lint_tree(*doc.value, *tree.value, options);
        findings.insert(findings.end(), more.begin(), more.end());
      }
    }
  }
  if (args.format == "json") {
    std::cout << to_json(findings).dump(2) << "\n";
  } else if (args.format == "sarif") {
    std::cout << to_sarif(findings).dump(2) << "\n";
  } else {
    print_text(findings);
  }
  return findings.empty() ? kExitOk : kExitFindings;
}

const CommandRegistration registration{
    "lint", "Static checks of a behavior tree (and its mission bindings)", [](CLI::App& app) {
      auto args = std::make_shared<LintArgs>();
      app.add_option("TREE", args->tree, "tree file (BT.CPP XML or pdbt JSON)")->required();
      app.add_option("--mission", args->mission, "mission whose policies and bindings apply");
      app.add_option("--models", args->models,
                     "XML file with a <TreeNodesModel> (e.g. Nav2's nav2_tree_nodes.xml)");
      app.add_option("--format", args->format, "output format")
          ->check(CLI::IsMember({"text", "json", "sarif"}))
          ->capture_default_str();
      add_allow_outside(app);
      return [args] { return run(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
