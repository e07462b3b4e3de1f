// The mission file's sections: each layer owns its keys; the mission layer warns about the rest.
#include <gtest/gtest.h>

#include <algorithm>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/mission/mission_file.hpp"

namespace pdbt::mission {
namespace {

TEST(MissionSections, KeysOfEveryLayerPassAndOthersWarnAtTheKeyWithASuggestion) {
  logic::JsonDocument doc(
      "{\n  \"tree\": \"t.xml\",\n  \"operator\": {},\n  \"simulation\": {},\n"
      "  \"verification\": {},\n  \"wrold\": \"w.json\"\n}",
      "m.json");
  auto warnings = check_sections(doc);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].severity, logic::Severity::Warning);
  EXPECT_EQ(warnings[0].code, bt::codes::kMissionUnknownKey);
  EXPECT_EQ(logic::format(warnings[0]),
            "m.json:6:3: warning: unknown mission field 'wrold' (did you mean 'world'?)");
}

TEST(MissionSections, EveryLayersKeysAreKnown) {
  auto keys = mission_keys();
  for (const char* key : {"policies", "tree", "world", "bindings", "operator", "simulation",
                          "verification", "description"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  }
}

TEST(MissionSections, NothingForADocumentThatIsNotAnObject) {
  EXPECT_TRUE(check_sections(logic::JsonDocument("[1]", "m.json")).empty());
  EXPECT_TRUE(check_sections(logic::JsonDocument("{", "m.json")).empty());
}

}  // namespace
}  // namespace pdbt::mission
