// `pdbt check FILE [--format text|json|sarif] [--timeout-ms N]`: finds unresolved deontic
// conflicts (exit 1), overrides and findings (information), with minimal witnesses (docs/cli.md).
#include <CLI/CLI.hpp>
#include <iostream>

#include "command.hpp"
#include "pdbt/checker/checker.hpp"
#include "pdbt/checker/report.hpp"
#include "pdbt/logic/parser.hpp"

namespace pdbt::cli {
namespace {

struct CheckArgs {
  std::string file;
  std::string format = "text";
  std::int64_t timeout_ms = 60000;
};

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

// The policy set of FILE. Hook for other input languages (e.g. `.drl` with `--ontology`): add
// the dispatch here.
logic::Result<logic::PolicySet> load(const CheckArgs& args) {
  return logic::parse_policy_file(args.file);
}

int exit_code(checker::Status status) {
  switch (status) {
    case checker::Status::Consistent:
      return kExitOk;
    case checker::Status::Conflicting:
      return kExitFindings;
    case checker::Status::Unknown:
      return kExitUnknown;
  }
  return kExitInternal;
}

int run_check(const CheckArgs& args) {
  auto loaded = load(args);
  print(loaded.diagnostics);
  if (!loaded.ok()) return kExitInput;
  const logic::PolicySet& set = *loaded.value;
  checker::CheckOptions options;
  options.timeout_ms = args.timeout_ms;
  checker::CheckResult result = checker::check(set, options);
  if (result.internal_error) {
    std::cerr << "pdbt: " << *result.internal_error << "\n";
    return kExitInternal;
  }
  if (args.format == "json") {
    std::cout << checker::to_json(set, result);
  } else if (args.format == "sarif") {
    std::cout << checker::to_sarif(set, result);
  } else {
    std::cout << checker::to_text(set, result);
  }
  return exit_code(result.status);
}

const CommandRegistration registration{
    "check", "Check a policy file for unresolved deontic conflicts (Z3)", [](CLI::App& app) {
      auto args = std::make_shared<CheckArgs>();
      app.add_option("FILE", args->file, "policy file (.policy)")->required();
      app.add_option("--format", args->format, "output format")
          ->check(CLI::IsMember({"text", "json", "sarif"}))
          ->capture_default_str();
      app.add_option("--timeout-ms", args->timeout_ms,
                     "total solver time in ms; 0 = unlimited; running out gives status unknown")
          ->check(CLI::NonNegativeNumber)
          ->capture_default_str();
      return [args] { return run_check(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
