// Held numbers: a decreasing int's value is kept in the state, a leaf's "sets" gives the next
// tick's value; the explicit engine's verdicts, and BMC's, k-induction's and PDR's with the same
// trace lengths; the engines that keep no values refuse at the entry.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "pdbt/bt/mission.hpp"
#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/model.hpp"
#include "pdbt/mc/promela.hpp"
#include "pdbt/mc/symbolic.hpp"

namespace pdbt::mc {
namespace {

namespace fs = std::filesystem;

// Move is forbidden below 3 %; the tree moves, then (if bound) charges, each tick afresh.
struct BatteryMission {
  fs::path dir;
  std::optional<bt::LoadedMission> loaded;
  std::optional<bt::PropertySet> properties;

  explicit BatteryMission(
      const std::string& environment, const std::string& charge = R"("outcomes": ["SUCCESS"])",
      const std::string& property = R"js("always": "executing(move)")js",
      const std::string& numbers = "battery: int [0, 10]; level: real [0, 1];") {
    dir = fs::temp_directory_path() /
          ("pdbt_held_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    write("p.policy", "numbers { " + numbers +
                          " }\n"
                          "actions { move }\npolicy Low: battery < 3 -> F move;\n");
    write("t.xml",
          "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Sequence>"
          "<Move/><Charge/></Sequence></BehaviorTree></root>");
    write("m.json",
          "{ \"policies\": \"p.policy\", \"tree\": \"t.xml\", \"repeat\": true,\n"
          "\"bindings\": { \"Move\": { \"performs\": \"move\", \"outcomes\": "
          "[\"SUCCESS\"] },\n\"Charge\": { " +
              charge + " } },\n\"environment\": " + environment +
              ",\n\"properties\": [ { \"name\": \"moves\", " + property + " } ] }\n");
    auto m = bt::load_mission((dir / "m.json").string());
    for (const auto& d : m.diagnostics) {
      if (d.severity == logic::Severity::Error) ADD_FAILURE() << logic::format(d);
    }
    if (!m.ok()) return;
    loaded = std::move(*m.value);
    auto p = bt::compile_properties(loaded->mission.properties, loaded->property_scope(),
                                    loaded->mission.builtins);
    for (const auto& d : p.diagnostics) ADD_FAILURE() << logic::format(d);
    if (p.ok()) properties = std::move(*p.value);
  }
  ~BatteryMission() { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
  }
  McSpec spec() const { return properties ? spec_of(*loaded, *properties) : McSpec{}; }
  // The explicit engine's verdict of "moves" and the length of its counterexample (0 when it
  // holds); BMC, k-induction and PDR must give the same.
  std::pair<Verdict, std::size_t> moves() const {
    if (!properties) return {Verdict::Unknown, 0};
    auto model = McModel::create(spec());
    EXPECT_TRUE(model.ok());
    if (!model.ok()) return {Verdict::Unknown, 0};
    const auto explicit_moves = of_moves(check_explicit(**model.value));
    for (SymbolicEngine engine : {SymbolicEngine::Bmc, SymbolicEngine::Kind, SymbolicEngine::Pdr}) {
      SymbolicOptions options;
      options.engine = engine;
      options.depth = 12;
      EXPECT_EQ(of_moves(verify_symbolic(**model.value, options)), explicit_moves)
          << "engine " << static_cast<int>(engine);
    }
    return explicit_moves;
  }
  static std::pair<Verdict, std::size_t> of_moves(const McResult& r) {
    for (const auto& p : r.properties) {
      if (p.name == "moves") return {p.verdict, p.trace ? p.trace->steps.size() : 0};
    }
    return {Verdict::Unknown, 0};
  }
};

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

TEST(HeldNumbers, ADropMayBeAnyWholeNumberOfItsInterval) {
  // From 5 at tick 1, tick 2 may keep 5, or drop to 4 or to 3.
  const char* drain = R"({ "battery": { "decreasing": [0, 2], "initial": [5, 5] } })";
  for (const char* after : {"battery < 5", "battery != 4", "battery != 3"}) {
    BatteryMission m(drain, R"("outcomes": ["SUCCESS"])",
                     std::string(R"("always": "ticks <= 1 | )") + after + "\"");
    EXPECT_EQ(m.moves(), std::make_pair(Verdict::Violated, std::size_t{2})) << after;
  }
}

TEST(HeldNumbers, AnIntWithoutARangeIsHeldBetweenItsInitialAndItsSetValues) {
  // 5 at tick 1, then Charge's 1 at tick 2: the gate stops the move. The symbolic engines keep
  // it in [1, 5], as value - 1.
  BatteryMission m(R"({ "battery": { "initial": [5, 5] } })",
                   R"("outcomes": ["SUCCESS"], "sets": { "battery": 1 })",
                   R"js("always": "executing(move)")js", "battery: int;");
  EXPECT_EQ(m.moves(), std::make_pair(Verdict::Violated, std::size_t{2}));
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

TEST(HeldNumbers, ThePromelaExportRefusesAHeldNumber) {
  BatteryMission m(R"({ "battery": { "decreasing": [1, 1], "initial": [5, 5] } })");
  auto promela = to_promela(m.spec(), "held");
  ASSERT_FALSE(promela.ok());
  EXPECT_NE(promela.diagnostics.front().message.find("the Promela export"), std::string::npos);
}

}  // namespace
}  // namespace pdbt::mc
