// One run of `pdbt sim` (or the replay of a counterexample): run, write the requested files,
// print the summary and, with --check-conformance, whether every tick was a step of the model.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "outcome_exit.hpp"
#include "pdbt/logic/file_name.hpp"
#include "pdbt/mission/sim_conformance.hpp"
#include "pdbt/mission/sim_replay.hpp"
#include "pdbt/sim/report.hpp"
#include "sim_command.hpp"

namespace pdbt::cli::sim_command {
namespace {

using pdbt::mission::check_run_conformance;
using pdbt::mission::conformance_json;
using pdbt::mission::conformance_text;
using pdbt::mission::replay_json;
using pdbt::mission::replay_outcome;
using pdbt::mission::replay_text;

// --trace-out and --svg-out of one run; false when a file cannot be written.
bool write_run_files(const SimArgs& args, const sim::SimMission& mission,
                     const sim::SimResult& result) {
  if (!args.trace_out.empty() &&
      !write_file(args.trace_out, sim::trace_json(result, mission.world, args.seed).dump(1))) {
    return false;
  }
  if (!args.svg_out.empty()) {
    std::error_code error;
    std::filesystem::create_directories(args.svg_out, error);
    std::vector<std::string> floors;
    for (const auto& floor : mission.world.floors) floors.push_back(floor.name);
    auto names = logic::file_names_for(floors, ".svg");
    for (std::size_t f = 0; f < names.size(); ++f) {
      std::string path = (std::filesystem::path(args.svg_out) / names[f]).string();
      if (!write_file(path, sim::floor_svg(result, mission.world, static_cast<int>(f)))) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

void print(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << logic::format(d) << "\n";
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (out) return true;
  std::cerr << path << ": error: cannot write file\n";
  return false;
}

int with_conformance(int code, bool conforms) {
  return code == kExitOk && !conforms ? kExitFindings : code;
}

int single_run(const SimArgs& args, const sim::SimMission& mission) {
  sim::SimConfig config = mission.config(args.seed);
  config.max_memory_mb = args.max_memory_mb;
  sim::Simulation simulation(mission.model(), config);
  sim::SimResult result = simulation.run();
  if (!write_run_files(args, mission, result)) return kExitInput;
  std::optional<mc::ConformanceResult> conformance;
  if (args.check_conformance) conformance = check_run_conformance(mission, result);
  if (args.format == "json") {
    nlohmann::json j = sim::summary_json(result, mission.world, args.seed);
    if (conformance) j["conformance"] = conformance_json(*conformance);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << sim::summary_text(result, mission.world, args.seed);
    if (conformance) std::cout << conformance_text(*conformance);
  }
  if (result.summary.ending == sim::Ending::Error) return kExitInternal;
  if (result.summary.ending == sim::Ending::MemoryLimit && !result.summary.any_violation) {
    std::cerr << "pdbt sim: unknown: the run " << result.summary.error << "\n";
    return kExitUnknown;
  }
  int code = result.summary.any_violation ? kExitFindings : kExitOk;
  return with_conformance(code, !conformance || conformance->conforms());
}

int replay_run(const SimArgs& args, const sim::SimMission& mission) {
  auto trace = sim::load_replay_trace(mission, args.replay);
  print(trace.diagnostics);
  if (!trace.ok()) return kExitInput;
  sim::ReplayOptions options;
  options.force = !args.no_force;
  options.seed = args.seed;
  auto replayed = sim::replay(mission, *trace.value, options);
  print(replayed.diagnostics);
  if (!replayed.ok()) return kExitInput;
  const sim::ReplayResult& r = *replayed.value;
  if (!write_run_files(args, mission, r.run)) return kExitInput;
  std::optional<mc::ConformanceResult> conformance;
  if (args.check_conformance) conformance = check_run_conformance(mission, r.run);
  if (args.format == "json") {
    nlohmann::json j = replay_json(r);
    if (conformance) j["conformance"] = conformance_json(*conformance);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << replay_text(r);
    if (conformance) std::cout << conformance_text(*conformance);
  }
  if (r.run.summary.ending == sim::Ending::Error) return kExitInternal;
  return with_conformance(exit_code_of(replay_outcome(r)), !conformance || conformance->conforms());
}

}  // namespace pdbt::cli::sim_command
