// The report's P(within k) curves (from the answers of check_probabilistic) and the summary line
// of a probabilistic property.
#include <gtest/gtest.h>

#include <cmath>

#include "pdbt/mission/probabilistic_summary.hpp"
#include "pdbt/mission/reach_curve.hpp"
#include "pdbt/prob/check.hpp"

namespace pdbt::mission {
namespace {

TEST(ReachCurve, TheMissionsCurveEndsAtItsBoundedProperty) {
  auto loaded = bt::load_mission(PDBT_SOURCE_DIR "/examples/probabilistic/mission.json");
  ASSERT_TRUE(loaded.ok());
  auto checked = prob::check_probabilistic(*loaded.value);
  ASSERT_TRUE(checked.ok());
  const std::vector<ReachCurve> curves = reach_curves(*checked.value);
  ASSERT_EQ(curves.size(), 1u);  // fire-early, within 3
  const ReachCurve& curve = curves.front();
  EXPECT_EQ(curve.name, "fire-early");
  ASSERT_EQ(curve.max.size(), 3u);
  const prob::PropertyAnswer& fire_early = checked.value->properties[1];
  ASSERT_EQ(fire_early.source->name, "fire-early");
  EXPECT_EQ(curve.max.back(), fire_early.answer.max);
  EXPECT_LT(curve.max[0], curve.max[1]);
  EXPECT_LT(curve.max[1], curve.max[2]);
  EXPECT_EQ(curve.min, curve.max);  // a DTMC
}

}  // namespace
}  // namespace pdbt::mission

namespace pdbt::mission {
namespace {

TEST(ProbabilisticSummary, SaysValueOrIntervalErrorBoundVerdictAndEstimate) {
  const auto dtmc = nlohmann::json::parse(R"({"form": "violation", "value": 0.0209289837562,
    "min": 0.0209289837562, "max": 0.0209289837562, "error_bound": 1.1e-18, "at_most": 0.01,
    "verdict": "violated", "monte_carlo": {"runs": 2000, "estimate": 0.0215, "low": 0.015,
    "high": 0.03}})");
  EXPECT_EQ(probabilistic_summary(dtmc),
            "P = 0.0209289837562 ± 1.1e-18  violated (above 0.01)  Monte Carlo 0.0215 in "
            "[0.015, 0.03] (2000 runs)");
  const auto mdp = nlohmann::json::parse(
      R"({"form": "expected_ticks", "min": 4, "max": "inf", "error_bound": 0})");
  EXPECT_EQ(probabilistic_summary(mdp), "E in [4, inf] ± 0");
}

}  // namespace
}  // namespace pdbt::mission
