#include "help.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "command.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::cli {

CLI::App* add_help_command(CLI::App& app, std::string& command) {
  CLI::App* help = app.add_subcommand("help", "Show the usage of pdbt or of one command");
  help->add_option("COMMAND", command, "the command to describe");
  return help;
}

int run_help(const CLI::App& app, const std::string& command) {
  if (command.empty()) {
    // App::help() would describe the parsed `help` subcommand itself.
    std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
    return kExitOk;
  }
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == command) {
      std::cout << sub->help();
      return kExitOk;
    }
  }
  std::vector<std::string> names;
  for (const CommandInfo& info : command_registry()) names.push_back(info.name);
  std::string closest = logic::closest_name(command, names);
  std::cerr << "pdbt help: error: no command '" << command << "'"
            << (closest.empty() ? "" : " (did you mean '" + closest + "'?)")
            << "; `pdbt help` lists them\n";
  return kExitInput;
}

}  // namespace pdbt::cli
