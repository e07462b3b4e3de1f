// The conformance checker on scripted runs (bt/ run_mission) and simulated runs (sim/), against
// the right mission and against missions whose bindings are deliberately wrong.
#include "pdbt/mc/conformance.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pdbt/bt/run_script.hpp"
#include "pdbt/sim/sim_mission.hpp"

namespace pdbt::mc {
namespace {

const std::string kHouse = std::string(PDBT_SOURCE_DIR) + "/specs/house_search/";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bt::LoadedMission load(const std::string& path) {
  auto m = bt::load_mission(path);
  if (!m.ok()) ADD_FAILURE() << logic::format(m.diagnostics.front());
  return std::move(*m.value);
}

// The house mission with `edit` applied to its JSON (paths made absolute), written next to the
// build so that it loads like any mission.
bt::LoadedMission house_variant(const std::string& name,
                                const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(read(kHouse + "mission.json"));
  for (const char* key : {"policies", "tree", "world"}) j[key] = kHouse + j[key].get<std::string>();
  edit(j);
  std::string path = std::string(PDBT_BINARY_DIR) + "/conformance_" + name + ".json";
  std::ofstream(path) << j.dump(1);
  return load(path);
}

bt::Trace scripted(const bt::LoadedMission& mission, const std::string& script) {
  auto s = bt::load_run_script_file(kHouse + "scripts/" + script, mission);
  if (!s.ok()) ADD_FAILURE() << logic::format(s.diagnostics.front());
  return bt::run_mission(mission, **s.value);
}

const ConformanceDeviation* find(const ConformanceResult& r, const std::string& field) {
  for (const auto& d : r.deviations) {
    if (d.field == field) return &d;
  }
  return nullptr;
}

TEST(Conformance, ScriptedRunsOfTheMissionConform) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  for (const char* script : {"boobytrap.json", "front_door.json"}) {
    bt::Trace run = scripted(house, script);
    ConformanceResult r = check_conformance(house, run);
    EXPECT_TRUE(r.conforms()) << script << ": " << describe(r.deviations.front());
    EXPECT_EQ(r.ticks_checked, static_cast<int>(run.ticks.size()));
    EXPECT_FALSE(r.stopped);
  }
}

TEST(Conformance, OutcomeOutsideTheBindingIsReportedAtItsTick) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  bt::Trace run = scripted(house, "boobytrap.json");  // MoveTowardsFrontDoor RUNNING at tick 1
  bt::LoadedMission wrong = house_variant("no_running_move", [](nlohmann::json& j) {
    j["bindings"]["MoveTowardsLocation"]["outcomes"] = {"SUCCESS", "FAILURE"};
  });
  ConformanceResult r = check_conformance(wrong, run);
  ASSERT_FALSE(r.conforms());
  const ConformanceDeviation& d = r.deviations.front();
  EXPECT_EQ(d.field, "outcome");
  EXPECT_EQ(d.tick, 1);
  EXPECT_NE(d.node.find("MoveTowardsFrontDoor"), std::string::npos) << d.node;
  EXPECT_EQ(d.actual, "RUNNING");
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.ticks_checked, 1);
}

TEST(Conformance, MissingEffectIsReportedWhereTheLeafSucceeds) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  bt::Trace run = scripted(house, "boobytrap.json");  // reaches the front door at tick 2
  bt::LoadedMission wrong = house_variant("no_location_effect", [](nlohmann::json& j) {
    j["bindings"]["MoveTowardsLocation"].erase("effects");
  });
  ConformanceResult r = check_conformance(wrong, run);
  ASSERT_FALSE(r.conforms());
  const ConformanceDeviation& d = r.deviations.front();
  EXPECT_EQ(d.field, "variables") << describe(d);
  EXPECT_EQ(d.tick, 2);
  EXPECT_EQ(d.expected, "[location=StartPoint]");
  EXPECT_EQ(d.actual, "[location=FrontDoor]");
}

TEST(Conformance, FactsAgainstTheirDynamicsAreReportedAndCheckingGoesOn) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  bt::Trace run = scripted(house, "boobytrap.json");
  run.ticks[2].facts.push_back("Stairs");   // dynamics never
  run.ticks[3].orders.push_back("Weapon");  // a fact listed as an order, and not closed under
                                            // Weapon -> DangerousObject
  ConformanceResult r = check_conformance(house, run);
  std::string all;
  for (const auto& d : r.deviations) all += describe(d) + "\n";
  ASSERT_EQ(r.deviations.size(), 3u) << all;
  EXPECT_EQ(r.deviations[0].field, "dynamics");
  EXPECT_EQ(r.deviations[0].tick, 3);
  EXPECT_EQ(r.deviations[1].field, "orders");
  EXPECT_EQ(r.deviations[1].tick, 4);
  EXPECT_EQ(r.deviations[2].field, "situation");
  EXPECT_EQ(r.deviations[2].tick, 4);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(r.ticks_checked, static_cast<int>(run.ticks.size()));
}

TEST(Conformance, StatusesThatAreNotTheEvaluatorsAreReported) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  bt::Trace run = scripted(house, "boobytrap.json");
  for (auto& [action, status] : run.ticks[0].statuses) {
    if (action == "move") status = "forbidden";
  }
  ConformanceResult r = check_conformance(house, run);
  ASSERT_NE(find(r, "statuses"), nullptr);
  EXPECT_EQ(find(r, "statuses")->tick, 1);
}

TEST(Conformance, ARunGoingOnAfterTheRootEndedIsReported) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  bt::Trace run = scripted(house, "boobytrap.json");
  ASSERT_TRUE(bt::is_completed(run.ticks.back().root));
  run.ticks.push_back(run.ticks.back());
  run.ticks.back().tick += 1;
  ConformanceResult r = check_conformance(house, run);
  ASSERT_NE(find(r, "length"), nullptr);
  EXPECT_EQ(find(r, "length")->tick, static_cast<int>(run.ticks.size()) - 1);
}

TEST(Conformance, AnotherTreesRunIsRejectedByItsNodeTable) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  bt::Trace run = scripted(house, "boobytrap.json");
  run.nodes[5].path = "Elsewhere/Node";
  ConformanceResult r = check_conformance(house, run);
  ASSERT_EQ(r.deviations.size(), 1u);
  EXPECT_EQ(r.deviations[0].field, "node-table");
  EXPECT_EQ(r.ticks_checked, 0);
}

// The run's ticks with `battery` measured at `value` (as the simulation records it).
void measure_battery(bt::Trace& run, const nlohmann::json& value) {
  for (auto& t : run.ticks) t.extra["numbers"]["battery"] = value;
}

std::vector<std::string> fields(const ConformanceResult& r) {
  std::vector<std::string> out;
  for (const auto& d : r.deviations) out.push_back(std::to_string(d.tick) + " " + d.field);
  return out;
}

TEST(Conformance, MeasuredNumbersInTheModelsRegionsConform) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  bt::Trace run = scripted(house, "boobytrap.json");
  measure_battery(run, 80);
  ConformanceResult r = check_conformance(house, run);
  EXPECT_TRUE(r.conforms()) << describe(r.deviations.front());
  EXPECT_EQ(r.ticks_checked, static_cast<int>(run.ticks.size()));
}

TEST(Conformance, AValueTheModelNeverTakesIsReportedAndCheckingGoesOn) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  bt::Trace run = scripted(house, "boobytrap.json");
  ASSERT_GE(run.ticks.size(), 5u);
  measure_battery(run, 80);
  run.ticks[0].extra["numbers"]["battery"] = 120;     // above the range [0, 100]
  run.ticks[1].extra["numbers"]["battery"] = 50.5;    // battery is an int
  run.ticks[2].extra["numbers"]["battery"] = "full";  // not a number
  run.ticks[3].extra["numbers"]["battery"] = 1e300;   // beyond exact arithmetic
  run.ticks[4].extra["numbers"].erase("battery");     // numbers without the battery
  ConformanceResult r = check_conformance(house, run);
  EXPECT_EQ(fields(r), (std::vector<std::string>{"1 numbers", "2 numbers", "3 numbers", "4 numbers",
                                                 "5 numbers"}));
  EXPECT_NE(r.deviations[0].message.find("outside its declared range int [0, 100]"),
            std::string::npos)
      << r.deviations[0].message;
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(r.ticks_checked, static_cast<int>(run.ticks.size()));
}

TEST(Conformance, MeasuredValuesDecideTheComparisonAtomsTheTickLists) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  bt::Trace run = scripted(house, "boobytrap.json");
  measure_battery(run, 80);
  run.ticks[1].facts.push_back("battery < 25");  // listed, but 80 makes it false
  ConformanceResult r = check_conformance(house, run);
  // The model reads the value: its tree does not see a low battery, as the run's did not.
  ASSERT_EQ(fields(r), (std::vector<std::string>{"2 numbers"})) << describe(r.deviations.front());
  EXPECT_EQ(r.deviations[0].expected, "battery < 25 false");
  EXPECT_EQ(r.deviations[0].actual, "battery < 25 true");
  EXPECT_FALSE(r.stopped);
}

TEST(Conformance, ComparisonAtomsOfNoValueAreReported) {
  bt::LoadedMission house = load(kHouse + "mission.json");
  bt::Trace run = scripted(house, "boobytrap.json");
  // A second threshold: `battery < 10` without `battery < 25` holds for no value.
  std::string policies = read(kHouse + "policies.policy") +
                         "policy CriticalBattery at safety: battery < 10 -> O communicate;\n";
  std::string path = std::string(PDBT_BINARY_DIR) + "/conformance_two_thresholds.policy";
  std::ofstream(path) << policies;
  bt::LoadedMission two =
      house_variant("two_thresholds", [&](nlohmann::json& j) { j["policies"] = path; });
  run.ticks[1].facts.push_back("battery < 10");
  ConformanceResult r = check_conformance(two, run);
  ASSERT_NE(find(r, "regions"), nullptr) << (r.conforms() ? "" : describe(r.deviations.front()));
  EXPECT_EQ(find(r, "regions")->tick, 2);
  EXPECT_EQ(find(r, "regions")->actual, "[battery < 10]");
  measure_battery(run, 5);  // a value gives both atoms their truth: in a region again
  run.ticks[1].facts.push_back("battery < 25");
  EXPECT_EQ(find(check_conformance(two, run), "regions"), nullptr);
}

// The house search with its battery held: from `initial`, dropping by `decreasing` per tick,
// and set to 100 by every SUCCESS of Search (a recharge, for the test).
bt::LoadedMission held_battery(const std::string& name, const nlohmann::json& decreasing,
                               const nlohmann::json& initial) {
  return house_variant(name, [&](nlohmann::json& j) {
    j["environment"]["battery"] = {{"decreasing", decreasing}, {"initial", initial}};
    j["bindings"]["Search"]["sets"] = {{"battery", 100}};
  });
}

// The first tick of `run` where a node with `id` returned SUCCESS (0: none).
int first_success(const bt::LoadedMission& m, const bt::Trace& run, const std::string& id) {
  for (const auto& t : run.ticks) {
    for (const auto& r : t.nodes) {
      if (r.status == bt::Status::Success && m.tree.nodes[static_cast<std::size_t>(r.id)].id == id)
        return t.tick;
    }
  }
  return 0;
}

TEST(Conformance, HeldNumbersAreCheckedAgainstTheirDynamics) {
  bt::LoadedMission m = held_battery("held_drops", {0, 1}, {80, 90});
  bt::Trace run = scripted(m, "boobytrap.json");
  ASSERT_GE(run.ticks.size(), 4u);
  ASSERT_EQ(first_success(m, run, "Search"), 0);  // no recharge in this run
  measure_battery(run, 84);                       // from tick 3 on: a drop of 1 after 85 is allowed
  run.ticks[0].extra["numbers"]["battery"] = 85;
  run.ticks[1].extra["numbers"]["battery"] = 85;
  ConformanceResult ok = check_conformance(m, run);
  EXPECT_TRUE(ok.conforms()) << describe(ok.deviations.front());
  run.ticks[0].extra["numbers"]["battery"] = 95;  // outside `initial`
  run.ticks[3].extra["numbers"]["battery"] = 82;  // a drop of 2 after 84
  run.ticks[4].extra["numbers"]["battery"] = 82;
  for (std::size_t t = 5; t < run.ticks.size(); ++t) run.ticks[t].extra["numbers"]["battery"] = 81;
  ConformanceResult r = check_conformance(m, run);
  ASSERT_EQ(fields(r), (std::vector<std::string>{"1 numbers", "2 numbers", "4 numbers"}));
  EXPECT_EQ(r.deviations[0].expected, "battery in 80..90");
  EXPECT_EQ(r.deviations[0].actual, "battery = 95");
  // Tick 2's 85 rises from the run's 95: told once, then the run's values are taken.
  EXPECT_EQ(r.deviations[1].expected, "battery in 94..95");
  EXPECT_NE(r.deviations[2].message.find("after 84 its dynamics give 83..84"), std::string::npos)
      << r.deviations[2].message;
  EXPECT_FALSE(r.stopped);
}

// The simulation drains the house's battery by at most 1 % per tick and sets it at a leaf's
// SUCCESS as the model does: its runs conform to the model with the battery held.
TEST(Conformance, SimulatedRunsWithAHeldBatteryConform) {
  bt::LoadedMission m = held_battery("held_sim", {0, 1}, {100, 100});
  std::string path = std::string(PDBT_BINARY_DIR) + "/conformance_held_sim.json";
  auto mission = sim::load_sim_mission(path);
  ASSERT_TRUE(mission.ok()) << logic::format(mission.diagnostics.front());
  sim::Simulation simulation((*mission.value)->model(), (*mission.value)->config(42));
  sim::SimResult run = simulation.run();
  const int recharge = first_success(m, run.trace, "Search");
  ASSERT_GT(recharge, 1);
  ASSERT_LT(recharge, static_cast<int>(run.trace.ticks.size()));
  const auto& next = run.trace.ticks[static_cast<std::size_t>(recharge)].extra["numbers"];
  EXPECT_EQ(next["battery"], 100);
  EXPECT_LT(run.trace.ticks[static_cast<std::size_t>(recharge - 1)].extra["numbers"]["battery"],
            100);
  ConformanceResult r = check_conformance((*mission.value)->loaded, run.trace);
  EXPECT_TRUE(r.conforms()) << describe(r.deviations.front());
  // A battery the model keeps constant does not describe the drain.
  bt::LoadedMission constant = held_battery("held_constant", {0, 0}, {100, 100});
  ConformanceResult c = check_conformance(constant, run.trace);
  ASSERT_NE(find(c, "numbers"), nullptr);
  EXPECT_NE(find(c, "numbers")->message.find("its dynamics give 100"), std::string::npos)
      << find(c, "numbers")->message;
}

// The simulation's own runs of the house search are steps of its model (the bindings and the
// environment dynamics describe what the physics world does).
TEST(Conformance, SimulatedHouseSearchRunsConform) {
  auto mission = sim::load_sim_mission(kHouse + "mission.json");
  ASSERT_TRUE(mission.ok()) << logic::format(mission.diagnostics.front());
  // Seed 2: the battery runs low on the upper floor and the robot returns home.
  for (std::uint64_t seed : {42u, 2u}) {
    sim::Simulation simulation((*mission.value)->model(), (*mission.value)->config(seed));
    sim::SimResult run = simulation.run();
    ConformanceResult r = check_conformance((*mission.value)->loaded, run.trace);
    EXPECT_TRUE(r.conforms()) << "seed " << seed << ": " << describe(r.deviations.front());
    EXPECT_EQ(r.ticks_checked, run.summary.ticks);
  }
}

}  // namespace
}  // namespace pdbt::mc
