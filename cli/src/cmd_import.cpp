// `pdbt import drl RULES.drl --ontology O.policy`: prints the rules as an equivalent policy file
// whose policies carry a comment with the DRL rule and line they came from.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "command.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/policy_writer.hpp"

namespace pdbt::cli {
namespace {

struct ImportArgs {
  std::string drl;
  std::string ontology;
  std::string mapping;
  std::string output;
  bool salience_as_levels = false;
  bool strict_classes = false;
};

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

std::string header(const ImportArgs& args, const logic::drl::Import& imported) {
  std::string text = "Imported by `pdbt import drl` from " + args.drl + " over the ontology of " +
                     args.ontology + (args.mapping.empty() ? "" : " with mapping " + args.mapping) +
                     (args.salience_as_levels ? ", salience as levels" : "") + ".";
  if (!imported.package.empty()) text += "\nDRL package " + imported.package;
  for (const auto& line : imported.imports) text += "\nDRL import " + line;
  return text;
}

int run_import(const ImportArgs& args) {
  logic::drl::ImportOptions options;
  options.salience_as_levels = args.salience_as_levels;
  options.unknown_class_is_error = args.strict_classes;
  if (!args.mapping.empty()) {
    auto mapping = logic::drl::load_mapping_file(args.mapping);
    print(mapping.diagnostics);
    if (!mapping.ok()) return kExitInput;
    options.mapping = std::move(*mapping.value);
  }
  auto ontology = logic::parse_policy_file(args.ontology);
  print(ontology.diagnostics);
  if (!ontology.ok()) return kExitInput;
  auto imported = logic::drl::import_file_detailed(args.drl, *ontology.value, options);
  print(imported.diagnostics);
  if (!imported.ok()) return kExitInput;

  logic::WriteOptions write;
  write.header_comment = header(args, *imported.value);
  for (const auto& origin : imported.value->origins) {
    write.policy_comments.push_back(logic::drl::origin_comment(origin));
  }
  std::string text = logic::write_policy_text(imported.value->set, write);
  // What we print must read back; if it does not, that is our bug, not the user's input.
  auto reread = logic::parse_policy_text(text, "<imported>");
  if (!reread.ok()) {
    std::cerr << "pdbt: internal error: the imported policy text does not parse:\n";
    print(reread.diagnostics);
    return kExitInternal;
  }
  if (args.output.empty()) {
    std::cout << text;
    return kExitOk;
  }
  std::ofstream out(args.output, std::ios::binary);
  out << text;
  if (!out) {
    std::cerr << args.output << ": error: cannot write the output file\n";
    return kExitInput;
  }
  return kExitOk;
}

CommandRegistration registration{
    "import", "Import policies from another format (Drools DRL)", [](CLI::App& app) {
      auto args = std::make_shared<ImportArgs>();
      app.require_subcommand(1);
      CLI::App* drl = app.add_subcommand("drl", "Print Drools rules as an equivalent .policy file");
      drl->add_option("RULES", args->drl, "the .drl file")->required()->check(CLI::ExistingFile);
      drl->add_option("--ontology", args->ontology,
                      "policy file whose ontology, atoms, actions and levels the rules use "
                      "(its policies are ignored)")
          ->required()
          ->check(CLI::ExistingFile);
      drl->add_option("--mapping", args->mapping, "mapping file (docs/drools-import.md)")
          ->check(CLI::ExistingFile);
      drl->add_flag("--salience-as-levels", args->salience_as_levels,
                    "read distinct salience values as levels (lowest salience lowest)");
      drl->add_flag("--strict-classes", args->strict_classes,
                    "a pattern class missing from the ontology is an error, not a new class");
      drl->add_option("-o,--output", args->output, "write the policy file here instead of stdout");
      return [args]() { return run_import(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
