#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pdbt/sim/campaign.hpp"

using namespace pdbt;
using namespace pdbt::sim;

namespace {
// The house mission limited to its first 20 s, so that a campaign takes milliseconds.
std::unique_ptr<SimMission> short_house() {
  std::ifstream in(PDBT_SOURCE_DIR "/tests/sim/data/house_mission.json");
  nlohmann::json m = nlohmann::json::parse(in);
  for (const char* key : {"policies", "tree", "world"}) {
    m[key] = std::string(PDBT_SOURCE_DIR "/specs/house_search/") +
             std::filesystem::path(m[key].get<std::string>()).filename().string();
  }
  m["simulation"]["time_limit_s"] = 20;
  std::string dir = PDBT_BINARY_DIR "/tests/sim/variants";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/campaign.json") << m.dump();
  auto r = load_sim_mission(dir + "/campaign.json");
  if (!r.ok()) ADD_FAILURE() << logic::format(r.diagnostics.front());
  return r.ok() ? std::move(*r.value) : nullptr;
}
}  // namespace

TEST(Campaign, JobsDoNotChangeTheResults) {
  auto m = short_house();
  ASSERT_TRUE(m);
  CampaignOptions one{5, 6, 1, 0, 1, {}, {}, 0};
  CampaignOptions two = one;
  two.jobs = 2;
  EXPECT_EQ(campaign_json(run_campaign(*m, "h", one)).dump(),
            campaign_json(run_campaign(*m, "h", two)).dump());
}

TEST(Campaign, ShardsMergeIntoTheWholeCampaign) {
  auto m = short_house();
  ASSERT_TRUE(m);
  CampaignOptions all{1, 5, 2, 0, 1, {}, {}, 0};
  CampaignOptions first = all, second = all;
  first.shard_count = second.shard_count = 2;
  second.shard = 1;
  auto a = run_campaign(*m, "h", first), b = run_campaign(*m, "h", second);
  EXPECT_EQ(a.runs.size(), 3u);
  EXPECT_EQ(b.runs.size(), 2u);
  // Through JSON, as shards travel between machines.
  auto ra = read_campaign(campaign_json(a).dump(), "a.json");
  auto rb = read_campaign(campaign_json(b).dump(), "b.json");
  ASSERT_TRUE(ra.ok() && rb.ok());
  auto merged = merge_campaigns({*ra.value, *rb.value});
  ASSERT_TRUE(merged.ok());
  EXPECT_EQ(campaign_json(*merged.value).dump(), campaign_json(run_campaign(*m, "h", all)).dump());
  EXPECT_FALSE(merge_campaigns({*ra.value, *ra.value}).ok());  // a seed twice
}

TEST(Campaign, RunSeedReproducesTheCampaignRun) {
  auto m = short_house();
  ASSERT_TRUE(m);
  auto c = run_campaign(*m, "h", CampaignOptions{10, 3, 1, 0, 1, {}, {}, 0});
  Simulation sim(m->model(), m->config(12));
  RunSummary alone = summarize(sim.run(), 12);
  EXPECT_EQ(c.runs[2].seed, 12u);
  EXPECT_EQ(c.runs[2].ticks, alone.ticks);
  EXPECT_EQ(c.runs[2].distance_m, alone.distance_m);
  EXPECT_EQ(c.runs[2].violated, alone.violated);
}

TEST(Campaign, MalformedShardIsALocatedError) {
  auto r = read_campaign(
      "{\"format\": \"pdbt-campaign\", \"properties\": [], \"runs\": [ {\"seed\": -1} ]}",
      "c.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].location.line, 1);
  EXPECT_GT(r.diagnostics[0].location.column, 1);
}
