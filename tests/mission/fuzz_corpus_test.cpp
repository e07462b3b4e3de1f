// Every seed of the mission fuzz corpus, loaded as the harness loads it (mission.json in a
// private folder beside the house search's policies, tree and world), gives a mission or
// located errors.
#include "../fuzz_corpus.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "pdbt/mission/mission_file.hpp"

namespace pdbt::mission {
namespace {

namespace fs = std::filesystem;
using pdbt::testing::expect_value_or_located_error;
using pdbt::testing::for_each_seed;

TEST(FuzzCorpus, MissionSeedsLoadBesideTheHouseFilesOrGiveLocatedErrors) {
  const fs::path folder = fs::temp_directory_path() / "pdbt-mission-corpus-test";
  fs::remove_all(folder);
  fs::create_directories(folder);
  for (const char* file : {"policies.policy", "tree.xml", "world.json"})
    fs::copy_file(fs::path(PDBT_SOURCE_DIR) / "specs/house_search" / file, folder / file);
  int seeds = for_each_seed("mission", [&](const std::string& name, const std::string& text) {
    std::ofstream(folder / "mission.json", std::ios::binary | std::ios::trunc) << text;
    expect_value_or_located_error(load_sim_mission((folder / "mission.json").string()), name);
  });
  EXPECT_GE(seeds, 2);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace pdbt::mission
