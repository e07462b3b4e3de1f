// Held numbers: a decreasing int's value is kept in the state, a leaf's "sets" gives the next
// tick's value; the explicit engine's verdicts, and BMC's, k-induction's and PDR's with the same
// trace lengths; a held real is refused at its entry.
#include <gtest/gtest.h>

#include "battery_mission.hpp"
#include "pdbt/mc/symbolic.hpp"

namespace pdbt::mc {
namespace {

std::pair<Verdict, std::size_t> of_moves(const McResult& r) {
  for (const auto& p : r.properties) {
    if (p.name == "moves") return {p.verdict, p.trace ? p.trace->steps.size() : 0};
  }
  return {Verdict::Unknown, 0};
}

// The explicit engine's verdict of "moves" and the length of its counterexample (0 when it
// holds); BMC, k-induction and PDR must give the same.
std::pair<Verdict, std::size_t> moves(const BatteryMission& m) {
  const auto explicit_moves = m.moves();
  if (!m.properties) return explicit_moves;
  auto model = McModel::create(m.spec());
  if (!model.ok()) return explicit_moves;
  for (SymbolicEngine engine : {SymbolicEngine::Bmc, SymbolicEngine::Kind, SymbolicEngine::Pdr}) {
    SymbolicOptions options;
    options.engine = engine;
    options.depth = 12;
    EXPECT_EQ(of_moves(verify_symbolic(**model.value, options)), explicit_moves)
        << "engine " << static_cast<int>(engine);
  }
  return explicit_moves;
}

TEST(HeldNumbers, ADecreasingBatteryFallsBelowTheThresholdAfterItsDrops) {
  // 5, 4, 3, then 2 at tick 4: the gate stops the move.
  BatteryMission m(R"({ "battery": { "decreasing": [1, 1], "initial": [5, 5] } })");
  EXPECT_EQ(moves(m), std::make_pair(Verdict::Violated, std::size_t{4}));
}

TEST(HeldNumbers, TheShortestCounterexampleTakesTheLargestDrops) {
  // 9, then 9 - 3 = 6, 3, 0: tick 4.
  BatteryMission m(R"({ "battery": { "decreasing": [1, 3], "initial": [9, 10] } })");
  EXPECT_EQ(moves(m), std::make_pair(Verdict::Violated, std::size_t{4}));
}

TEST(HeldNumbers, ADropMayBeAnyWholeNumberOfItsInterval) {
  // From 5 at tick 1, tick 2 may keep 5, or drop to 4 or to 3.
  const char* drain = R"({ "battery": { "decreasing": [0, 2], "initial": [5, 5] } })";
  for (const char* after : {"battery < 5", "battery != 4", "battery != 3"}) {
    BatteryMission m(drain, R"("outcomes": ["SUCCESS"])",
                     std::string(R"("always": "ticks <= 1 | )") + after + "\"");
    EXPECT_EQ(moves(m), std::make_pair(Verdict::Violated, std::size_t{2})) << after;
  }
}

TEST(HeldNumbers, AnIntWithoutARangeIsHeldBetweenItsInitialAndItsSetValues) {
  // 5 at tick 1, then Charge's 1 at tick 2: the gate stops the move. The symbolic engines keep
  // it in [1, 5], as value - 1.
  BatteryMission m(R"({ "battery": { "initial": [5, 5] } })",
                   R"("outcomes": ["SUCCESS"], "sets": { "battery": 1 })",
                   R"js("always": "executing(move)")js", "battery: int;");
  EXPECT_EQ(moves(m), std::make_pair(Verdict::Violated, std::size_t{2}));
}

TEST(HeldNumbers, ANumberThatDoesNotDropKeepsItsInitialValue) {
  BatteryMission m(R"({ "battery": { "initial": [3, 10] } })");
  EXPECT_EQ(moves(m).first, Verdict::Holds);
}

TEST(HeldNumbers, AFreeNumberFallsBelowTheThresholdAtOnce) {
  BatteryMission m(R"({})");
  EXPECT_EQ(moves(m), std::make_pair(Verdict::Violated, std::size_t{1}));
}

TEST(HeldNumbers, ALeafThatSetsTheNumberGivesTheNextTickItsValue) {
  // 3 at tick 1, then Charge's 10 at tick 2 (no drop after a set), 10 again: never below 3.
  BatteryMission charged(R"({ "battery": { "decreasing": [2, 2], "initial": [3, 3] } })",
                         R"("outcomes": ["SUCCESS"], "sets": { "battery": 10 })");
  EXPECT_EQ(moves(charged).first, Verdict::Holds);
  BatteryMission uncharged(R"({ "battery": { "decreasing": [2, 2], "initial": [3, 3] } })");
  EXPECT_EQ(moves(uncharged), std::make_pair(Verdict::Violated, std::size_t{2}));
}

TEST(HeldNumbers, APropertyThatComparesAHeldNumberSeesItsValue) {
  // 5, 4, 3, 2, then 1 at tick 5 (the tree repeats after the gate stops the move).
  const char* drain = R"({ "battery": { "decreasing": [1, 1], "initial": [5, 5] } })";
  BatteryMission m(drain, R"("outcomes": ["SUCCESS"])", R"("always": "battery >= 2")");
  EXPECT_EQ(moves(m), std::make_pair(Verdict::Violated, std::size_t{5}));
  BatteryMission gated(drain, R"("outcomes": ["SUCCESS"])",
                       R"js("always": "battery < 3 -> !executing(move)")js");
  EXPECT_EQ(moves(gated).first, Verdict::Holds);
}

TEST(HeldNumbers, AConditionThatReadsAComparisonSeesTheHeldValue) {
  // Charge succeeds (and charges) only below its threshold: below 4 it charges before the
  // battery reaches 2; below 2 it is too late, the move is stopped at 2 (tick 4).
  const char* drain = R"({ "battery": { "decreasing": [1, 1], "initial": [5, 5] } })";
  BatteryMission early(drain, R"("reads": "battery < 4", "sets": { "battery": 10 })");
  EXPECT_EQ(moves(early).first, Verdict::Holds);
  BatteryMission late(drain, R"("reads": "battery < 2", "sets": { "battery": 10 })");
  EXPECT_EQ(moves(late), std::make_pair(Verdict::Violated, std::size_t{4}));
}

TEST(HeldNumbers, AHeldRealIsRefusedAtItsEntry) {
  BatteryMission m(R"({ "level": { "initial": [0, 1] } })");
  auto model = McModel::create(m.spec());
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.diagnostics.front().code, std::string("mc/inexact-numbers"));
  EXPECT_EQ(model.diagnostics.front().location.line, 4);
  EXPECT_NE(model.diagnostics.front().message.find("'level' is a real"), std::string::npos);
}

// The explicit state keeps a held value in a 32-bit word: a value beyond it would wrap and the
// verdict would be the wrapped number's. Refused at the entry, for every engine.
TEST(HeldNumbers, AHeldIntBeyond32BitsIsRefusedAtItsEntry) {
  BatteryMission m(
      R"({ "battery": { "decreasing": [1, 1], "initial": [4294967299, 4294967299] } })",
      R"("outcomes": ["SUCCESS"])", R"js("always": "executing(move)")js",
      "battery: int [0, 10000000000];");
  ASSERT_TRUE(m.properties);
  auto model = McModel::create(m.spec());
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.diagnostics.front().code, std::string("mc/inexact-numbers"));
  EXPECT_EQ(model.diagnostics.front().location.line, 4);
  EXPECT_NE(model.diagnostics.front().message.find("32-bit"), std::string::npos)
      << model.diagnostics.front().message;
}

}  // namespace
}  // namespace pdbt::mc
