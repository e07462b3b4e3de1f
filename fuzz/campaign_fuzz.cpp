// libFuzzer harness for campaign JSON (`pdbt sim --merge` reads shards): any text gives a
// campaign or located diagnostics; a campaign that reads must read again after writing, merge
// with itself into an error (every seed twice) or a value, and print as a table.
#include <cstddef>
#include <cstdint>

#include "fuzz_fixture.hpp"
#include "pdbt/sim/campaign.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto campaign = pdbt::sim::read_campaign(pdbt::fuzz::as_text(data, size), "fuzz.json");
  if (!campaign.ok()) return 0;
  auto again =
      pdbt::sim::read_campaign(pdbt::sim::campaign_json(*campaign.value).dump(), "fuzz.json");
  if (!again.ok()) __builtin_trap();  // the campaign format round-trips
  (void)pdbt::sim::merge_campaigns({*campaign.value, *again.value});
  (void)pdbt::sim::campaign_table(*campaign.value);
  return 0;
}
