// `pdbt diff OLD NEW`: where the effective status of an action differs between two policy sets
// (either side `.policy` or `.drl`), each region as a minimal witness with both statuses.
#include <CLI/CLI.hpp>
#include <iostream>
#include <set>
#include <sstream>

#include "command.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/suggest.hpp"
#include "pdbt/policy/diff.hpp"

namespace pdbt::cli {
namespace {

struct DiffArgs {
  std::string old_path, new_path;
  std::string ontology, old_ontology, new_ontology;
  std::string mapping;
  bool salience_as_levels = false;
  std::string format = "text";
  std::int64_t timeout_ms = 0;
  std::size_t max_differences = 10000;
  std::string fail_on;
};

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

std::optional<logic::PolicySet> load(const std::string& path, const std::string& ontology,
                                     const logic::drl::ImportOptions& options) {
  auto loaded = logic::drl::load_policies(path, ontology, options);
  print(loaded.diagnostics);
  return loaded.value;
}

// Parses `--fail-on a,b`; an unknown kind is reported and makes the result empty.
std::optional<std::set<policy::ChangeKind>> parse_fail_on(const std::string& text) {
  std::set<policy::ChangeKind> kinds;
  std::stringstream in(text);
  std::string word;
  std::vector<std::string> known;
  for (auto k : {policy::ChangeKind::NewObligation, policy::ChangeKind::LostObligation,
                 policy::ChangeKind::NewProhibition, policy::ChangeKind::LostProhibition,
                 policy::ChangeKind::NewPermission, policy::ChangeKind::LostPermission,
                 policy::ChangeKind::NewConflict, policy::ChangeKind::LostConflict}) {
    known.emplace_back(policy::to_string(k));
  }
  while (std::getline(in, word, ',')) {
    if (word.empty()) continue;
    auto kind = policy::parse_change_kind(word);
    if (!kind) {
      std::string suggestion = logic::closest_name(word, known);
      std::cerr << "pdbt diff: error: unknown change kind '" << word << "' in --fail-on"
                << (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") << "\n";
      return std::nullopt;
    }
    kinds.insert(*kind);
  }
  return kinds;
}

int exit_code(const policy::DiffResult& result, const std::set<policy::ChangeKind>& fail_on) {
  if (result.timed_out) return kExitUnknown;  // a timeout is never a verdict
  if (fail_on.empty()) {
    if (result.status == policy::DiffStatus::Different) return kExitFindings;
    return result.status == policy::DiffStatus::Unknown ? kExitUnknown : kExitOk;
  }
  for (const auto& d : result.differences) {
    for (auto k : d.kinds) {
      if (fail_on.count(k)) return kExitFindings;
    }
  }
  return result.complete ? kExitOk : kExitUnknown;
}

int run_diff(const DiffArgs& args) {
  auto fail_on = parse_fail_on(args.fail_on);
  if (!fail_on) return kExitInput;
  logic::drl::ImportOptions options;
  options.salience_as_levels = args.salience_as_levels;
  if (!args.mapping.empty()) {
    auto mapping = logic::drl::load_mapping_file(args.mapping);
    print(mapping.diagnostics);
    if (!mapping.ok()) return kExitInput;
    options.mapping = std::move(*mapping.value);
  }
  auto old_set =
      load(args.old_path, args.old_ontology.empty() ? args.ontology : args.old_ontology, options);
  auto new_set =
      load(args.new_path, args.new_ontology.empty() ? args.ontology : args.new_ontology, options);
  if (!old_set || !new_set) return kExitInput;

  policy::DiffOptions diff_options;
  diff_options.timeout_ms = args.timeout_ms;
  diff_options.max_differences = args.max_differences;
  policy::DiffResult result = policy::diff(*old_set, *new_set, diff_options);
  if (result.internal_error) {
    std::cerr << "pdbt: internal error: " << *result.internal_error << "\n";
    return kExitInternal;
  }
  if (result.no_situation) {
    std::cerr << args.new_path << ": error: the axioms and constraints of " << args.old_path
              << " and " << args.new_path << " together admit no situation\n";
    return kExitInput;
  }
  if (args.format == "json") {
    std::cout << policy::diff_json(result);
  } else if (args.format == "sarif") {
    std::cout << policy::diff_sarif(result, args.old_path, args.new_path);
  } else {
    std::cout << policy::diff_text(result, args.old_path, args.new_path);
  }
  return exit_code(result, *fail_on);
}

CommandRegistration registration{
    "diff", "Where two policy sets (.policy or .drl) give an action different statuses",
    [](CLI::App& app) {
      auto args = std::make_shared<DiffArgs>();
      app.add_option("OLD", args->old_path, "the old policy set (.policy or .drl)")
          ->required()
          ->check(CLI::ExistingFile);
      app.add_option("NEW", args->new_path, "the new policy set (.policy or .drl)")
          ->required()
          ->check(CLI::ExistingFile);
      app.add_option("--ontology", args->ontology, "ontology (.policy) for a .drl side")
          ->check(CLI::ExistingFile);
      app.add_option("--old-ontology", args->old_ontology, "ontology for OLD if it is .drl")
          ->check(CLI::ExistingFile);
      app.add_option("--new-ontology", args->new_ontology, "ontology for NEW if it is .drl")
          ->check(CLI::ExistingFile);
      app.add_option("--mapping", args->mapping, "Drools mapping file for .drl sides")
          ->check(CLI::ExistingFile);
      app.add_flag("--salience-as-levels", args->salience_as_levels,
                   "read DRL salience values as levels");
      app.add_option("--format", args->format, "output format")
          ->check(CLI::IsMember({"text", "json", "sarif"}));
      app.add_option("--timeout-ms", args->timeout_ms, "total solver time; 0 = unlimited")
          ->check(CLI::NonNegativeNumber);
      app.add_option("--max-differences", args->max_differences,
                     "stop after this many differences (0 = no bound)");
      app.add_option("--fail-on", args->fail_on,
                     "exit 1 only for these change kinds, e.g. "
                     "new-obligation,lost-prohibition,new-conflict");
      return [args]() { return run_diff(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
