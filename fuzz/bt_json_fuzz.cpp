// libFuzzer harness for the JSON tree form and the mission-file loader (fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "pdbt/bt/json_form.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/tree.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  auto mission = pdbt::bt::load_mission_text(text, "fuzz.json");
  (void)mission;
  auto doc = pdbt::bt::load_json_text(text, "fuzz.json");
  if (!doc.ok()) return 0;
  auto again = pdbt::bt::load_json_text(pdbt::bt::to_json(*doc.value).dump(), "fuzz.json");
  if (!again.ok()) __builtin_trap();  // the JSON form round-trips
  auto tree = pdbt::bt::build_tree(*doc.value);
  (void)tree;
  return 0;
}
