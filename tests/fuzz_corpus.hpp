#pragma once
// The seed corpora of fuzz/corpus/NAME/ in the ordinary test suite (FuzzCorpus.* tests, one per
// harness, in the folder of the layer that owns the format): every seed, and so every input that
// once found a bug, must give a value or a located error, as its harness demands.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::testing {

/// Calls `check(file name, text)` for every seed of fuzz/corpus/`corpus`, in name order; returns
/// how many there were.
inline int for_each_seed(const std::string& corpus,
                         const std::function<void(const std::string&, const std::string&)>& check) {
  const auto dir = std::filesystem::path(PDBT_SOURCE_DIR) / "fuzz/corpus" / corpus;
  std::vector<std::filesystem::path> seeds;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) seeds.push_back(entry.path());
  std::sort(seeds.begin(), seeds.end());
  for (const auto& seed : seeds) {
    std::ifstream in(seed, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    check(seed.filename().string(), text.str());
  }
  return static_cast<int>(seeds.size());
}

/// A value, or an error located at a line of the input.
template <class Result>
void expect_value_or_located_error(const Result& result, const std::string& seed) {
  if (result.ok()) return;
  auto error =
      std::find_if(result.diagnostics.begin(), result.diagnostics.end(),
                   [](const logic::Diagnostic& d) { return d.severity == logic::Severity::Error; });
  ASSERT_NE(error, result.diagnostics.end()) << seed << ": no value and no error";
  EXPECT_GT(error->location.line, 0) << seed << ": " << logic::format(*error);
}

}  // namespace pdbt::testing
