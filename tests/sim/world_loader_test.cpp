#include <gtest/gtest.h>

#include <algorithm>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/sim/world_loader.hpp"

using namespace pdbt;

namespace {

const char* kSmallWorld = R"({
  "format": "pdbt-world/1",
  "name": "two rooms",
  "floors": [
    { "name": "ground",
      "walls": [ { "from_m": [0, 0], "to_m": [10, 0] },
                 { "polygon_m": [[4, 0], [4.2, 0], [4.2, 4], [4, 4]] } ],
      "doors": [ { "name": "Door1", "from_m": [4.1, 1], "to_m": [4.1, 2], "state": "locked" } ],
      "waypoints": [ { "name": "StartPoint", "at_m": [1, 1], "kind": "start" },
                     { "name": "Room1", "at_m": [6, 1] } ],
      "objects": [ { "name": "Bomb1", "class": "Bomb", "attributes": { "aboutToExplode": true },
                     "at_m": [7, 3], "appears_at_s": 12.5 } ] } ],
  "spawn_areas": [ { "name": "TrapArea", "floor": "ground", "min_m": [5, 1], "max_m": [8, 3],
                     "object": { "name": "Trap", "class": "Boobytrap" },
                     "probability": 0.5, "appears_between_s": [0, 30] } ],
  "robot": { "radius_m": 0.3, "sensor": { "fov_rad": 1.5, "detection": { "Boobytrap": 0.4 } } }
})";

std::string first_error(const logic::Result<sim::WorldDef>& r) {
  return r.diagnostics.empty() ? "" : logic::format(r.diagnostics.front());
}

}  // namespace

TEST(WorldLoader, ReadsEveryKindOfElementWithUnits) {
  auto r = sim::load_world_text(kSmallWorld, "w.json");
  ASSERT_TRUE(r.ok()) << first_error(r);
  const auto& w = *r.value;
  ASSERT_EQ(w.floors.size(), 1u);
  const auto& f = w.floors[0];
  EXPECT_EQ(f.walls.size(), 2u);
  EXPECT_EQ(f.walls[1].points.size(), 4u);
  EXPECT_EQ(f.doors[0].state, sim::DoorState::Locked);
  EXPECT_DOUBLE_EQ(f.doors[0].open_time_s, 2.0);
  EXPECT_EQ(f.waypoints[1].name, "Room1");
  EXPECT_TRUE(f.objects[0].attributes.at("aboutToExplode"));
  EXPECT_DOUBLE_EQ(f.objects[0].appears_at_s, 12.5);
  EXPECT_DOUBLE_EQ(w.spawn_areas[0].probability, 0.5);
  EXPECT_DOUBLE_EQ(w.spawn_areas[0].appears_until_s, 30.0);
  EXPECT_DOUBLE_EQ(w.robot.radius_m, 0.3);
  EXPECT_DOUBLE_EQ(w.robot.sensor.detection.at("Boobytrap"), 0.4);
  EXPECT_EQ(w.robot.start, "StartPoint");
}

TEST(WorldLoader, SyntaxErrorIsLocated) {
  auto r = sim::load_world_text("{\n  \"floors\": [\n    1,,\n  ]\n}", "bad.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].location.line, 3);
  EXPECT_EQ(r.diagnostics[0].location.column, 7);
  EXPECT_EQ(r.diagnostics[0].code, logic::codes::kJsonSyntax);
}

TEST(WorldLoader, UnknownFieldGetsLocationAndSuggestion) {
  std::string text = kSmallWorld;
  text.replace(text.find("\"radius_m\": 0.3"), 10, "\"radius_mm\"");
  auto r = sim::load_world_text(text, "w.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].code, logic::codes::kJsonUnknownKey);
  EXPECT_EQ(r.diagnostics[0].message, "unknown field 'radius_mm'");
  EXPECT_EQ(r.diagnostics[0].suggestion, "radius_m");
  EXPECT_EQ(r.diagnostics[0].location.line, 16);
  EXPECT_EQ(r.diagnostics[0].location.column, 14);
}

TEST(WorldLoader, OutOfRangeNumberIsLocatedAtTheValue) {
  std::string text = kSmallWorld;
  text.replace(text.find("\"probability\": 0.5"), 18, "\"probability\": 1.5");
  auto r = sim::load_world_text(text, "w.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(first_error(r), "w.json:15:37: error: value 1.5 out of range: must be in [0, 1]");
}

TEST(WorldLoader, ReportsEveryErrorOfOneLoad) {
  std::string text = kSmallWorld;
  text.replace(text.find("\"state\": \"locked\""), 17, "\"state\": \"ajar\"");
  text.replace(text.find("\"at_m\": [6, 1]"), 14, "\"at_m\": [6]");
  auto r = sim::load_world_text(text, "w.json");
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_NE(r.diagnostics[0].message.find("unknown door state 'ajar'"), std::string::npos);
  EXPECT_NE(r.diagnostics[1].message.find("expected a point [x, y]"), std::string::npos);
}

TEST(WorldLoader, DuplicateNamesPointToTheFirstDefinition) {
  std::string text = kSmallWorld;
  text.replace(text.find("\"Bomb1\""), 7, "\"Room1\"");
  auto r = sim::load_world_text(text, "w.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(first_error(r), "w.json:11:20: error: duplicate name 'Room1' (first defined at 10:22)");
}

TEST(WorldLoader, UnknownReferenceGetsSuggestion) {
  std::string text = kSmallWorld;
  text.replace(text.find("\"radius_m\": 0.3"), 15, "\"start\": \"Rom1\"");
  auto r = sim::load_world_text(text, "w.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].message, "robot start 'Rom1' is not a waypoint");
  EXPECT_EQ(r.diagnostics[0].suggestion, "Room1");
}

TEST(WorldLoader, RejectsNonConvexPolygon) {
  std::string text = kSmallWorld;
  text.replace(text.find("[4.2, 4], [4, 4]"), 16, "[4.1, 0.5], [4, 4]");
  auto r = sim::load_world_text(text, "w.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(first_error(r).find("not strictly convex"), std::string::npos);
}

TEST(WorldLoader, MissingFileIsAnError) {
  auto r = sim::load_world_file("/nonexistent/world.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].location.file, "/nonexistent/world.json");
}

TEST(WorldLoader, HouseSearchWorldLoads) {
  auto r = sim::load_world_file(PDBT_SOURCE_DIR "/specs/house_search/world.json");
  ASSERT_TRUE(r.ok()) << first_error(r);
  EXPECT_EQ(r.value->floors.size(), 2u);
  auto names = sim::place_names(*r.value);
  for (int i = 1; i <= 11; ++i) {
    EXPECT_NE(std::find(names.begin(), names.end(), "Room" + std::to_string(i)), names.end()) << i;
  }
  for (const char* n : {"StartPoint", "FrontDoor", "Hallway", "Stairs", "StairsTop"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
}
