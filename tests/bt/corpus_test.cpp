// Every file of ../shared/corpus loads, or is rejected with a located diagnostic; loadable
// files survive XML -> JSON -> XML. Skipped, saying so, when the corpus folder is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "pdbt/bt/json_form.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/bt/xml.hpp"

namespace pdbt::bt {
namespace {

namespace fs = std::filesystem;

// Expected outcome per corpus file: "" loads and builds; otherwise "LINE:COL: message start" of
// the first error.
const std::map<std::string, std::string> kExpected = {
    {"nav2/application_example.xml", "22:13: unknown node 'inverter'"},
    {"nav2/nav2_tree_nodes.xml",
     "1:1: no <BehaviorTree> in the file (it only declares node models)"},
    {"groot/show_all.xml", "14:21: 'BlackboardCheckString' port return_on_mismatch must be"},
    {"btcpp/test_files/subtree_test.xml", "8:13: 'CheckStatus' names a BehaviorTree, not a node"},
    {"btcpp/test_files/log_test.xml",
     "1:1: the document defines 2 BehaviorTrees and no main_tree_to_execute"},
    {"btcpp/extracted_from_examples/t06_subtree_port_remapping.xml",
     "1:1: the document defines 2 BehaviorTrees and no main_tree_to_execute"},
    {"cabot/cabot_navigate.xml", "29:3: <include ros_pkg=...> needs ROS"},
    {"cabot/navigate_for_elevator.xml", "31:5: unknown node 'RestoreConfig'"},
    {"moveit_pro/request_teleoperation.xml", "80:21: unknown node 'ForEach'"},
    {"plansys2/plansys2_action_bt.xml", "1:1: expected <root> as the top element"},
    {"py_trees_parser/test1.xml", "3:1: expected <root> as the top element"},
    {"py_trees_parser/test6.xml", "3:1: expected <root> as the top element"},
    {"py_trees_parser/test_idioms.xml", "1:1: expected <root> as the top element"},
};

std::vector<std::string> corpus_files() {
  std::vector<std::string> files;
  std::ifstream manifest(std::string(PDBT_CORPUS_DIR) + "/MANIFEST.psv");
  std::string line;
  while (std::getline(manifest, line)) {
    if (!line.empty()) files.push_back(line.substr(0, line.find('|')));
  }
  return files;
}

std::string first_error(const std::vector<logic::Diagnostic>& diags) {
  for (const auto& d : diags) {
    if (d.severity == logic::Severity::Error)
      return std::to_string(d.location.line) + ":" + std::to_string(d.location.column) + ": " +
             d.message;
  }
  return "";
}

std::string normalized(const Document& doc) {
  Document copy = doc;
  copy.file = "x";
  for (auto& t : copy.trees) t.origin = t.origin == doc.file ? "x" : t.origin;
  for (auto& m : copy.models) m.location.file = m.location.file == doc.file ? "x" : m.location.file;
  return to_json(copy).dump();
}

TEST(Corpus, EveryFileLoadsOrIsRejectedWithALocatedDiagnostic) {
  if (!fs::exists(PDBT_CORPUS_DIR)) GTEST_SKIP() << "no corpus at " << PDBT_CORPUS_DIR;
  auto files = corpus_files();
  ASSERT_GE(files.size(), 39u);
  int loaded = 0;
  for (const auto& name : files) {
    SCOPED_TRACE(name);
    auto doc = load_xml_file(std::string(PDBT_CORPUS_DIR) + "/" + name);
    std::string error = first_error(doc.diagnostics);
    if (doc.ok()) {
      auto tree = build_tree(*doc.value);
      error = first_error(tree.diagnostics);
      loaded += tree.ok();
    }
    auto it = kExpected.find(name);
    if (it == kExpected.end()) {
      EXPECT_EQ(error, "") << "expected to load";
    } else {
      EXPECT_EQ(error.substr(0, it->second.size()), it->second);
    }
  }
  EXPECT_EQ(loaded, static_cast<int>(files.size() - kExpected.size()));
}

TEST(Corpus, XmlToJsonToXmlKeepsEveryTree) {
  if (!fs::exists(PDBT_CORPUS_DIR)) GTEST_SKIP() << "no corpus at " << PDBT_CORPUS_DIR;
  for (const auto& name : corpus_files()) {
    SCOPED_TRACE(name);
    std::string path = std::string(PDBT_CORPUS_DIR) + "/" + name;
    auto doc = load_xml_file(path);
    if (!doc.ok()) continue;
    auto json = load_json_text(to_json(*doc.value).dump(2), path);
    ASSERT_TRUE(json.ok()) << first_error(json.diagnostics);
    EXPECT_EQ(normalized(*json.value), normalized(*doc.value));
    std::string xml = write_xml(*json.value);
    auto again = load_xml_text(xml, path);
    ASSERT_TRUE(again.ok()) << first_error(again.diagnostics) << "\n" << xml;
    EXPECT_EQ(normalized(*again.value), normalized(*doc.value));
    EXPECT_EQ(write_xml(*again.value), xml);
  }
}

TEST(HouseSearch, TreeRoundTripsThroughJson) {
  std::string path = std::string(PDBT_SOURCE_DIR) + "/specs/house_search/tree.xml";
  auto doc = load_xml_file(path);
  ASSERT_TRUE(doc.ok());
  EXPECT_EQ(doc.value->format, 4);
  EXPECT_EQ(doc.value->models.size(), 12u);
  auto json = load_json_text(to_json(*doc.value).dump(), path);
  ASSERT_TRUE(json.ok());
  EXPECT_EQ(write_xml(*json.value), write_xml(*doc.value));
}

TEST(Xml, IncludesResolveRelativeToTheIncludingFileAndStayInside) {
  auto dir = fs::temp_directory_path() / ("pdbt_inc_" + std::to_string(::getpid()));
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / "part.xml") << "<root BTCPP_format=\"4\"><BehaviorTree "
                                             "ID=\"Part\"><AlwaysSuccess/></BehaviorTree></root>";
  std::ofstream(dir / "main.xml")
      << "<root BTCPP_format=\"4\" main_tree_to_execute=\"M\"><include path=\"sub/part.xml\"/>"
         "<BehaviorTree ID=\"M\"><SubTree ID=\"Part\"/></BehaviorTree></root>";
  std::ofstream(dir / "escape.xml")
      << "<root BTCPP_format=\"4\">\n  <include path=\"../outside.xml\"/><BehaviorTree "
         "ID=\"M\"><AlwaysSuccess/></BehaviorTree></root>";
  auto doc = load_xml_file((dir / "main.xml").string());
  ASSERT_TRUE(doc.ok()) << first_error(doc.diagnostics);
  auto tree = build_tree(*doc.value);
  ASSERT_TRUE(tree.ok());
  EXPECT_EQ(tree.value->nodes.size(), 2u);
  EXPECT_NE(write_xml(*doc.value).find("<include path=\"sub/part.xml\"/>"), std::string::npos);
  auto escape = load_xml_file((dir / "escape.xml").string());
  ASSERT_FALSE(escape.ok());
  EXPECT_EQ(first_error(escape.diagnostics).substr(0, 40),
            "2:3: include '../outside.xml' leaves the");
  fs::remove_all(dir);
}

TEST(Xml, FormatIsInferredFromV3Constructs) {
  auto v3 = load_xml_text(
      "<root><BehaviorTree "
      "ID=\"A\"><SequenceStar><AlwaysSuccess/></SequenceStar></BehaviorTree></root>",
      "a.xml");
  ASSERT_TRUE(v3.ok());
  EXPECT_EQ(v3.value->format, 3);
  EXPECT_FALSE(v3.value->format_declared);
  auto v4 = load_xml_text(
      "<root><BehaviorTree ID=\"A\"><Sequence><AlwaysSuccess/></Sequence></BehaviorTree></root>",
      "a.xml");
  EXPECT_EQ(v4.value->format, 4);
}

TEST(Xml, MalformedXmlIsLocated) {
  auto doc = load_xml_text("<root>\n<BehaviorTree ID=\"A\">\n<Sequence>\n</BehaviorTree></root>",
                           "bad.xml");
  ASSERT_FALSE(doc.ok());
  EXPECT_EQ(doc.diagnostics[0].location.file, "bad.xml");
  EXPECT_GT(doc.diagnostics[0].location.line, 0);
}

TEST(Tree, WrongChildCountIsLocated) {
  auto doc = load_xml_text(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n  "
      "<Inverter><AlwaysSuccess/><AlwaysFailure/></Inverter></BehaviorTree></root>",
      "c.xml");
  ASSERT_TRUE(doc.ok());
  auto tree = build_tree(*doc.value);
  ASSERT_FALSE(tree.ok());
  EXPECT_EQ(first_error(tree.diagnostics), "2:3: 'Inverter' needs 1 child, has 2");
}

TEST(Tree, V4ActionIdFormAndTreeNodesModelCategories) {
  auto doc = load_xml_text(R"(<root BTCPP_format="4"><BehaviorTree ID="A"><Sequence>
    <Action ID="Go"/><Condition ID="Near"/><Check/></Sequence></BehaviorTree>
    <TreeNodesModel><Condition ID="Check"/></TreeNodesModel></root>)",
                           "d.xml");
  auto tree = build_tree(*doc.value);
  ASSERT_TRUE(tree.ok());
  EXPECT_EQ(tree.value->nodes[1].id, "Go");
  EXPECT_EQ(tree.value->nodes[2].kind, NodeKind::Condition);
  EXPECT_EQ(tree.value->nodes[3].kind, NodeKind::Condition);
  EXPECT_TRUE(tree.value->nodes[3].declared);
  EXPECT_FALSE(tree.value->nodes[1].declared);
}

}  // namespace
}  // namespace pdbt::bt
