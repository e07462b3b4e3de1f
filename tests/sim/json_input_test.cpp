// sim's JSON readers on malformed input: located, coded errors, never an exception or a
// truncated integer.
#include <gtest/gtest.h>

#include <string>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/sim/campaign.hpp"
#include "pdbt/sim/world_loader.hpp"

namespace pdbt::sim {
namespace {

std::string campaign_with_run(const std::string& run) {
  return "{\"format\": \"pdbt-campaign\", \"properties\": [], \"runs\": [" + run + "]}";
}

TEST(CampaignReader, TicksBeyondAnIntAreARangeErrorNotATruncation) {
  auto r = read_campaign(campaign_with_run("{\"ending\": \"success\", \"ticks\": 1099511627776}"),
                         "c.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].code, logic::codes::kJsonNumberRange);
}

TEST(CampaignReader, NumberOverflowIsALocatedRangeError) {
  auto r = read_campaign(campaign_with_run("{\"time_s\": 1e400}"), "c.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].code, logic::codes::kJsonNumberRange);
  EXPECT_EQ(r.diagnostics[0].location.line, 1);
}

TEST(WorldLoader, NestingBeyondTheLimitIsALocatedError) {
  auto r = load_world_text("{\"floors\": " + std::string(1000, '[') + std::string(1000, ']') + "}",
                           "w.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].code, logic::codes::kJsonTooDeep);
}

}  // namespace
}  // namespace pdbt::sim
