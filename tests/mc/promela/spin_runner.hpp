#pragma once
// Runs SPIN on an exported model: spin -a, gcc -O0 -DSAFETY, ./pan -c0 (every violated
// assertion is reported), each without a shell, and reads which properties' assertions failed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "spawn_program.hpp"

namespace pdbt::promela_test {

inline bool have_tool(const std::string& tool) {
  return !test::find_program(tool).empty();
}

inline bool have_spin() {
  return have_tool("spin") && have_tool("gcc");
}

struct SpinRun {
  bool ok = false;          // SPIN and pan ran to the end of the search
  std::vector<bool> error;  // per property: its assertion ok_i was violated
  std::string log;          // pan's output (for messages)
};

inline std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Checks `model` (the .pml text) with `properties` properties in folder `dir`.
inline SpinRun run_spin(const std::string& model, std::size_t properties,
                        const std::filesystem::path& folder) {
  SpinRun run;
  const std::filesystem::path dir = std::filesystem::absolute(folder);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "model.pml") << model;
  std::filesystem::remove(dir / "spin.log");
  std::filesystem::remove(dir / "pan.out");
  int rc = test::run_program({"spin", "-a", "model.pml"}, dir, dir / "spin.log", dir / "spin.log");
  if (rc == 0)
    rc = test::run_program({"gcc", "-O0", "-w", "-DSAFETY", "-o", "pan", "pan.c"}, dir,
                           dir / "spin.log", dir / "spin.log");
  if (rc == 0)
    rc = test::run_program({(dir / "pan").string(), "-m100000", "-w18", "-c0"}, dir,
                           dir / "pan.out", dir / "pan.out");
  run.log = read_all(dir / "spin.log") + read_all(dir / "pan.out");
  if (rc != 0) return run;
  run.error.assign(properties, false);
  for (std::size_t i = 0; i < properties; ++i) {
    run.error[i] =
        run.log.find("assertion violated ok_" + std::to_string(i) + " ") != std::string::npos ||
        run.log.find("assertion violated ok_" + std::to_string(i) + "\n") != std::string::npos;
  }
  run.ok = run.log.find("errors:") != std::string::npos &&
           run.log.find("max search depth too small") == std::string::npos;
  return run;
}

}  // namespace pdbt::promela_test
