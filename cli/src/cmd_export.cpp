// `pdbt export FORMAT ...`: pictures and models of a tree or mission. The formats come from the
// export registry (export_registry.hpp); this file defines the registry, the command, and the
// `dot` format: `pdbt export dot TREE [--mission M] [-o FILE.dot] [--svg FILE.svg]`.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "command.hpp"
#include "export_registry.hpp"
#include "path_options.hpp"
#include "pdbt/bt/dot.hpp"
#include "pdbt/bt/json_form.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/mission/mission_file.hpp"

namespace pdbt::cli {

std::vector<ExportInfo>& export_registry() {
  static std::vector<ExportInfo> registry;
  return registry;
}

namespace {

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

struct DotArgs {
  std::string tree;
  std::string mission;
  std::string output;
  std::string svg;
};

// Runs Graphviz as `dot -Tsvg -oSVG DOTFILE` from an argument vector, never through a shell, so
// no file name can become a command. The DOT goes through a private temporary folder whose
// absolute path cannot be read as an option.
bool render_svg(const std::string& dot, const std::string& svg) {
  std::string folder = (std::filesystem::temp_directory_path() / "pdbt-dot-XXXXXX").string();
  if (!::mkdtemp(folder.data())) return false;
  std::string input = folder + "/tree.dot";
  std::ofstream(input) << dot;
  std::string output = "-o" + svg;
  std::vector<char*> argv{const_cast<char*>("dot"), const_cast<char*>("-Tsvg"), output.data(),
                          input.data(), nullptr};
  pid_t child = 0;
  int status = -1;
  if (::posix_spawnp(&child, "dot", nullptr, nullptr, argv.data(), environ) == 0) {
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
  }
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

int export_dot(const DotArgs& args) {
  std::string dot;
  if (!args.mission.empty()) {
    auto mission = pdbt::mission::load_mission(args.mission, args.tree);
    print(mission.diagnostics);
    if (!mission.ok()) return kExitInput;
    dot = bt::to_dot(mission.value->tree, &mission.value->policies);
  } else {
    auto doc = bt::load_tree_file(args.tree);
    print(doc.diagnostics);
    if (!doc.ok()) return kExitInput;
    auto tree = bt::build_tree(*doc.value);
    print(tree.diagnostics);
    if (!tree.ok()) return kExitInput;
    dot = bt::to_dot(*tree.value);
  }
  if (!args.svg.empty() && !render_svg(dot, args.svg)) {
    std::cerr << args.svg << ": error: Graphviz `dot` failed or is not installed\n";
    return kExitInput;
  }
  if (!args.output.empty()) {
    std::ofstream out(args.output);
    if (!out) {
      std::cerr << args.output << ": error: cannot write\n";
      return kExitInput;
    }
    out << dot;
  } else if (args.svg.empty()) {
    std::cout << dot;
  }
  return kExitOk;
}

const ExportRegistration dot_registration{
    "dot", "Graphviz DOT of a tree: nodes shaped by kind, gated actions marked", [](CLI::App& app) {
      auto args = std::make_shared<DotArgs>();
      app.add_option("TREE", args->tree, "tree file (BT.CPP XML or pdbt JSON)")->required();
      app.add_option("--mission", args->mission,
                     "mission whose bindings mark performed and gated actions");
      app.add_option("-o,--output", args->output, "write the DOT to FILE instead of stdout")
          ->check(output_file());
      app.add_option("--svg", args->svg, "also render FILE.svg with Graphviz dot")
          ->check(output_file());
      return [args] { return export_dot(*args); };
    }};

const CommandRegistration registration{
    "export", "Export a tree or mission (dot, and the formats other layers register)",
    [](CLI::App& app) {
      app.require_subcommand(1);
      // Every format takes --allow-outside: a format's unknown options fall through to here.
      app.fallthrough();
      add_allow_outside(app);
      auto runners = std::make_shared<std::map<CLI::App*, CommandRunner>>();
      auto& formats = export_registry();
      std::sort(formats.begin(), formats.end(),
                [](const ExportInfo& a, const ExportInfo& b) { return a.format < b.format; });
      for (auto& info : formats) {
        CLI::App* sub = app.add_subcommand(info.format, info.description);
        (*runners)[sub] = info.setup(*sub);
      }
      return [runners] {
        for (auto& [sub, run] : *runners) {
          if (sub->parsed()) return run();
        }
        return static_cast<int>(kExitInput);
      };
    }};

}  // namespace
}  // namespace pdbt::cli
