// libFuzzer harness for the mission file, loaded as `pdbt sim` and `pdbt mission` load it: the
// mission layer reads the file, each layer its sections, then the policies, tree and world it
// names. The loader reads files, so each input is written to mission.json in a private folder
// that also holds the house search's policies.policy, tree.xml and world.json; any input gives
// a mission or located diagnostics, never a crash, a hang or a sanitizer report.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_fixture.hpp"
#include "pdbt/mission/mission_file.hpp"

namespace {

std::filesystem::path make_mission_folder() {
  std::string name = (std::filesystem::temp_directory_path() / "pdbt-mission-fuzz-XXXXXX").string();
  if (!mkdtemp(name.data())) __builtin_trap();
  for (const char* file : {"policies.policy", "tree.xml", "world.json"})
    std::filesystem::copy_file(pdbt::fuzz::source_path(std::string("specs/house_search/") + file),
                               std::filesystem::path(name) / file);
  return name;
}

const std::filesystem::path& mission_folder() {
  static const std::filesystem::path folder = make_mission_folder();
  static const bool cleaned_at_exit = std::atexit([] {
                                        std::error_code ignored;
                                        std::filesystem::remove_all(mission_folder(), ignored);
                                      }) == 0;
  (void)cleaned_at_exit;
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = mission_folder() / "mission.json";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) __builtin_trap();
  }
  auto mission = pdbt::mission::load_sim_mission(path.string());
  (void)mission;
  return 0;
}
