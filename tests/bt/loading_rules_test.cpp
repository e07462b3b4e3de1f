// Which files BT.CPP 4.10 refuses to load, and pdbt with it: several BehaviorTrees without
// main_tree_to_execute, a BehaviorTree's ID used as a tag, the explicit form under a
// ReactiveSequence.
#include <gtest/gtest.h>

#include "pdbt/bt/tree.hpp"
#include "pdbt/bt/xml.hpp"

namespace pdbt::bt::test {
namespace {

// The first error of loading and building `xml`; empty when it builds.
std::string first_error(const std::string& xml) {
  auto doc = load_xml_text(xml, "rules.xml");
  for (const auto& d : doc.diagnostics) {
    if (d.severity == logic::Severity::Error) return logic::format(d);
  }
  auto tree = build_tree(*doc.value);
  for (const auto& d : tree.diagnostics) {
    if (d.severity == logic::Severity::Error) return logic::format(d);
  }
  return "";
}

const char* kTwoTrees =
    "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>"
    "<BehaviorTree ID=\"B\"><AlwaysFailure/></BehaviorTree></root>";

TEST(Loading, RefusesSeveralTreesWithoutMainTreeToExecute) {
  const std::string e = first_error(std::string("<root BTCPP_format=\"4\">") + kTwoTrees);
  EXPECT_NE(e.find("rules.xml:1:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("main_tree_to_execute"), std::string::npos) << e;
}

TEST(Loading, RunsTheTreeMainTreeToExecuteNames) {
  EXPECT_EQ(
      first_error(std::string("<root BTCPP_format=\"4\" main_tree_to_execute=\"B\">") + kTwoTrees),
      "");
}

TEST(Loading, RunsTheOnlyTreeWithoutMainTreeToExecute) {
  EXPECT_EQ(first_error("<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><AlwaysSuccess/>"
                        "</BehaviorTree></root>"),
            "");
}

TEST(Loading, RefusesABehaviorTreeIdUsedAsATag) {
  const std::string e = first_error(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"A\"><BehaviorTree ID=\"A\">\n"
      "<Sequence><B/></Sequence></BehaviorTree><BehaviorTree ID=\"B\"><AlwaysSuccess/>"
      "</BehaviorTree></root>");
  EXPECT_NE(e.find("rules.xml:2:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("'B' names a BehaviorTree"), std::string::npos) << e;
  EXPECT_NE(e.find("<SubTree ID=\"B\"/>"), std::string::npos) << e;
}

TEST(Loading, RefusesTheExplicitFormUnderAReactiveSequence) {
  const std::string e = first_error(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n<ReactiveSequence>"
      "<Condition ID=\"C\"/><Action ID=\"D\"/></ReactiveSequence></BehaviorTree></root>");
  EXPECT_NE(e.find("rules.xml:2:19:"), std::string::npos) << e;
  EXPECT_NE(e.find("Unknown node type: Condition"), std::string::npos) << e;
}

TEST(Loading, AcceptsTheExplicitFormUnderOtherControls) {
  EXPECT_EQ(first_error("<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Sequence>"
                        "<Condition ID=\"C\"/></Sequence></BehaviorTree></root>"),
            "");
}

}  // namespace
}  // namespace pdbt::bt::test
