// The mission layer's replay and conformance functions that `pdbt sim` and `pdbt mission` call
// (pdbt/mission/sim_replay.hpp, sim_conformance.hpp): replay outcomes and campaign checks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pdbt/mission/sim_conformance.hpp"
#include "pdbt/mission/sim_replay.hpp"

namespace pdbt::mission {
namespace {

const std::string kHouse = std::string(PDBT_SOURCE_DIR) + "/specs/house_search/";

std::unique_ptr<sim::SimMission> load(const std::string& path) {
  auto r = sim::load_sim_mission(path);
  if (!r.ok()) ADD_FAILURE() << logic::format(r.diagnostics.front());
  return r.ok() ? std::move(*r.value) : nullptr;
}

// The house mission limited to its first 20 s, so that a campaign takes milliseconds.
std::unique_ptr<sim::SimMission> short_house() {
  std::ifstream in(kHouse + "mission.json");
  nlohmann::json m = nlohmann::json::parse(in);
  for (const char* key : {"policies", "tree", "world"}) m[key] = kHouse + m[key].get<std::string>();
  m["simulation"]["time_limit_s"] = 20;
  std::string path = std::string(PDBT_BINARY_DIR) + "/conformance_short_house.json";
  std::ofstream(path) << m.dump();
  return load(path);
}

TEST(ReplayOutcome, ReproducedIsViolatedAndAnUnfollowedFreeReplayIsUnknown) {
  auto house = load(kHouse + "mission.json");
  ASSERT_TRUE(house);
  auto trace =
      sim::load_replay_trace(*house, std::string(PDBT_SOURCE_DIR) +
                                         "/tests/sim/data/house_report_dangerous_object_cex.json");
  ASSERT_TRUE(trace.ok());
  auto forced = sim::replay(*house, *trace.value);
  ASSERT_TRUE(forced.ok());
  EXPECT_EQ(replay_outcome(*forced.value), Outcome::Violated);
  EXPECT_EQ(replay_json(*forced.value)["reproduced"], true);
  sim::ReplayOptions options;
  options.force = false;
  auto free = sim::replay(*house, *trace.value, options);
  ASSERT_TRUE(free.ok());
  EXPECT_EQ(replay_outcome(*free.value), Outcome::Unknown);
  sim::ReplayResult held;  // followed the trace, the property held
  held.followed = true;
  EXPECT_EQ(replay_outcome(held), Outcome::Holds);
}

TEST(CheckedCampaign, HouseSearchRunsConformInTheSamePass) {
  auto house = short_house();
  ASSERT_TRUE(house);
  sim::CampaignOptions options;
  options.first_seed = 3;
  options.runs = 3;
  options.jobs = 2;
  CheckedCampaign checked = run_checked_campaign(*house, "short", options);
  ASSERT_EQ(checked.campaign.runs.size(), 3u);
  EXPECT_EQ(checked.conformance.runs, 3);
  EXPECT_EQ(checked.conformance.conforming, 3) << conformance_text(checked.conformance);
  CampaignConformance again = check_campaign_conformance(*house, checked.campaign, 2);
  EXPECT_EQ(again.runs, 3);
  EXPECT_TRUE(again.conforms());
  nlohmann::json j = conformance_json(again);
  EXPECT_EQ(j["runs"], 3);
  EXPECT_TRUE(j["deviating"].empty());
}

}  // namespace
}  // namespace pdbt::mission
