#pragma once
// Loading a mission file for the commands: the file is read and parsed once, each layer reads
// its own top-level sections from that one document (bt: mission_keys(), sim: mission_keys()),
// and this layer, the one that sees every layer, warns about the keys none of them owns.
#include <memory>
#include <string>
#include <vector>

#include "pdbt/bt/mission.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/json_document.hpp"
#include "pdbt/sim/sim_mission.hpp"

namespace pdbt::mission {

/// Every top-level key of the mission format: bt's, sim's, and "verification" (reserved for the
/// model checker's own section).
std::vector<std::string> mission_keys();

/// One warning (mission/unknown-key, at the key, with the nearest known key as suggestion) for
/// each top-level key of `document` that no layer owns. Nothing for a non-object.
std::vector<logic::Diagnostic> check_sections(const logic::JsonDocument& document);

/// bt::load_mission with the warnings of check_sections (first, as the file's own).
logic::Result<bt::LoadedMission> load_mission(const std::string& path,
                                              const std::string& tree_override = {});

/// sim::load_sim_mission with the warnings of check_sections: for `pdbt sim` and `pdbt mission`.
logic::Result<std::unique_ptr<sim::SimMission>> load_sim_mission(const std::string& path);

}  // namespace pdbt::mission
