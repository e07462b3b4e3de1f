#pragma once
// What several harnesses share: the source tree's fixed inputs (the house search mission, its
// policies and rules), loaded once per process, so that each input is checked against a real
// mission. A fixture that fails to load is a broken checkout, not a finding: the harness traps.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pdbt/bt/mission.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/logic/parser.hpp"

namespace pdbt::fuzz {

/// A path under the source tree (PDBT_SOURCE_DIR is set by fuzz/CMakeLists.txt).
inline std::string source_path(std::string_view relative) {
  return std::string(PDBT_SOURCE_DIR) + "/" + std::string(relative);
}

/// The bytes of a fixture file under the source tree.
inline std::string fixture_text(std::string_view relative) {
  std::vector<logic::Diagnostic> diagnostics;
  auto text = logic::read_input_file(source_path(relative), diagnostics);
  if (!text) __builtin_trap();
  return *text;
}

/// specs/house_search/policies.policy: the ontology of the DRL harnesses.
inline const logic::PolicySet& house_policies() {
  static const logic::PolicySet set = [] {
    auto result = logic::parse_policy_text(fixture_text("specs/house_search/policies.policy"),
                                           "policies.policy");
    if (!result.ok()) __builtin_trap();
    return std::move(*result.value);
  }();
  return set;
}

/// specs/house_search/mission.json with its policies and tree, loaded and cross-checked.
inline const bt::LoadedMission& house_mission() {
  static const bt::LoadedMission mission = [] {
    auto result = bt::load_mission(source_path("specs/house_search/mission.json"));
    if (!result.ok()) __builtin_trap();
    return std::move(*result.value);
  }();
  return mission;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace pdbt::fuzz
