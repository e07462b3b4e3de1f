// pdbt: verifies policy-driven behavior trees. Dispatches to the registered subcommands.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>
#include <map>

#include "command.hpp"
#include "help.hpp"

int main(int argc, char** argv) {
  using namespace pdbt::cli;
  CLI::App app{"pdbt: verify policy-driven behavior trees before the mission"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pdbt 0.1.0");
  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const CommandInfo& a, const CommandInfo& b) { return a.name < b.name; });
  std::map<CLI::App*, CommandRunner> runners;
  std::string help_topic;
  CLI::App* help = add_help_command(app, help_topic);
  for (auto& info : registry) {
    CLI::App* sub = app.add_subcommand(info.name, info.description);
    runners[sub] = info.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitInput;
  }
  if (help->parsed()) return run_help(app, help_topic);
  try {
    for (auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
  } catch (const std::exception& e) {
    std::cerr << "pdbt: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitInput;
}
