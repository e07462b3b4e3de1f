// Held numbers in the explicit engine: a decreasing int's value is kept in the state, a leaf's
// "sets" gives the next tick's value, and the engines that keep no values refuse at the entry.
#include <gtest/gtest.h>

#include "battery_mission.hpp"
#include "pdbt/mc/symbolic.hpp"

namespace pdbt::mc {
namespace {

TEST(HeldNumbers, ADecreasingBatteryFallsBelowTheThresholdAfterItsDrops) {
  // 5, 4, 3, then 2 at tick 4: the gate stops the move.
  BatteryMission m(R"({ "battery": { "decreasing": [1, 1], "initial": [5, 5] } })");
  EXPECT_EQ(m.moves(), std::make_pair(Verdict::Violated, std::size_t{4}));
}

TEST(HeldNumbers, TheShortestCounterexampleTakesTheLargestDrops) {
  // 9, then 9 - 3 = 6, 3, 0: tick 4.
  BatteryMission m(R"({ "battery": { "decreasing": [1, 3], "initial": [9, 10] } })");
  EXPECT_EQ(m.moves(), std::make_pair(Verdict::Violated, std::size_t{4}));
}

TEST(HeldNumbers, ANumberThatDoesNotDropKeepsItsInitialValue) {
  BatteryMission m(R"({ "battery": { "initial": [3, 10] } })");
  EXPECT_EQ(m.moves().first, Verdict::Holds);
}

TEST(HeldNumbers, AFreeNumberFallsBelowTheThresholdAtOnce) {
  BatteryMission m(R"({})");
  EXPECT_EQ(m.moves(), std::make_pair(Verdict::Violated, std::size_t{1}));
}

TEST(HeldNumbers, ALeafThatSetsTheNumberGivesTheNextTickItsValue) {
  // 3 at tick 1, then Charge's 10 at tick 2 (no drop after a set), 10 again: never below 3.
  BatteryMission charged(R"({ "battery": { "decreasing": [2, 2], "initial": [3, 3] } })",
                         R"("outcomes": ["SUCCESS"], "sets": { "battery": 10 })");
  EXPECT_EQ(charged.moves().first, Verdict::Holds);
  BatteryMission uncharged(R"({ "battery": { "decreasing": [2, 2], "initial": [3, 3] } })");
  EXPECT_EQ(uncharged.moves(), std::make_pair(Verdict::Violated, std::size_t{2}));
}

TEST(HeldNumbers, APropertyThatComparesAHeldNumberSeesItsValue) {
  // 5, 4, 3, 2, then 1 at tick 5 (the tree repeats after the gate stops the move).
  const char* drain = R"({ "battery": { "decreasing": [1, 1], "initial": [5, 5] } })";
  BatteryMission m(drain, R"("outcomes": ["SUCCESS"])", R"("always": "battery >= 2")");
  EXPECT_EQ(m.moves(), std::make_pair(Verdict::Violated, std::size_t{5}));
  BatteryMission gated(drain, R"("outcomes": ["SUCCESS"])",
                       R"js("always": "battery < 3 -> !executing(move)")js");
  EXPECT_EQ(gated.moves().first, Verdict::Holds);
}

TEST(HeldNumbers, AConditionThatReadsAComparisonSeesTheHeldValue) {
  // Charge succeeds (and charges) only below its threshold: below 4 it charges before the
  // battery reaches 2; below 2 it is too late, the move is stopped at 2 (tick 4).
  const char* drain = R"({ "battery": { "decreasing": [1, 1], "initial": [5, 5] } })";
  BatteryMission early(drain, R"("reads": "battery < 4", "sets": { "battery": 10 })");
  EXPECT_EQ(early.moves().first, Verdict::Holds);
  BatteryMission late(drain, R"("reads": "battery < 2", "sets": { "battery": 10 })");
  EXPECT_EQ(late.moves(), std::make_pair(Verdict::Violated, std::size_t{4}));
}

TEST(HeldNumbers, AHeldRealIsRefusedAtItsEntry) {
  BatteryMission m(R"({ "level": { "initial": [0, 1] } })");
  auto model = McModel::create(m.spec());
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.diagnostics.front().code, std::string("mc/inexact-numbers"));
  EXPECT_EQ(model.diagnostics.front().location.line, 4);
  EXPECT_NE(model.diagnostics.front().message.find("'level' is a real"), std::string::npos);
}

TEST(HeldNumbers, TheSymbolicEnginesRefuseAHeldNumber) {
  BatteryMission m(R"({ "battery": { "decreasing": [1, 1], "initial": [5, 5] } })");
  auto model = McModel::create(m.spec());
  ASSERT_TRUE(model.ok());
  for (SymbolicEngine engine : {SymbolicEngine::Bmc, SymbolicEngine::Kind, SymbolicEngine::Pdr}) {
    SymbolicOptions options;
    options.engine = engine;
    McResult r = verify_symbolic(**model.value, options);
    for (const auto& p : r.properties) {
      EXPECT_EQ(p.verdict, Verdict::Unknown);
      EXPECT_NE(p.message.find("m.json:4:"), std::string::npos) << p.message;
      EXPECT_NE(p.message.find("the symbolic engines"), std::string::npos) << p.message;
    }
  }
}

}  // namespace
}  // namespace pdbt::mc
