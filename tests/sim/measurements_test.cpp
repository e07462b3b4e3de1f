// The policies' numbers measured in the world: battery, distance, temperature, constants set by
// the operator, how they are made exact, and the located errors of a world that does not
// measure what the policies compare.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pdbt/logic/parser.hpp"
#include "pdbt/sim/diagnostic_codes.hpp"
#include "pdbt/sim/measurements.hpp"
#include "pdbt/sim/sim_mission.hpp"
#include "pdbt/sim/simulation.hpp"
#include "sim_fixture.hpp"

using namespace pdbt;
using namespace pdbt::sim;

namespace {

const char* kPolicies =
    R"(ontology { Object > DangerousObject; DangerousObject > Weapon, Boobytrap; }
numbers { battery: int [0, 100] unit "%"; dist: real [0, 50] unit "m"; temp: real [0, 1000] unit "C"; reserve: int [0, 100] unit "%"; }
actions { move }
policy low: battery < reserve -> F move;
policy near: dist < 2 -> F move;
policy hot: temp > 60 -> F move;
)";

logic::PolicySet policies(const std::string& text = kPolicies) {
  auto r = logic::parse_policy_text(text, "m.policy");
  if (!r.ok()) ADD_FAILURE() << logic::format(r.diagnostics.front());
  return r.value.value_or(logic::PolicySet{});
}

// kTwoRooms with `numbers` (and `fires`) added to its top level.
std::string world_with(const std::string& extra) {
  std::string text = test::kTwoRooms;
  text.insert(text.find("\"robot\""), extra + ",\n  ");
  return text;
}

const char* kMeasured = R"("numbers": {
    "battery": {"source": "battery", "initial": 80.7, "drain_per_m": 2.0, "drain_per_s": 0.5},
    "dist": {"source": "distance", "to": "DangerousObject", "none": 50},
    "temp": {"source": "temperature", "ambient": 20},
    "reserve": {"source": "constant", "value": 25} },
  "fires": [ {"floor": "ground", "at_m": [1, 3.5], "peak": 420, "falloff_m": 2} ])";

double value(const logic::PolicySet& set, const logic::NumberValues& v, const char* name) {
  return v[static_cast<std::size_t>(*set.find_number(name))].to_double();
}

// kMeasured's world with the robot at rest and no object known yet: what a tick measures.
struct MeasuredWorld {
  logic::PolicySet set = policies();
  test::Rig rig{world_with(kMeasured)};
  Measurements m{set, rig.def};
  FactModel facts{set};
  std::vector<bool> known = std::vector<bool>(rig.world.objects().size(), false);

  logic::NumberValues at(double time_s) {
    return m.measure({rig.world, rig.robot, known, time_s}, facts);
  }
  double value_at(double time_s, const char* name) { return value(set, at(time_s), name); }
  int number(const char* name) const { return *set.find_number(name); }
};

}  // namespace

TEST(Measurements, EachSourceGivesItsValueExactly) {
  MeasuredWorld w;
  ASSERT_TRUE(w.m.check().empty()) << logic::format(w.m.check().front());
  auto v = w.at(3.0);
  // 80.7 - 0.5 * 3 s = 79.2, an int number: rounded down.
  EXPECT_EQ(value(w.set, v, "battery"), 79.0);
  EXPECT_EQ(value(w.set, v, "dist"), 50.0);  // nothing dangerous known yet
  // The fire 2 m away: 20 + 400 * exp(-1) = 167.15..., to the nearest 1/1000.
  EXPECT_EQ(value(w.set, v, "temp"), 167.152);
  EXPECT_EQ(value(w.set, v, "reserve"), 25.0);
  w.known[0] = true;  // Gun, a Weapon (a DangerousObject), 5 m away, radius 0.15 m
  EXPECT_EQ(w.value_at(3.0, "dist"), 4.85);
}

TEST(Measurements, ASetValueIsReadAtTheNextMeasurementAndTheBatteryDrainsFromThere) {
  MeasuredWorld w;
  EXPECT_EQ(w.value_at(3.0, "battery"), 79.0);
  EXPECT_TRUE(w.m.set_value(w.number("battery"), 100));
  EXPECT_TRUE(w.m.set_value(w.number("reserve"), 40));
  auto v = w.at(4.0);
  EXPECT_EQ(value(w.set, v, "battery"), 100.0);  // the set value, not 100 less a drain since t = 3
  EXPECT_EQ(value(w.set, v, "reserve"), 40.0);
  // Two seconds later: 0.5 per second drained from the set value.
  EXPECT_EQ(w.value_at(6.0, "battery"), 99.0);
  // The geometry decides a distance and a temperature: a set would be overwritten.
  EXPECT_FALSE(w.m.set_value(w.number("dist"), 1.0));
  EXPECT_FALSE(w.m.set_value(w.number("temp"), 1.0));
  EXPECT_EQ(w.value_at(6.0, "dist"), 50.0);
}

TEST(Measurements, ValuesAreClippedToTheDeclaredRange) {
  MeasuredWorld w;
  EXPECT_EQ(w.value_at(1000.0, "battery"), 0.0);  // 80.7 - 500 would be far below the range
  ASSERT_TRUE(w.m.set_constant("reserve", 250));
  EXPECT_EQ(w.value_at(0.0, "reserve"), 100.0);
  EXPECT_FALSE(w.m.set_constant("battery", 10));  // measured, not a constant
}

TEST(Measurements, ANumberTheWorldDoesNotMeasureIsAnErrorAtItsDeclaration) {
  auto set = policies();
  test::Rig rig(world_with(R"("numbers": {"battery": {"source": "battery"},
    "dist": {"source": "distance", "to": "DangerousObject", "none": 50},
    "reserve": {"source": "constant", "value": 25} })"));
  auto diags = Measurements(set, rig.def).check();
  ASSERT_EQ(diags.size(), 1u);
  EXPECT_EQ(diags[0].code, codes::kSimNoNumericFacts);
  EXPECT_EQ(diags[0].location.line, 2);
  EXPECT_NE(diags[0].message.find("'temp'"), std::string::npos) << diags[0].message;
}

TEST(Measurements, AWorldThatMeasuresAnUndeclaredNumberSuggestsTheDeclaredOne) {
  auto set = policies();
  std::string text = world_with(kMeasured);
  text.replace(text.find("\"reserve\""), 9, "\"reserv\"");
  test::Rig rig(text);
  auto diags = Measurements(set, rig.def).check();
  ASSERT_EQ(diags.size(), 2u);  // reserv is unknown, so reserve is not measured
  bool suggested = false;
  for (const auto& d : diags) suggested |= d.suggestion == "reserve";
  EXPECT_TRUE(suggested);
}

TEST(Measurements, ADistanceToAnUnknownClassOrInAnotherUnitIsAnError) {
  auto set =
      policies(std::string(kPolicies).replace(std::string(kPolicies).find("\"m\""), 3, "\"cm\""));
  std::string text = world_with(kMeasured);
  text.replace(text.find("\"DangerousObject\""), 17, "\"Dangerous\"");
  test::Rig rig(text);
  auto diags = Measurements(set, rig.def).check();
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_NE(diags[0].message.find("'Dangerous'"), std::string::npos) << diags[0].message;
  EXPECT_NE(diags[1].message.find("metres"), std::string::npos) << diags[1].message;
  EXPECT_GT(diags[0].location.line, 1);
}

TEST(Measurements, AnUnknownSourceIsALocatedError) {
  auto r = load_world_text(world_with(R"("numbers": {"battery": {"source": "fuel"}})"), "w.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].code, codes::kWorldInvalidValue);
  EXPECT_NE(r.diagnostics[0].message.find("'fuel'"), std::string::npos);
  EXPECT_GT(r.diagnostics[0].location.line, 1);
}

TEST(Measurements, AFireOnAnUnknownFloorIsALocatedError) {
  auto r = load_world_text(
      world_with(R"("fires": [{"floor": "groud", "at_m": [1, 1], "peak": 100, "falloff_m": 1}])"),
      "w.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].code, codes::kWorldUnknownName);
  EXPECT_EQ(r.diagnostics[0].suggestion, "ground");
}

namespace {

// The house mission of tests/sim/data with `extra_policies` appended to the house policies (which
// declare `battery: int [0, 100] unit "%"`) and `numbers` as the house world's measurements,
// written where the build puts test files.
std::string house_variant(const std::string& name, const std::string& extra_policies,
                          const nlohmann::json& numbers, const nlohmann::json& operator_events) {
  std::string dir = PDBT_BINARY_DIR "/tests/sim/variants/" + name;
  std::filesystem::create_directories(dir);
  std::string spec = PDBT_SOURCE_DIR "/specs/house_search/";
  std::ifstream policies_in(spec + "policies.policy");
  std::stringstream policies;
  policies << policies_in.rdbuf() << extra_policies;
  std::ofstream(dir + "/policies.policy") << policies.str();
  std::ifstream world_in(spec + "world.json");
  nlohmann::json world = nlohmann::json::parse(world_in);
  world["numbers"] = numbers;
  std::ofstream(dir + "/world.json") << world.dump(2);
  std::ifstream mission_in(PDBT_SOURCE_DIR "/tests/sim/data/house_mission.json");
  nlohmann::json m = nlohmann::json::parse(mission_in);
  m["policies"] = dir + "/policies.policy";
  m["world"] = dir + "/world.json";
  m["tree"] = spec + "tree.xml";
  if (!operator_events.is_null()) m["operator"]["events"] = operator_events;
  std::ofstream(dir + "/mission.json") << m.dump(2);
  return dir + "/mission.json";
}

SimResult run_house(const std::string& path) {
  auto r = load_sim_mission(path);
  if (!r.ok()) {
    ADD_FAILURE() << logic::format(r.diagnostics.front());
    return {};
  }
  SimConfig c = (*r.value)->config(1);
  c.spawn = false;
  return Simulation((*r.value)->model(), c).run();
}

// The first diagnostic whose message contains `text`, or nullptr.
const logic::Diagnostic* find_message(const std::vector<logic::Diagnostic>& diagnostics,
                                      const std::string& text) {
  for (const auto& d : diagnostics) {
    if (d.message.find(text) != std::string::npos) return &d;
  }
  return nullptr;
}

int first_forbidden(const SimResult& r) {
  for (const auto& t : r.ticks) {
    if (t.move_forbidden) return t.tick;
  }
  return 0;
}

}  // namespace

TEST(Measurements, TheBatteryDrainsWithTheDistanceDrivenUntilThePolicyStopsTheRobot) {
  auto path = house_variant(
      "battery", "policy LowBattery at safety: battery < 90 -> F move;\n",
      {{"battery", {{"source", "battery"}, {"initial", 100}, {"drain_per_m", 1.0}}}}, nullptr);
  SimResult r = run_house(path);
  int at = first_forbidden(r);
  ASSERT_GT(at, 1);
  const SimTick& stop = r.ticks[static_cast<std::size_t>(at - 1)];
  const SimTick& before = r.ticks[static_cast<std::size_t>(at - 2)];
  EXPECT_LT(stop.numbers[0].to_double(), 90.0);
  EXPECT_GE(before.numbers[0].to_double(), 90.0);
  EXPECT_LT(r.summary.distance_m, 10.3);  // 10 m drained 10 %; the robot then stops
  EXPECT_GT(r.summary.distance_m, 10.0);
  ASSERT_FALSE(r.trace.ticks.empty());
  EXPECT_TRUE(r.trace.ticks[0].extra.contains("numbers"));
}

TEST(Measurements, TheOperatorRaisesAThresholdAndTheRobotStops) {
  auto path =
      house_variant("reserve",
                    "numbers { reserve: int [0, 100] unit \"%\"; }\n"
                    "policy Reserve at safety: battery < reserve -> F move;\n",
                    {{"battery", {{"source", "battery"}, {"initial", 100}, {"drain_per_s", 0.1}}},
                     {"reserve", {{"source", "constant"}, {"value", 0}}}},
                    {{{"at_s", 20.0}, {"orders", {{"reserve", 100}}}}});
  SimResult r = run_house(path);
  int at = first_forbidden(r);
  ASSERT_GT(at, 0);
  EXPECT_NEAR(r.ticks[static_cast<std::size_t>(at - 1)].time_s, 20.0, 1e-9);
}

TEST(Measurements, TheOperatorCannotSetAMeasuredNumber) {
  auto path = house_variant("set_battery", "policy Low at safety: battery < 20 -> F move;\n",
                            {{"battery", {{"source", "battery"}, {"initial", 100}}}},
                            {{{"at_s", 20.0}, {"orders", {{"battery", 10}}}}});
  auto r = load_sim_mission(path);
  ASSERT_FALSE(r.ok());
  const logic::Diagnostic* d = find_message(r.diagnostics, "sets number 'battery'");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->code, codes::kSimInvalidValue);
  EXPECT_GT(d->location.line, 1);
}

TEST(Measurements, ALeafCannotSetANumberTheGeometryMeasures) {
  auto path = house_variant("set_distance",
                            "numbers { near: int [0, 50] unit \"m\"; }\n"
                            "policy Near at safety: near < 2 -> F move;\n",
                            {{"battery", {{"source", "battery"}, {"initial", 100}}},
                             {"near", {{"source", "distance"}, {"to", "Weapon"}, {"none", 50}}}},
                            nullptr);
  nlohmann::json m = nlohmann::json::parse(std::ifstream(path));
  m["environment"]["near"] = {{"initial", {0, 50}}};
  m["bindings"]["Search"]["sets"] = {{"near", 3}};
  std::ofstream(path) << m.dump(2);
  auto r = load_sim_mission(path);
  ASSERT_FALSE(r.ok());
  const logic::Diagnostic* d = find_message(r.diagnostics, "'Search' sets number 'near'");
  ASSERT_NE(d, nullptr) << logic::format(r.diagnostics.front());
  EXPECT_EQ(d->code, codes::kSimInvalidValue);
  EXPECT_GT(d->location.line, 1);
  EXPECT_NE(d->message.find("by distance"), std::string::npos) << d->message;
}
