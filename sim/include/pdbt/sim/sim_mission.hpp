#pragma once
// The simulation's parts of a mission file (docs/simulation.md): the operator script
// ("operator") and the simulation settings ("simulation": time limit, rates, skill overrides).
// Read from the mission's parsed file that bt kept (bt::Mission::source), so that the file is
// parsed once and errors are located in it.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/property.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/policy_set.hpp"
#include "pdbt/sim/operator_model.hpp"
#include "pdbt/sim/simulation.hpp"
#include "pdbt/sim/skills.hpp"
#include "pdbt/sim/world_def.hpp"

namespace pdbt::sim {

struct SimSettings {
  OperatorScript operator_script;
  std::map<std::string, SkillKind> skills;  // node ID -> skill
  double time_limit_s = 900.0;              // (s)
  double tree_hz = 10.0;                    // default: 1000 / the mission's tick_period_ms
  int physics_hz = 60;                      // a multiple of tree_hz
};

/// The top-level keys of the mission file the simulation reads.
const std::vector<std::string>& mission_keys();

/// Reads "operator" and "simulation" from the parsed mission file. Order atoms must be policy
/// atoms; answer and event nodes must name a node of `tree` (name, ID or path); skill names and
/// node IDs are checked; physics_hz must be a multiple of tree_hz.
logic::Result<SimSettings> load_sim_settings(const logic::JsonDocument& mission,
                                             const logic::PolicySet& policies, const bt::Tree& tree,
                                             int tick_period_ms);

/// A mission loaded for simulation: the bt/ mission (policies, tree, bindings), its world,
/// its compiled properties (built-ins included) and the simulation settings.
struct SimMission {
  bt::LoadedMission loaded;
  WorldDef world;
  bt::PropertySet properties;
  SimSettings settings;

  /// The simulation's view of it (pointers into this object).
  MissionModel model() const;
  /// The run configuration from the settings, for `seed`.
  SimConfig config(std::uint64_t seed) const;
};

/// Loads a mission for `pdbt sim`: the mission must name a world; the world's classes must be
/// the policy set's. Errors are located in whichever file they are in.
logic::Result<std::unique_ptr<SimMission>> load_sim_mission(const std::string& path);
/// The same, for a bt mission already loaded (its kept document gives the sections of sim).
logic::Result<std::unique_ptr<SimMission>> load_sim_mission(bt::LoadedMission loaded);

}  // namespace pdbt::sim
