// libFuzzer harness for run scripts (`pdbt run --script`): any text, checked against the house
// search mission, gives a script or located diagnostics. Scripts are not run: max_ticks may
// legitimately ask for ten million ticks.
#include <cstddef>
#include <cstdint>

#include "fuzz_fixture.hpp"
#include "pdbt/bt/run_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto script = pdbt::bt::load_run_script(pdbt::fuzz::as_text(data, size), "fuzz.json",
                                          pdbt::fuzz::house_mission());
  (void)script;
  return 0;
}
