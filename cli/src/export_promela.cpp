// `pdbt export promela MISSION.json [-o FILE] [--property NAME]`: the mission's abstract model
// as Promela for SPIN (checker/mc/include/pdbt/mc/promela.hpp, docs/verification.md).
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "command.hpp"
#include "export_registry.hpp"
#include "path_options.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/mc/model.hpp"
#include "pdbt/mc/promela.hpp"
#include "pdbt/mission/mission_file.hpp"

namespace pdbt::cli {
namespace {

struct PromelaArgs {
  std::string mission;
  std::string output;
  std::string property;
};

void print(const std::vector<logic::Diagnostic>& diagnostics, const std::string& file) {
  for (auto d : diagnostics) {
    if (d.location.file.empty()) d.location.file = file;
    std::cerr << logic::format(d) << "\n";
  }
}

int export_promela(const PromelaArgs& args) {
  auto loaded = pdbt::mission::load_mission(args.mission);
  print(loaded.diagnostics, args.mission);
  if (!loaded.ok()) return kExitInput;
  const bt::LoadedMission& mission = *loaded.value;
  auto properties = bt::compile_properties(mission.mission.properties, mission.property_scope(),
                                           mission.mission.builtins);
  print(properties.diagnostics, args.mission);
  if (!properties.ok()) return kExitInput;
  auto model = mc::to_promela(mc::spec_of(mission, *properties.value), args.mission);
  print(model.diagnostics, args.mission);
  if (!model.ok()) return kExitInput;
  std::string text = model.value->text;
  if (!args.property.empty()) {
    const auto& list = model.value->properties;
    std::size_t i = 0;
    while (i < list.size() && list[i].name != args.property) ++i;
    if (i == list.size()) {
      std::cerr << args.mission << ": error: no property '" << args.property << "'\n";
      return kExitInput;
    }
    text = "#define PROP " + std::to_string(i) + "\n" + text;
  }
  if (args.output.empty()) {
    std::cout << text;
    return kExitOk;
  }
  std::ofstream out(args.output);
  if (!out || !(out << text)) {
    std::cerr << args.output << ": error: cannot write\n";
    return kExitInput;
  }
  return kExitOk;
}

const ExportRegistration promela_registration{
    "promela",
    "Promela model of a mission for SPIN: the gated tree, the environment and the properties "
    "as assertions",
    [](CLI::App& app) {
      auto args = std::make_shared<PromelaArgs>();
      app.add_option("MISSION", args->mission, "mission file (mission.json)")->required();
      app.add_option("-o,--output", args->output, "write the model to FILE instead of stdout")
          ->check(output_file());
      app.add_option("--property", args->property,
                     "check only this property (default: all, reported per assertion ok_i)");
      return [args] { return export_promela(*args); };
    }};

}  // namespace
}  // namespace pdbt::cli
