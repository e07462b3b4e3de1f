#pragma once
// The path options several commands share: --allow-outside, and the checks that keep an output
// option from replacing what it should not (a file option never replaces a folder, a folder
// option never replaces a file, a new-file option replaces nothing). A refused path is a usage
// error: exit 2 before any work.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "pdbt/logic/confine.hpp"

namespace pdbt::cli {

/// Adds `--allow-outside DIR` (repeatable): files a mission, tree or include names may also lie
/// in DIR (logic::set_allowed_outside), not only in the mission's folder.
inline void add_allow_outside(CLI::App& app) {
  app.add_option_function<std::vector<std::string>>(
         "--allow-outside",
         [](const std::vector<std::string>& dirs) { logic::set_allowed_outside(dirs); },
         "also read files the mission or tree names inside DIR (repeatable)")
      ->check(CLI::ExistingDirectory)
      ->type_name("DIR");
}

/// For an option naming a file pdbt writes: refuses an existing directory.
inline CLI::Validator output_file() {
  return CLI::Validator(
      [](const std::string& path) -> std::string {
        std::error_code error;
        if (std::filesystem::is_directory(path, error))
          return "'" + path + "' is a directory; give a file name to write";
        return {};
      },
      "", "output file");
}

/// For an option naming a file pdbt creates and never replaces: refuses any existing path.
inline CLI::Validator new_output_file() {
  return CLI::Validator(
      [](const std::string& path) -> std::string {
        std::error_code error;
        if (std::filesystem::exists(std::filesystem::symlink_status(path, error)))
          return "'" + path + "' already exists; pdbt does not replace it: give a new file name";
        return {};
      },
      "", "new file");
}

/// For an option naming a folder pdbt writes into: refuses an existing file that is not one.
inline CLI::Validator output_folder() {
  return CLI::Validator(
      [](const std::string& path) -> std::string {
        std::error_code error;
        auto status = std::filesystem::status(path, error);
        if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
          return "'" + path + "' exists and is not a folder; give a folder to write into";
        return {};
      },
      "", "output folder");
}

}  // namespace pdbt::cli
