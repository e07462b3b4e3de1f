// JSON keys may hold any character, "\u0000" included: a loader that looks a key up again by
// its C string finds a shorter key or none. Every key the sim layer reads from an object of
// names (object attributes, detection classes, operator orders, skills) is read whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "pdbt/sim/sim_mission.hpp"
#include "pdbt/sim/world_loader.hpp"

using namespace pdbt;

namespace {

const std::string kNulKey = std::string("Bomb\0x", 6);

std::string world_with(const std::string& attributes, const std::string& detection) {
  return R"({"format": "pdbt-world/1", "name": "w", "floors": [ { "name": "ground",
    "waypoints": [ { "name": "StartPoint", "at_m": [1, 1], "kind": "start" } ],
    "objects": [ { "name": "Bomb1", "class": "Bomb", "attributes": )" +
         attributes + R"(, "at_m": [3, 3] } ] } ],
    "robot": { "radius_m": 0.3, "sensor": { "detection": )" +
         detection + "} } }";
}

// The house mission (tests/sim/data) with `section` set to `value`, written beside the build.
std::string house_mission_with(const std::string& name, const nlohmann::json::json_pointer& at,
                               const nlohmann::json& value) {
  std::ifstream in(PDBT_SOURCE_DIR "/tests/sim/data/house_mission.json");
  nlohmann::json m = nlohmann::json::parse(in);
  for (const char* key : {"policies", "tree", "world"}) {
    m[key] = std::string(PDBT_SOURCE_DIR "/specs/house_search/") +
             std::filesystem::path(m[key].get<std::string>()).filename().string();
  }
  m[at] = value;
  const std::string dir = PDBT_BINARY_DIR "/tests/sim/variants";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name + ".json";
  std::ofstream(path) << m.dump(2);
  return path;
}

bool has_error_naming(const std::vector<logic::Diagnostic>& diagnostics, const std::string& key) {
  for (const auto& d : diagnostics) {
    if (d.severity == logic::Severity::Error && d.message.find(key) != std::string::npos &&
        d.location.line > 0)
      return true;
  }
  return false;
}

}  // namespace

TEST(NulInKey, AnObjectAttributeIsReadUnderItsWholeName) {
  auto r = sim::load_world_text(world_with(R"({"Bomb\u0000x": true})", "{}"), "w.json");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.value->floors[0].objects[0].attributes.at(kNulKey));
  EXPECT_EQ(r.value->floors[0].objects[0].attributes.count("Bomb"), 0u);
}

TEST(NulInKey, ADetectionClassIsReadUnderItsWholeName) {
  auto r =
      sim::load_world_text(world_with("{}", R"({"Bomb\u0000x": 0.25, "Bomb": 0.5})"), "w.json");
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r.value->robot.sensor.detection.at(kNulKey), 0.25);
  EXPECT_DOUBLE_EQ(r.value->robot.sensor.detection.at("Bomb"), 0.5);
}

TEST(NulInKey, AnOperatorOrderIsALocatedUnknownAtom) {
  auto path = house_mission_with("nul_order", nlohmann::json::json_pointer("/operator/initial"),
                                 {{std::string("operatorSaysMove\0x", 18), true}});
  auto r = sim::load_sim_mission(path);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has_error_naming(r.diagnostics, "operatorSaysMove")) << r.diagnostics.size();
}

TEST(NulInKey, ASkillNodeIdIsALocatedUnknownId) {
  auto path = house_mission_with("nul_skill", nlohmann::json::json_pointer("/simulation/skills"),
                                 {{std::string("Search\0x", 8), "search"}});
  auto r = sim::load_sim_mission(path);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has_error_naming(r.diagnostics, "Search")) << r.diagnostics.size();
}
