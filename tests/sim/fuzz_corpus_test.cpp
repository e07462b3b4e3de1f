// Every seed of the sim layer's fuzz corpora (worlds, campaign shards) gives a value or located
// errors; a campaign that reads reads again after writing, as its harness demands.
#include "../fuzz_corpus.hpp"

#include <gtest/gtest.h>

#include <string>

#include "pdbt/sim/campaign.hpp"
#include "pdbt/sim/world_loader.hpp"

namespace pdbt::sim {
namespace {

using pdbt::testing::expect_value_or_located_error;
using pdbt::testing::for_each_seed;

TEST(FuzzCorpus, WorldSeedsLoadOrGiveLocatedErrors) {
  int seeds = for_each_seed("world", [](const std::string& name, const std::string& text) {
    expect_value_or_located_error(load_world_text(text, name), name);
  });
  EXPECT_GE(seeds, 1);
}

TEST(FuzzCorpus, CampaignSeedsReadAndReadAgainAfterWriting) {
  int seeds = for_each_seed("campaign", [](const std::string& name, const std::string& text) {
    auto campaign = read_campaign(text, name);
    expect_value_or_located_error(campaign, name);
    if (!campaign.ok()) return;
    EXPECT_TRUE(read_campaign(campaign_json(*campaign.value).dump(), name).ok()) << name;
    EXPECT_FALSE(campaign_table(*campaign.value).empty()) << name;
  });
  EXPECT_GE(seeds, 2);
}

}  // namespace
}  // namespace pdbt::sim
