// `pdbt check FILE [--format text|json|sarif] [--timeout-ms N]`: finds unresolved deontic
// conflicts (exit 1), overrides and findings (information), with minimal witnesses (docs/cli.md).
#include <CLI/CLI.hpp>
#include <iostream>

#include "command.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/policy/checker.hpp"
#include "pdbt/policy/report.hpp"

namespace pdbt::cli {
namespace {

struct CheckArgs {
  std::string file;
  std::string format = "text";
  std::int64_t timeout_ms = 60000;
  std::string ontology;  // for .drl input
  std::string mapping;   // for .drl input
  bool salience_as_levels = false;
};

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

bool is_drl(const std::string& file) {
  return file.size() > 4 && file.compare(file.size() - 4, 4, ".drl") == 0;
}

// The policy set of FILE: a .policy file, or Drools rules over the --ontology's vocabulary with
// locations pointing into the .drl file.
logic::Result<logic::PolicySet> load(const CheckArgs& args) {
  if (!is_drl(args.file)) return logic::parse_policy_file(args.file);
  logic::Result<logic::PolicySet> failed;
  auto error = [&](std::string message) {
    failed.diagnostics.push_back({logic::Severity::Error,
                                  {args.file, 0, 0},
                                  std::move(message),
                                  {},
                                  logic::codes::kDrlNeedsOntology});
    return failed;
  };
  if (args.ontology.empty()) return error("checking Drools rules needs --ontology FILE.policy");
  logic::drl::ImportOptions options;
  options.salience_as_levels = args.salience_as_levels;
  if (!args.mapping.empty()) {
    auto mapping = logic::drl::load_mapping_file(args.mapping);
    if (!mapping.ok()) return {std::nullopt, mapping.diagnostics};
    options.mapping = std::move(*mapping.value);
  }
  auto ontology = logic::parse_policy_file(args.ontology);
  if (!ontology.ok()) return ontology;
  auto imported = logic::drl::import_file(args.file, *ontology.value, options);
  imported.diagnostics.insert(imported.diagnostics.begin(), ontology.diagnostics.begin(),
                              ontology.diagnostics.end());
  return imported;
}

int exit_code(policy::Status status) {
  switch (status) {
    case policy::Status::Consistent:
      return kExitOk;
    case policy::Status::Conflicting:
      return kExitFindings;
    case policy::Status::Unknown:
      return kExitUnknown;
  }
  return kExitInternal;
}

int run_check(const CheckArgs& args) {
  auto loaded = load(args);
  print(loaded.diagnostics);
  if (!loaded.ok()) return kExitInput;
  const logic::PolicySet& set = *loaded.value;
  policy::CheckOptions options;
  options.timeout_ms = args.timeout_ms;
  policy::CheckResult result = policy::check(set, options);
  if (result.internal_error) {
    std::cerr << "pdbt: " << *result.internal_error << "\n";
    return kExitInternal;
  }
  if (args.format == "json") {
    std::cout << policy::to_json(set, result);
  } else if (args.format == "sarif") {
    std::cout << policy::to_sarif(set, result);
  } else {
    std::cout << policy::to_text(set, result);
  }
  return exit_code(result.status);
}

const CommandRegistration registration{
    "check", "Check a policy file for unresolved deontic conflicts (Z3)", [](CLI::App& app) {
      auto args = std::make_shared<CheckArgs>();
      app.add_option("FILE", args->file, "policy file (.policy) or Drools rules (.drl)")
          ->required();
      app.add_option("--format", args->format, "output format")
          ->check(CLI::IsMember({"text", "json", "sarif"}))
          ->capture_default_str();
      app.add_option("--timeout-ms", args->timeout_ms,
                     "total solver time in ms; 0 = unlimited; running out gives status unknown")
          ->check(CLI::NonNegativeNumber)
          ->capture_default_str();
      app.add_option("--ontology", args->ontology,
                     "for .drl input: the policy file whose ontology, atoms, actions and levels "
                     "the rules use");
      app.add_option("--mapping", args->mapping,
                     "for .drl input: mapping file (docs/drools-import.md)");
      app.add_flag("--salience-as-levels", args->salience_as_levels,
                   "for .drl input: read distinct salience values as levels");
      return [args] { return run_check(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
