// Confinement: every file a mission, tree or include names stays inside the mission's folder
// (a bare tree's folder), whatever the working directory, the path's form or a symlink; a
// refusal is located at the name, coded io/outside-folder, and never shows the file's content.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "pdbt/bt/json_form.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/logic/confine.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"

namespace pdbt::bt {
namespace {

namespace fs = std::filesystem;

constexpr char kTree[] =
    "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree></root>";
constexpr char kSecret[] = "s3cret-token and more";

// A folder `outside/` holding a secret file and, beside it, the mission folder `mission/`; the
// test runs inside `mission/` and restores the working directory and the allow list after.
struct Layout {
  fs::path root, mission, secret;
  fs::path previous = fs::current_path();
  Layout() {
    root = fs::temp_directory_path() /
           ("pdbt_confine_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    mission = root / "mission";
    fs::create_directories(mission);
    fs::create_directories(root / "outside");
    secret = root / "outside" / "secret.xml";
    std::ofstream(secret) << kSecret;
    write("t.xml", kTree);
    fs::current_path(mission);
  }
  ~Layout() {
    fs::current_path(previous);
    logic::set_allowed_outside({});
    fs::remove_all(root);
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(mission / name) << text;
  }
};

const logic::Diagnostic* refusal(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) {
    if (d.code == logic::codes::kIoOutsideFolder) return &d;
  }
  return nullptr;
}

std::string all_text(const std::vector<logic::Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += logic::format(d) + "\n";
  return out;
}

std::string include_tree(const std::string& path) {
  return "<root BTCPP_format=\"4\">\n  <include path=\"" + path +
         "\"/>\n  <BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree>\n</root>";
}

TEST(Confinement, RefusesAnIncludeLeavingTheFolderOfABareMissionName) {
  Layout l;
  l.write("t.xml", include_tree("../outside/secret.xml"));
  l.write("mission.json", R"({ "tree": "t.xml" })");
  auto m = load_mission("mission.json");
  ASSERT_FALSE(m.ok());
  const auto* d = refusal(m.diagnostics);
  ASSERT_NE(d, nullptr) << all_text(m.diagnostics);
  EXPECT_EQ(d->location.file, "t.xml");
  EXPECT_EQ(d->location.line, 2);
  EXPECT_NE(d->message.find("--allow-outside"), std::string::npos);
  EXPECT_EQ(all_text(m.diagnostics).find("s3cret"), std::string::npos);
}

TEST(Confinement, RefusesAnIncludeLeavingTheFolderOfABareTreeName) {
  Layout l;
  l.write("t.xml", include_tree("../outside/secret.xml"));
  auto doc = load_tree_file("t.xml");
  ASSERT_FALSE(doc.ok());
  EXPECT_NE(refusal(doc.diagnostics), nullptr) << all_text(doc.diagnostics);
}

TEST(Confinement, RefusesASymlinkPointingOutside) {
  Layout l;
  fs::create_symlink(l.secret, l.mission / "link.xml");
  l.write("t.xml", include_tree("link.xml"));
  auto doc = load_tree_file("./t.xml");
  ASSERT_FALSE(doc.ok());
  EXPECT_NE(refusal(doc.diagnostics), nullptr) << all_text(doc.diagnostics);
  EXPECT_EQ(all_text(doc.diagnostics).find("s3cret"), std::string::npos);
}

TEST(Confinement, RefusesMissionPathsOutsideAtTheirKeyWithoutReadingThem) {
  for (const char* key : {"policies", "tree", "world"}) {
    Layout l;
    std::string tree = std::string(key) == "tree" ? "" : R"("tree": "t.xml", )";
    l.write("mission.json", "{ " + tree + "\n  \"" + key + "\": \"" + l.secret.string() + "\" }");
    auto m = load_mission_file("mission.json");
    ASSERT_FALSE(m.ok()) << key;
    ASSERT_EQ(m.diagnostics.size(), 1u) << all_text(m.diagnostics);
    const auto* d = refusal(m.diagnostics);
    ASSERT_NE(d, nullptr) << all_text(m.diagnostics);
    EXPECT_EQ(d->location.line, 2) << key;
    EXPECT_EQ(d->location.column, 3) << key;
    EXPECT_EQ(all_text(m.diagnostics).find("s3cret"), std::string::npos);
  }
}

TEST(Confinement, RefusesARelativeEscapeFromAnotherWorkingDirectory) {
  Layout l;
  l.write("mission.json", R"({ "tree": "../outside/secret.xml" })");
  fs::current_path(l.root);
  auto m = load_mission_file("mission/mission.json");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(refusal(m.diagnostics), nullptr) << all_text(m.diagnostics);
}

TEST(Confinement, ReadsOutsideAnAllowedFolder) {
  Layout l;
  fs::copy_file(l.mission / "t.xml", l.root / "outside" / "t.xml");
  l.write("mission.json", R"({ "tree": "../outside/t.xml" })");
  logic::set_allowed_outside({(l.root / "outside").string()});
  auto m = load_mission("mission.json");
  EXPECT_TRUE(m.ok()) << all_text(m.diagnostics);
}

TEST(Confinement, KeepsIncludesInsideTheFolderWorking) {
  Layout l;
  fs::create_directories(l.mission / "sub");
  std::ofstream(l.mission / "sub" / "part.xml")
      << "<root BTCPP_format=\"4\"><BehaviorTree "
         "ID=\"Part\"><AlwaysSuccess/></BehaviorTree></root>";
  l.write("t.xml", include_tree("sub/part.xml"));
  l.write("mission.json", R"({ "tree": "t.xml" })");
  auto m = load_mission("mission.json");
  EXPECT_TRUE(m.ok()) << all_text(m.diagnostics);
}

}  // namespace
}  // namespace pdbt::bt
