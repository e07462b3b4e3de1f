// The Monte Carlo cross-check on the house search, whose valid valuations have a mass of about
// 3e-7 per tick under the atoms' independent draws: the runs must draw from the conditioned
// distribution, and the exact DTMC values must lie in their 99 % intervals. The seed is fixed, so
// the test is deterministic; three 99 % intervals all hold for about 97 % of seeds, and a change
// of the house model may move this seed's runs out (seed 2 did when the battery rule came in,
// while seeds 1 and 3-10 all hold: docs/verification.md gives their estimates).
#include <gtest/gtest.h>

#include <string>

#include "pdbt/prob/check.hpp"

namespace pdbt::prob {
namespace {

TEST(MonteCarlo, HouseSearchExactValuesLieInThe99PercentIntervalsOf2000Runs) {
  auto loaded = bt::load_mission(std::string(PDBT_SOURCE_DIR) + "/specs/house_search/mission.json");
  ASSERT_TRUE(loaded.ok());
  ProbOptions options;
  options.samples = 2000;
  options.seed = 1;
  const auto checked = check_probabilistic(*loaded.value, options);
  for (const auto& d : checked.diagnostics) ADD_FAILURE() << logic::format(d);
  ASSERT_TRUE(checked.ok());
  ASSERT_FALSE(checked.value->mdp);
  ASSERT_EQ(checked.value->properties.size(), 3u);
  for (const PropertyAnswer& p : checked.value->properties) {
    ASSERT_TRUE(p.estimate);
    EXPECT_EQ(p.estimate->runs, 2000u);
    EXPECT_LE(p.estimate->low, p.answer.max) << p.source->name;
    EXPECT_LE(p.answer.max, p.estimate->high) << p.source->name;
  }
}

}  // namespace
}  // namespace pdbt::prob
