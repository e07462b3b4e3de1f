#pragma once
// Subcommand registry of the `pdbt` program. A command file defines one static
// `CommandRegistration` whose `setup` adds its options to the CLI11 subcommand and returns the
// function to run after parsing; that function returns the process exit code.
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace pdbt::cli {

/// Stable exit codes of every command (docs/cli.md).
enum ExitCode : int {
  kExitOk = 0,        // consistent / holds / equivalent
  kExitFindings = 1,  // conflicting / violated / different
  kExitInput = 2,     // input or usage error
  kExitUnknown = 3,   // a solver or search limit left the answer open
  kExitInternal = 4,  // pdbt contradicted itself (a bug); never a verdict
};

using CommandRunner = std::function<int()>;
using CommandSetup = std::function<CommandRunner(CLI::App& subcommand)>;

struct CommandInfo {
  std::string name;
  std::string description;
  CommandSetup setup;
};

std::vector<CommandInfo>& command_registry();

struct CommandRegistration {
  CommandRegistration(std::string name, std::string description, CommandSetup setup);
};

}  // namespace pdbt::cli
