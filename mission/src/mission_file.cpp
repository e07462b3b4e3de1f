// The mission file, parsed once and shared by the layers that read its sections.
#include "pdbt/mission/mission_file.hpp"

#include <algorithm>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/mission_comments.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::mission {
namespace {

template <class T>
logic::Result<T> with_warnings_first(std::vector<logic::Diagnostic> warnings,
                                     logic::Result<T> result) {
  warnings.insert(warnings.end(), std::make_move_iterator(result.diagnostics.begin()),
                  std::make_move_iterator(result.diagnostics.end()));
  result.diagnostics = std::move(warnings);
  return result;
}

}  // namespace

std::vector<std::string> mission_keys() {
  std::vector<std::string> keys = bt::mission_keys();
  keys.insert(keys.end(), sim::mission_keys().begin(), sim::mission_keys().end());
  keys.emplace_back("verification");
  return keys;
}

std::vector<logic::Diagnostic> check_sections(const logic::JsonDocument& document) {
  std::vector<logic::Diagnostic> out;
  if (!document.ok() || !document.root().is_object()) return out;
  const auto keys = mission_keys();
  for (const auto& [key, value] : document.root().items()) {
    if (std::find(keys.begin(), keys.end(), key) != keys.end() || bt::is_comment_key(key)) continue;
    // Only a warning: a tool of its own may add a section to the file.
    out.push_back({logic::Severity::Warning,
                   document.locate("/" + logic::json_pointer_escape(key), true),
                   "unknown mission field '" + key + "'", logic::closest_name(key, keys),
                   bt::codes::kMissionUnknownKey});
  }
  return out;
}

logic::Result<bt::LoadedMission> load_mission(const std::string& path,
                                              const std::string& tree_override) {
  logic::Result<bt::LoadedMission> result;
  auto document = logic::read_json_file(path, result.diagnostics);
  if (!document) return result;
  auto warnings = check_sections(*document);
  return with_warnings_first(std::move(warnings), bt::load_mission(document, tree_override));
}

logic::Result<std::unique_ptr<sim::SimMission>> load_sim_mission(const std::string& path) {
  auto loaded = load_mission(path);
  if (!loaded.ok()) return {std::nullopt, std::move(loaded.diagnostics)};
  return with_warnings_first(std::move(loaded.diagnostics),
                             sim::load_sim_mission(std::move(*loaded.value)));
}

}  // namespace pdbt::mission
