#pragma once
// `pdbt help [COMMAND]`: the program's usage, or one subcommand's, on stdout.
#include <string>

namespace CLI {
class App;
}

namespace pdbt::cli {

/// Adds the `help` subcommand to `app`; `command` receives its optional argument.
CLI::App* add_help_command(CLI::App& app, std::string& command);
/// Prints the help and returns the exit code: 0, or 2 for an unknown command (with the closest
/// command's name when one is close).
int run_help(const CLI::App& app, const std::string& command);

}  // namespace pdbt::cli
