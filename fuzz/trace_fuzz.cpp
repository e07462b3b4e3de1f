// libFuzzer harness for the trace format (docs/trace-format.md): any text gives a trace or
// located diagnostics; a trace that reads must read again after writing, and print as text.
#include <cstddef>
#include <cstdint>

#include "fuzz_fixture.hpp"
#include "pdbt/bt/trace.hpp"
#include "pdbt/bt/trace_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto trace = pdbt::bt::read_trace(pdbt::fuzz::as_text(data, size), "fuzz.json");
  if (!trace.ok()) return 0;
  auto again = pdbt::bt::read_trace(pdbt::bt::to_json(*trace.value).dump(), "fuzz.json");
  if (!again.ok()) __builtin_trap();  // the trace format round-trips
  (void)pdbt::bt::trace_text(*trace.value);
  return 0;
}
