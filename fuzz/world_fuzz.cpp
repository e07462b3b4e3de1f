// libFuzzer harness for the world format (docs/world-format.md): any JSON text gives a world or
// located diagnostics, never a crash, a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>

#include "fuzz_fixture.hpp"
#include "pdbt/sim/world_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto world = pdbt::sim::load_world_text(pdbt::fuzz::as_text(data, size), "fuzz.json");
  if (world.ok()) (void)pdbt::sim::place_names(*world.value);
  return 0;
}
