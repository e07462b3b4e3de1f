// to_text writes a formula back in the property language, so that it parses again to the same
// formula: a node is written as a name the parser resolves to it (its name attribute or ID),
// not as its path, which the property language cannot spell ('/' is no name character).
#include <gtest/gtest.h>

#include <string>

#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/property.hpp"

namespace pdbt::bt {
namespace {

const LoadedMission& house() {
  static const LoadedMission mission =
      *load_mission(std::string(PDBT_SOURCE_DIR) + "/specs/house_search/mission.json").value;
  return mission;
}

// Parses `text`, writes it, parses the writing; returns the written text.
std::string round_trip(const std::string& text) {
  const auto scope = house().property_scope();
  auto first = parse_formula(text, scope, {"m.json", 1, 1});
  EXPECT_TRUE(first.ok()) << text;
  if (!first.ok()) return "";
  const std::string written = to_text(*first.value, first.value->root, scope);
  auto again = parse_formula(written, scope, {"m.json", 1, 1});
  EXPECT_TRUE(again.ok()) << written;
  if (again.ok()) {
    EXPECT_EQ(again.value->nodes[static_cast<std::size_t>(again.value->root)].index,
              first.value->nodes[static_cast<std::size_t>(first.value->root)].index)
        << written;
  }
  return written;
}

TEST(PropertyText, ANodeStatusIsWrittenAsTheNameItWasReadBy) {
  EXPECT_EQ(round_trip("status(FailSafe) == RUNNING"), "status(FailSafe) == RUNNING");
}

TEST(PropertyText, TheRootIsWrittenAsRoot) {
  EXPECT_EQ(round_trip("status(root) != FAILURE"), "status(root) != FAILURE");
}

}  // namespace
}  // namespace pdbt::bt
