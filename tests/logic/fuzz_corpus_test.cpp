// Every seed of the policy-parser fuzz corpus parses to a value or to located errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pdbt/logic/parser.hpp"

TEST(FuzzCorpus, PolicyParserSeedsYieldValueOrLocatedErrors) {
  std::filesystem::path dir = std::filesystem::path(PDBT_SOURCE_DIR) / "fuzz/corpus/policy";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    auto result = pdbt::logic::parse_policy_text(text.str(), entry.path().filename().string());
    if (!result.ok()) {
      ASSERT_FALSE(result.diagnostics.empty()) << entry.path();
      EXPECT_GT(result.diagnostics.front().location.line, 0) << entry.path();
    }
    ++files;
  }
  EXPECT_GE(files, 4);
}
