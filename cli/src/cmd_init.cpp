// `pdbt init TREE [--policies P] [--models M] [--main-tree ID] [--out mission.json]`: a first
// mission for a tree
// that has none (bt/include/pdbt/bt/scaffold.hpp). The mission is printed, or written to a file
// that must not exist yet; either way it is loaded back before it is shown, and one that does not
// load is pdbt's bug (exit 4), never output.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "command.hpp"
#include "path_options.hpp"
#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/json_form.hpp"
#include "pdbt/bt/scaffold.hpp"
#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/confine.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/suggest.hpp"
#include "pdbt/mission/mission_file.hpp"

namespace pdbt::cli {
namespace {

namespace fs = std::filesystem;

struct InitArgs {
  std::string tree;
  std::string policies;
  std::string models;
  std::string main_tree;
  std::string out;
};

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

// The folder the mission is read from: that of --out, else the working directory.
fs::path mission_folder(const InitArgs& args) {
  fs::path file = fs::absolute(args.out.empty() ? fs::path("mission.json") : fs::path(args.out));
  return file.lexically_normal().parent_path();
}

// `path` as the mission names it: relative to the mission's folder where one can be.
std::string named_from(const fs::path& folder, const std::string& path) {
  fs::path absolute = fs::absolute(path).lexically_normal();
  fs::path relative = absolute.lexically_relative(folder);
  return (relative.empty() ? absolute : relative).generic_string();
}

bool leaves_folder(const std::string& named) {
  return named.starts_with("../") || named.starts_with("/");
}

// Loads the text back as the mission file it will be, from the folder it will be read in.
bool loads_back(const std::string& text, const fs::path& folder, const InitArgs& args,
                const std::vector<std::string>& outside) {
  logic::set_allowed_outside(outside);
  std::string file = args.out.empty() ? (folder / "mission.json").string() : args.out;
  auto document = std::make_shared<const logic::JsonDocument>(text, file);
  auto diagnostics = mission::check_sections(*document);
  auto loaded = bt::load_mission(document);
  diagnostics.insert(diagnostics.end(), loaded.diagnostics.begin(), loaded.diagnostics.end());
  // The tree's own warnings (opaque nodes, ...) recur; the mission's must not.
  std::vector<logic::Diagnostic> wrong;
  for (const auto& d : diagnostics) {
    std::string_view code = d.code;
    if (d.severity == logic::Severity::Error || code == bt::codes::kMissionUnknownKey ||
        code == bt::codes::kLintUnboundLeaf || code == bt::codes::kLintUnmatchedBinding)
      wrong.push_back(d);
  }
  if (loaded.ok() && wrong.empty()) return true;
  std::cerr << "pdbt: internal error: the scaffolded mission does not load cleanly:\n";
  print(wrong);
  return false;
}

// --main-tree: the <BehaviorTree> to run, as the mission's "main_tree" will name it. A name
// the file does not define is an error at the option, with the trees it does define.
bool choose_main_tree(const InitArgs& args, bt::Document& document) {
  if (args.main_tree.empty()) return true;
  if (document.find_tree(args.main_tree)) {
    document.main_tree = args.main_tree;
    return true;
  }
  std::vector<std::string> ids;
  std::string listed;
  for (const auto& t : document.trees) {
    ids.push_back(t.id);
    listed += (listed.empty() ? "" : ", ") + t.id;
  }
  print({{logic::Severity::Error,
          {args.tree, 1, 1},
          "--main-tree names '" + args.main_tree +
              "', which the file does not define (its trees: " + listed + ")",
          logic::closest_name(args.main_tree, ids),
          bt::codes::kMissionUnknownName}});
  return false;
}

bool write_new_file(const std::string& path, const std::string& text) {
  // "x": never replace a file, even one created after the option was checked.
  std::FILE* file = std::fopen(path.c_str(), "wx");
  if (!file) return false;
  bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  return std::fclose(file) == 0 && written;
}

int run_init(const InitArgs& args) {
  logic::PolicySet policies;
  if (!args.policies.empty()) {
    auto parsed = logic::parse_policy_file(args.policies);
    print(parsed.diagnostics);
    if (!parsed.ok()) return kExitInput;
    policies = std::move(*parsed.value);
  }
  std::vector<bt::NodeModel> models;
  if (!args.models.empty()) {
    auto loaded = bt::load_models_file(args.models);
    print(loaded.diagnostics);
    if (!loaded.ok()) return kExitInput;
    models = std::move(*loaded.value);
  }
  auto document = bt::load_tree_file(args.tree);
  if (!document.ok()) {
    print(document.diagnostics);
    return kExitInput;
  }
  if (!choose_main_tree(args, *document.value)) return kExitInput;
  bt::BuildOptions options;
  options.symbols = &policies;
  auto tree = bt::build_tree(*document.value, options);
  if (!tree.ok()) {
    print(tree.diagnostics);
    for (const auto& d : tree.diagnostics) {
      if (std::string_view(d.code) == bt::codes::kTreeNoTree && document.value->trees.size() > 1)
        std::cerr << "note: choose the tree to run with --main-tree ID\n";
    }
    return kExitInput;
  }
  fs::path folder = mission_folder(args);
  bt::ScaffoldRequest request;
  request.document = &*document.value;
  request.tree = &*tree.value;
  request.models = &models;
  request.policies = args.policies.empty() ? nullptr : &policies;
  request.tree_path = named_from(folder, args.tree);
  request.policies_path = args.policies.empty() ? "" : named_from(folder, args.policies);
  request.main_tree = args.main_tree;
  std::vector<std::string> outside;
  for (const auto& [named, given] :
       {std::pair{request.tree_path, args.tree}, std::pair{request.policies_path, args.policies}}) {
    if (given.empty() || !leaves_folder(named)) continue;
    std::string dir = fs::absolute(given).parent_path().lexically_normal().string();
    outside.push_back(dir);
    std::cerr << "note: " << given << " lies outside the mission's folder: run the mission with "
              << "--allow-outside " << dir << "\n";
  }
  std::string text = bt::scaffold_mission(request);
  if (!loads_back(text, folder, args, outside)) return kExitInternal;
  if (args.out.empty()) {
    std::cout << text;
    return kExitOk;
  }
  if (!write_new_file(args.out, text)) {
    std::cerr << args.out << ": error: cannot create the file (pdbt init never replaces one)\n";
    return kExitInput;
  }
  std::cout << "wrote " << args.out << ": edit it, then run `pdbt verify " << args.out << "`\n";
  return kExitOk;
}

const CommandRegistration registration{
    "init", "Scaffold a mission file for a tree that has none", [](CLI::App& app) {
      auto args = std::make_shared<InitArgs>();
      app.add_option("TREE", args->tree, "tree file (BT.CPP XML or pdbt JSON)")
          ->required()
          ->check(CLI::ExistingFile);
      app.add_option("--policies", args->policies,
                     "policy file whose atoms and actions the bindings may use")
          ->check(CLI::ExistingFile);
      app.add_option("--models", args->models,
                     "XML file with a <TreeNodesModel> (e.g. Nav2's nav2_tree_nodes.xml)")
          ->check(CLI::ExistingFile);
      app.add_option("--main-tree", args->main_tree,
                     "the <BehaviorTree> ID to run, for a file that defines several");
      app.add_option("--out", args->out, "write the mission to this new file instead of stdout")
          ->check(new_output_file());
      return [args] { return run_init(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
