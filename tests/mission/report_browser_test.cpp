// Opens the report in a real headless browser (Debian's chromium): the main sections are in the
// rendered DOM and a screenshot is taken. Skipped, saying so, where chromium is absent.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pdbt/mission/report_html.hpp"
#include "sample_report.hpp"

namespace fs = std::filesystem;

namespace {
std::string chromium() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(candidate)) return candidate;
  }
  return {};
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(ReportBrowser, HeadlessChromiumRendersSectionsAndScreenshot) {
  std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "chromium is not installed; report not opened in a browser";
  fs::path dir = fs::path(PDBT_BINARY_DIR) / "report-browser-test";
  fs::create_directories(dir);
  fs::path page = dir / "report.html";
  std::ofstream(page) << pdbt::mission::render_report_html(sample_report());
  fs::remove(dir / "shot.png");
  // Flags: no sandbox as root, no background networking (the machine has no network).
  std::string flags =
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --user-data-dir=" +
      (dir / "profile").string();
  std::string dom_cmd = "timeout 60 " + browser + flags + " --dump-dom file://" + page.string() +
                        " > " + (dir / "dom.html").string() + " 2>/dev/null";
  ASSERT_EQ(std::system(dom_cmd.c_str()), 0) << dom_cmd;
  std::string dom = read(dir / "dom.html");
  for (const char* id :
       {"summary", "policies", "ontology", "tree", "properties", "simulation", "log"}) {
    EXPECT_NE(dom.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  }
  std::string shot_cmd = "timeout 60 " + browser + flags +
                         " --window-size=1280,2000 --screenshot=" + (dir / "shot.png").string() +
                         " file://" + page.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(shot_cmd.c_str()), 0) << shot_cmd;
  ASSERT_TRUE(fs::exists(dir / "shot.png"));
  EXPECT_GT(fs::file_size(dir / "shot.png"), 10000u);  // a blank page would be tiny
}
