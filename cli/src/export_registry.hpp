#pragma once
// Formats of `pdbt export FORMAT ...`. Each format lives in its own file and defines a static
// `ExportRegistration`; cmd_export.cpp turns every registered format into a subcommand of
// `export` (`pdbt export dot TREE`, `pdbt export promela MISSION`). Same shape as the command
// registry (command.hpp): `setup` adds the format's options and returns its runner.
#include <functional>
#include <string>
#include <vector>

#include "command.hpp"

namespace pdbt::cli {

struct ExportInfo {
  std::string format;
  std::string description;
  CommandSetup setup;
};

std::vector<ExportInfo>& export_registry();

struct ExportRegistration {
  ExportRegistration(std::string format, std::string description, CommandSetup setup) {
    export_registry().push_back({std::move(format), std::move(description), std::move(setup)});
  }
};

}  // namespace pdbt::cli
