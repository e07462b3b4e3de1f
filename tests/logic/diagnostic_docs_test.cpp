// docs/diagnostics.md lists exactly the diagnostic codes the sources define: every
// `*diagnostic_codes.hpp` under the source tree, whichever layer adds one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::set<std::string> matches(const std::string& text, const std::regex& pattern) {
  std::set<std::string> out;
  for (std::sregex_iterator it(text.begin(), text.end(), pattern), end; it != end; ++it)
    out.insert((*it)[1].str());
  return out;
}

// Build trees and the git directory hold no sources of ours.
bool skipped(const fs::path& dir) {
  std::string name = dir.filename().string();
  return name.starts_with("build") || name.starts_with(".");
}

std::set<std::string> codes_in_headers(const fs::path& root, int& headers) {
  static const std::regex kDefinition(R"(=\s*"([a-z0-9-]+/[a-z0-9-]+)\")");
  std::set<std::string> out;
  fs::recursive_directory_iterator it(root), end;
  for (; it != end; ++it) {
    if (it->is_directory() && skipped(it->path())) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || !it->path().filename().string().ends_with("diagnostic_codes.hpp"))
      continue;
    ++headers;
    auto found = matches(read_all(it->path()), kDefinition);
    out.insert(found.begin(), found.end());
  }
  return out;
}

}  // namespace

TEST(DiagnosticDocs, TableListsExactlyTheCodesTheHeadersDefine) {
  int headers = 0;
  std::set<std::string> defined = codes_in_headers(PDBT_SOURCE_DIR, headers);
  EXPECT_GE(headers, 3);  // logic, bt, sim
  std::string doc = read_all(fs::path(PDBT_SOURCE_DIR) / "docs" / "diagnostics.md");
  std::set<std::string> documented =
      matches(doc, std::regex(R"(\n\|\s*`([a-z0-9-]+/[a-z0-9-]+)`\s*\|)"));
  for (const auto& code : defined)
    EXPECT_TRUE(documented.count(code)) << code << " is undocumented";
  for (const auto& code : documented) EXPECT_TRUE(defined.count(code)) << code << " is not defined";
}
