// Counterexample replay (replay.hpp): a model-checker counterexample of the house search,
// pinned in data/, replayed in the house world; diverging and malformed traces.
#include "pdbt/sim/replay.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace pdbt::sim {
namespace {

const std::string kHouse = std::string(PDBT_SOURCE_DIR) + "/specs/house_search/mission.json";
// `pdbt verify specs/house_search/mission.json --trace-out`: report-every-dangerous-object is
// violated in 2 ticks (a large fire at tick 1, gone at tick 2; the fail-safe runs, move becomes
// forbidden and the root fails with the report still owed).
const std::string kCex =
    std::string(PDBT_SOURCE_DIR) + "/tests/sim/data/house_report_dangerous_object_cex.json";

const SimMission& house() {
  static std::unique_ptr<SimMission> mission = [] {
    auto m = load_sim_mission(kHouse);
    if (!m.ok()) ADD_FAILURE() << logic::format(m.diagnostics.front());
    return std::move(*m.value);
  }();
  return *mission;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bt::Trace counterexample() {
  auto t = load_replay_trace(house(), kCex);
  if (!t.ok()) ADD_FAILURE() << logic::format(t.diagnostics.front());
  return std::move(*t.value);
}

// A trace file in the build folder with `edit` applied to the counterexample's JSON.
std::string edited(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(read(kCex));
  edit(j);
  std::string path = std::string(PDBT_BINARY_DIR) + "/replay_" + name + ".json";
  std::ofstream(path) << j.dump(1);
  return path;
}

TEST(Replay, ModelCheckerCounterexampleReproducesInTheHouse) {
  auto r = replay(house(), counterexample());
  ASSERT_TRUE(r.ok()) << logic::format(r.diagnostics.front());
  EXPECT_EQ(r.value->property, "report-every-dangerous-object");
  EXPECT_TRUE(r.value->reproduced);
  EXPECT_EQ(r.value->reproduced_tick, 2);
  EXPECT_TRUE(r.value->followed) << r.value->difference->message;
  EXPECT_EQ(r.value->run.summary.ticks, 2);
  // The fire appeared in front of the robot at tick 1 and was gone at tick 2.
  const auto& objects = r.value->run.objects;
  auto fire = std::find_if(objects.begin(), objects.end(), [](const ObjectState& o) {
    return o.def.ontology_class == "LargeFire";
  });
  ASSERT_NE(fire, objects.end());
  EXPECT_TRUE(fire->removed);
  EXPECT_DOUBLE_EQ(fire->def.appears_at_s, 0.0);
  // The operator answers after 1 s, the model at once: that outcome had to be forced.
  auto forced = std::find_if(r.value->forced.begin(), r.value->forced.end(), [](const auto& e) {
    return e.what == "outcome" && e.subject == "HouseSearch/Entry/FailSafe/AnnounceAbort";
  });
  ASSERT_NE(forced, r.value->forced.end());
  EXPECT_EQ(forced->tick, 1);
  EXPECT_EQ(forced->world, "RUNNING");
  EXPECT_EQ(forced->trace, "SUCCESS");
  ASSERT_TRUE(r.value->divergence.has_value());
  EXPECT_EQ(r.value->divergence->tick, 1);
}

TEST(Replay, FreeReplayIsNotForcedAndReportsWhereTheWorldDeparts) {
  ReplayOptions options;
  options.force = false;
  auto r = replay(house(), counterexample(), options);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.value->forced.empty());
  EXPECT_FALSE(r.value->followed);
  ASSERT_TRUE(r.value->divergence.has_value());
  EXPECT_EQ(r.value->divergence->tick, 1);
  // Unforced, the operator has not answered yet at tick 2: the report is still running, so the
  // tree does not fail there.
  ASSERT_TRUE(r.value->difference.has_value());
  EXPECT_LE(r.value->difference->tick, 2);
  EXPECT_GT(r.value->run.summary.ticks, 2);
}

TEST(Replay, TraceTheRunCannotFollowReportsTheTickOfTheDifference) {
  // Keep the fire at tick 2: move stays obliged, so the fail-safe's move is not gated there,
  // whatever the trace says.
  std::string path = edited("fire_stays", [](nlohmann::json& j) {
    j["ticks"][1]["facts"] = {"Object", "DangerousObject", "LargeFire"};
  });
  auto trace = load_replay_trace(house(), path);
  ASSERT_TRUE(trace.ok()) << logic::format(trace.diagnostics.front());
  auto r = replay(house(), *trace.value);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.value->followed);
  ASSERT_TRUE(r.value->difference.has_value());
  EXPECT_EQ(r.value->difference->tick, 2);
  EXPECT_EQ(r.value->difference->what, "statuses");
}

TEST(Replay, UnknownAtomInTheTraceIsALocatedError) {
  std::string path = edited("unknown_atom", [](nlohmann::json& j) {
    j["ticks"][1]["facts"] = {"Object", "LargFire"};
  });
  auto trace = load_replay_trace(house(), path);
  ASSERT_FALSE(trace.ok());
  const logic::Diagnostic& d = trace.diagnostics.front();
  EXPECT_EQ(d.location.file, path);
  EXPECT_GT(d.location.line, 1);
  EXPECT_NE(d.message.find("'LargFire' is not an atom"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("LargeFire"), std::string::npos) << d.message;
  // The line is the one of the bad name.
  std::istringstream lines(read(path));
  std::string line;
  for (int i = 0; i < d.location.line; ++i) std::getline(lines, line);
  EXPECT_NE(line.find("LargFire"), std::string::npos) << line;
}

TEST(Replay, OracleAnswerOutsideTheBindingIsALocatedError) {
  std::string path = edited("bad_outcome", [](nlohmann::json& j) {
    j["ticks"][0]["extra"]["oracle"][1]["outcome"] = "FAILURE";  // MoveTowardsStartingPoint
  });
  auto trace = load_replay_trace(house(), path);
  ASSERT_FALSE(trace.ok());
  EXPECT_NE(trace.diagnostics.front().message.find("not allowed by the mission's binding"),
            std::string::npos);
  EXPECT_GT(trace.diagnostics.front().location.line, 1);
}

TEST(Replay, TraceOfAnotherTreeAndBrokenJsonAreErrors) {
  std::string other = edited("other_tree", [](nlohmann::json& j) { j["nodes"].erase(3); });
  EXPECT_FALSE(load_replay_trace(house(), other).ok());
  std::string broken = std::string(PDBT_BINARY_DIR) + "/replay_broken.json";
  std::ofstream(broken) << "{ \"format\": \"pdbt-trace\", \"ticks\": [ }";
  auto r = load_replay_trace(house(), broken);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics.front().location.line, 1);
  EXPECT_GT(r.diagnostics.front().location.column, 1);
}

}  // namespace
}  // namespace pdbt::sim
