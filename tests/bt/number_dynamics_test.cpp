// Held numbers in the mission file: "environment" objects ({ "decreasing", "initial" }) and
// the bindings' "sets", with a located error for each bad entry.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/number_dynamics.hpp"

namespace pdbt::bt {
namespace {

namespace fs = std::filesystem;

struct NumberMission {
  fs::path dir;
  NumberMission() {
    dir = fs::temp_directory_path() /
          ("pdbt_numdyn_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    write("p.policy",
          "numbers { battery: int [0, 10]; temp: real; level: real [0, 1]; }\n"
          "actions { move }\npolicy Low: battery < 3 -> F move;\n");
    write("t.xml",
          "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Sequence>"
          "<Move/><Charge/></Sequence></BehaviorTree></root>");
  }
  ~NumberMission() { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
  }
  // A mission whose "environment" and Charge binding are given (JSON text).
  logic::Result<LoadedMission> load(const std::string& environment,
                                    const std::string& charge = R"({ "outcomes": ["SUCCESS"] })") {
    write("m.json",
          "{\n\"policies\": \"p.policy\", \"tree\": \"t.xml\",\n"
          "\"bindings\": { \"Move\": { \"performs\": \"move\" },\n\"Charge\": " +
              charge + " },\n\"environment\": " + environment + "\n}\n");
    return load_mission((dir / "m.json").string());
  }
};

std::string first_error(const std::vector<logic::Diagnostic>& diags) {
  for (const auto& d : diags) {
    if (d.severity == logic::Severity::Error) {
      auto copy = d;
      copy.location.file = fs::path(copy.location.file).filename().string();
      return logic::format(copy);
    }
  }
  return "";
}

TEST(NumberDynamics, AHeldNumberKeepsItsDropAndInitialInterval) {
  NumberMission m;
  auto loaded = m.load(R"({ "battery": { "decreasing": [1, 2], "initial": [8, 10] } })");
  ASSERT_TRUE(loaded.ok()) << first_error(loaded.diagnostics);
  const NumberDynamics& battery = loaded.value->numbers[0];
  EXPECT_FALSE(battery.free);
  EXPECT_EQ(battery.drop_min, logic::Rational(1));
  EXPECT_EQ(battery.drop_max, logic::Rational(2));
  EXPECT_EQ(battery.initial_min, logic::Rational(8));
  EXPECT_EQ(battery.initial_max, logic::Rational(10));
  EXPECT_EQ(battery.location.line, 5);
  EXPECT_TRUE(loaded.value->numbers[1].free);
}

TEST(NumberDynamics, TheInitialIntervalDefaultsToTheWholeRangeAndTheDropToNone) {
  NumberMission m;
  auto loaded = m.load(R"({ "battery": {} })");
  ASSERT_TRUE(loaded.ok()) << first_error(loaded.diagnostics);
  const NumberDynamics& battery = loaded.value->numbers[0];
  EXPECT_EQ(battery.initial_min, logic::Rational(0));
  EXPECT_EQ(battery.initial_max, logic::Rational(10));
  EXPECT_EQ(battery.drop_max, logic::Rational(0));
}

TEST(NumberDynamics, ALeafSetsAHeldNumberOnSuccess) {
  NumberMission m;
  auto loaded = m.load(R"({ "battery": { "decreasing": [1, 1] } })",
                       R"({ "outcomes": ["SUCCESS"], "sets": { "battery": 10 } })");
  ASSERT_TRUE(loaded.ok()) << first_error(loaded.diagnostics);
  const Tree& tree = loaded.value->tree;
  const Node* charge = nullptr;
  for (const Node& n : tree.nodes) {
    if (n.id == "Charge") charge = &n;
  }
  ASSERT_NE(charge, nullptr);
  ASSERT_EQ(charge->leaf.sets.size(), 1u);
  EXPECT_EQ(charge->leaf.sets[0].number, 0);
  EXPECT_EQ(charge->leaf.sets[0].value, logic::Rational(10));
}

TEST(NumberDynamics, IntDropsClampAtTheRangesLowerEnd) {
  logic::NumberVar var;
  var.kind = logic::NumberKind::Int;
  var.min = logic::Rational(0);
  NumberDynamics d;
  d.free = false;
  d.drop_min = 1;
  d.drop_max = 3;
  EXPECT_EQ(int_drops(var, d, 5), (std::vector<std::int64_t>{2, 3, 4}));
  EXPECT_EQ(int_drops(var, d, 1), (std::vector<std::int64_t>{0}));
}

TEST(NumberDynamics, AConditionThatReadsAComparisonGetsItsAtom) {
  NumberMission m;
  auto loaded = m.load(R"({})", R"({ "reads": "battery<25" })");
  ASSERT_TRUE(loaded.ok()) << first_error(loaded.diagnostics);
  const auto& policies = loaded.value->policies;
  auto atom = policies.find_atom("battery < 25");
  ASSERT_TRUE(atom.has_value());
  ASSERT_NE(policies.comparison_of(*atom), nullptr);
  for (const Node& n : loaded.value->tree.nodes) {
    if (n.id == "Charge") {
      EXPECT_EQ(n.leaf.reads, *atom);
    }
  }
  EXPECT_EQ(loaded.value->dynamics.size(), policies.atoms.size());
}

TEST(NumberDynamics, AConditionThatReadsABadComparisonIsALocatedError) {
  NumberMission m;
  auto loaded = m.load(R"({})", R"({ "reads": "batery < 25" })");
  EXPECT_FALSE(loaded.ok());
  EXPECT_EQ(first_error(loaded.diagnostics).substr(0, 12), "m.json:4:23:");
}

TEST(NumberDynamics, APropertyThatComparesANumberReadsItsComparisonAtom) {
  NumberMission m;
  m.write("m.json", R"js({ "policies": "p.policy", "tree": "t.xml",
  "properties": [ { "name": "low", "always": "battery < 3 -> !executing(move)" },
                  { "name": "half", "reachable": "level <= 0.5" } ] })js");
  auto loaded = load_mission((m.dir / "m.json").string());
  ASSERT_TRUE(loaded.ok()) << first_error(loaded.diagnostics);
  auto set = compile_properties(loaded.value->mission.properties, loaded.value->property_scope(),
                                loaded.value->mission.builtins);
  ASSERT_TRUE(set.ok()) << first_error(set.diagnostics);
  const auto& policies = loaded.value->policies;
  for (const char* comparison : {"battery < 3", "level <= 0.5"}) {
    const auto atom = policies.find_atom(comparison);
    ASSERT_TRUE(atom.has_value()) << comparison;
    bool read = false;
    for (const auto& p : set.value->properties) {
      for (const auto& node : p.formula.nodes)
        read |= node.op == FormulaOp::Atom && node.index == *atom;
    }
    EXPECT_TRUE(read) << comparison;
  }
}

TEST(NumberDynamics, APropertyThatNamesANumberWithoutComparingItIsAnError) {
  NumberMission m;
  m.write("m.json", R"js({ "policies": "p.policy", "tree": "t.xml",
  "properties": [ { "name": "bare", "always": "battery" } ] })js");
  auto loaded = load_mission((m.dir / "m.json").string());
  ASSERT_TRUE(loaded.ok()) << first_error(loaded.diagnostics);
  auto set = compile_properties(loaded.value->mission.properties, loaded.value->property_scope(),
                                loaded.value->mission.builtins);
  EXPECT_FALSE(set.ok());
  EXPECT_NE(first_error(set.diagnostics).find("'battery' is a number"), std::string::npos)
      << first_error(set.diagnostics);
}

TEST(NumberDynamics, AMissionVariableOfTheNumbersNameKeepsItsMeaningInProperties) {
  NumberMission m;
  m.write("m.json", R"js({ "policies": "p.policy", "tree": "t.xml",
  "variables": { "battery": { "range": [0, 10], "initial": 10 } },
  "properties": [ { "name": "low", "always": "battery < 5" } ] })js");
  auto loaded = load_mission((m.dir / "m.json").string());
  ASSERT_TRUE(loaded.ok()) << first_error(loaded.diagnostics);
  EXPECT_FALSE(loaded.value->policies.find_atom("battery < 5").has_value());
  auto set = compile_properties(loaded.value->mission.properties, loaded.value->property_scope(),
                                loaded.value->mission.builtins);
  ASSERT_TRUE(set.ok()) << first_error(set.diagnostics);
  bool reads_variable = false;
  for (const auto& p : set.value->properties) {
    if (p.name != "low") continue;
    for (const auto& node : p.formula.nodes) reads_variable |= node.op == FormulaOp::Variable;
  }
  EXPECT_TRUE(reads_variable);
}

struct BadEntry {
  const char* environment;
  const char* charge;
  const char* error;
};

class NumberDynamicsErrors : public ::testing::TestWithParam<BadEntry> {};

TEST_P(NumberDynamicsErrors, AreLocatedAtTheEntry) {
  NumberMission m;
  const BadEntry& e = GetParam();
  auto loaded = e.charge ? m.load(e.environment, e.charge) : m.load(e.environment);
  EXPECT_FALSE(loaded.ok());
  EXPECT_EQ(first_error(loaded.diagnostics), e.error);
}

INSTANTIATE_TEST_SUITE_P(
    Mission, NumberDynamicsErrors,
    ::testing::Values(
        BadEntry{R"({ "battery": { "decreasing": [2, 1] } })", nullptr,
                 "m.json:5:45: error: the interval's lower end is above its upper end"},
        BadEntry{R"({ "battery": { "decreasing": [-1, 1] } })", nullptr,
                 "m.json:5:45: error: a decreasing number drops by at least 0 per tick"},
        BadEntry{R"({ "battery": { "decreasing": [1, "2"] } })", nullptr,
                 "m.json:5:49: error: expected a number (a decimal, no exponent)"},
        BadEntry{R"({ "battery": { "decrease": [1, 1] } })", nullptr,
                 "m.json:5:31: error: unknown number dynamics field 'decrease'"},
        BadEntry{R"({ "batery": { "decreasing": [1, 1] } })", nullptr,
                 "m.json:5:18: error: unknown number 'batery' (did you mean 'battery'?)"},
        BadEntry{R"({ "battery": { "decreasing": [0.5, 1] } })", nullptr,
                 "m.json:5:45: error: 'battery' is an int: it drops by whole numbers per tick"},
        BadEntry{R"({ "battery": { "initial": [5, 12] } })", nullptr,
                 "m.json:5:42: error: the initial interval of 'battery' must lie in its "
                 "declared range and end at integers"},
        BadEntry{R"({ "temp": { "decreasing": [1, 1], "initial": [0, 5] } })", nullptr,
                 "m.json:5:42: error: 'temp' decreases but its range has no lower end to stop "
                 "at: declare its range in the policy file"},
        BadEntry{R"({ "temp": {} })", nullptr,
                 "m.json:5:18: error: 'temp' has no declared range to start anywhere in: give it "
                 "\"initial\": [lo, hi]"},
        BadEntry{R"({ "battery": "sticky" })", nullptr,
                 "m.json:5:18: error: 'battery' is a number: it is \"free\" or held, { "
                 "\"decreasing\": [a, b], \"initial\": [lo, hi] }"},
        BadEntry{R"({})", R"({ "sets": { "battery": 10 } })",
                 "m.json:4:34: error: 'battery' is free (any value at each tick), so a value a "
                 "leaf sets would be lost: hold it in \"environment\" ({ \"initial\": [lo, hi] })"},
        BadEntry{R"({ "battery": {} })", R"({ "sets": { "batery": 10 } })",
                 "m.json:4:33: error: \"sets\" names 'batery', which is not a declared number "
                 "(did you mean 'battery'?)"},
        BadEntry{R"({ "battery": {} })", R"({ "sets": { "battery": 10.5 } })",
                 "m.json:4:34: error: 10.5 is not a value of 'battery' (int from 0 to 10)"}));

}  // namespace
}  // namespace pdbt::bt
