// SubTree expansion stops at the node cap: a small file cannot describe an exponential tree.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/bt/xml.hpp"

namespace pdbt::bt {

namespace {

const logic::Diagnostic* first_error(const std::vector<logic::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) {
    if (d.severity == logic::Severity::Error) return &d;
  }
  return nullptr;
}

// Twenty trees, each using the next one twice: 2^20 leaves from a file of about 2 KB.
std::string doubling_trees(int levels) {
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">";
  for (int i = 0; i < levels; ++i) {
    std::string next = "T" + std::to_string(i + 1);
    xml += "<BehaviorTree ID=\"T" + std::to_string(i) + "\"><Sequence><SubTree ID=\"" + next +
           "\"/><SubTree ID=\"" + next + "\"/></Sequence></BehaviorTree>";
  }
  xml += "<BehaviorTree ID=\"T" + std::to_string(levels) + "\"><AlwaysSuccess/></BehaviorTree>";
  return xml + "</root>";
}

}  // namespace

TEST(SubTreeExpansion, StopsAtTheNodeCapWithALocatedError) {
  std::string xml = doubling_trees(20);
  EXPECT_LT(xml.size(), 2500u);
  auto doc = load_xml_text(xml, "big.xml");
  ASSERT_TRUE(doc.ok());
  auto tree = build_tree(*doc.value);
  ASSERT_FALSE(tree.ok());
  std::size_t errors = 0;
  for (const auto& d : tree.diagnostics) errors += d.severity == logic::Severity::Error;
  EXPECT_EQ(errors, 1u);  // reported once, not once per node beyond the cap
  const logic::Diagnostic* d = first_error(tree.diagnostics);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->code, std::string(codes::kTreeTooLarge));
  EXPECT_EQ(d->location.file, "big.xml");
  EXPECT_NE(d->message.find("200000 nodes"), std::string::npos) << d->message;
}

TEST(SubTreeExpansion, TreesBelowTheCapExpandFully) {
  auto doc = load_xml_text(doubling_trees(10), "small.xml");
  ASSERT_TRUE(doc.ok());
  auto tree = build_tree(*doc.value);
  ASSERT_TRUE(tree.ok());
  // Each of the 2^i instances of tree i < 10 is a Sequence and two SubTree nodes; 2^10 leaves.
  EXPECT_EQ(tree.value->nodes.size(), 3u * ((1u << 10) - 1) + (1u << 10));
}

TEST(SubTreeExpansion, RepeatedSiblingLabelsGetTheirIndexAtEveryLevel) {
  auto doc = load_xml_text(doubling_trees(2), "small.xml");
  ASSERT_TRUE(doc.ok());
  auto tree = build_tree(*doc.value);
  ASSERT_TRUE(tree.ok());
  std::vector<std::string> paths;
  for (const auto& node : tree.value->nodes) paths.push_back(node.path);
  EXPECT_EQ(paths, (std::vector<std::string>{
                       "T0/Sequence",
                       "T0/Sequence/T1[0]",
                       "T0/Sequence/T1[0]/Sequence",
                       "T0/Sequence/T1[0]/Sequence/T2[0]",
                       "T0/Sequence/T1[0]/Sequence/T2[0]/AlwaysSuccess",
                       "T0/Sequence/T1[0]/Sequence/T2[1]",
                       "T0/Sequence/T1[0]/Sequence/T2[1]/AlwaysSuccess",
                       "T0/Sequence/T1[1]",
                       "T0/Sequence/T1[1]/Sequence",
                       "T0/Sequence/T1[1]/Sequence/T2[0]",
                       "T0/Sequence/T1[1]/Sequence/T2[0]/AlwaysSuccess",
                       "T0/Sequence/T1[1]/Sequence/T2[1]",
                       "T0/Sequence/T1[1]/Sequence/T2[1]/AlwaysSuccess",
                   }));
}

}  // namespace pdbt::bt
