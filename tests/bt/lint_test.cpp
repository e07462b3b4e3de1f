// Lint rules (bt/include/pdbt/bt/lint.hpp) and the DOT export.
#include <gtest/gtest.h>

#include "pdbt/bt/dot.hpp"
#include "pdbt/bt/lint.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/xml.hpp"

namespace pdbt::bt {
namespace {

struct Linted {
  Document doc;
  Tree tree;
  std::vector<LintFinding> findings;
  int count(const std::string& rule) const {
    int n = 0;
    for (const auto& f : findings) n += f.rule == rule;
    return n;
  }
  const LintFinding* first(const std::string& rule) const {
    for (const auto& f : findings) {
      if (f.rule == rule) return &f;
    }
    return nullptr;
  }
};

Linted lint(const std::string& body, int format = 4) {
  Linted l;
  auto doc = load_xml_text(
      "<root BTCPP_format=\"" + std::to_string(format) + "\"><BehaviorTree ID=\"T\">" + body +
          "</BehaviorTree><TreeNodesModel><Action ID=\"Nav\"><output_port name=\"error_code_id\"/>"
          "<input_port name=\"goal\"/></Action><Condition ID=\"Check\"/></TreeNodesModel></root>",
      "l.xml");
  EXPECT_TRUE(doc.ok());
  l.doc = *doc.value;
  auto tree = build_tree(l.doc);
  EXPECT_TRUE(tree.ok());
  l.tree = *tree.value;
  l.findings = lint_tree(l.doc, l.tree, {});
  return l;
}

TEST(Lint, KeyWrittenButNeverReadSuggestsTheSimilarKey) {
  // Nav2's docking example: {nav_to_pose__error_code} is a typo of {nav_to_pose_error_code}.
  auto l = lint(
      "<Sequence><Nav goal=\"{g}\" error_code_id=\"{nav_to_pose_error_code}\"/>"
      "<Nav goal=\"{g}\" error_code_id=\"{nav_to_pose__error_code}\"/>"
      "<ScriptCondition code=\"nav_to_pose_error_code == 0\"/></Sequence>");
  ASSERT_EQ(l.count("unread-key"), 1);
  EXPECT_EQ(l.first("unread-key")->diagnostic.suggestion, "nav_to_pose_error_code");
  EXPECT_EQ(l.count("unwritten-key"), 1);  // {g}
}

TEST(Lint, EndlessRepeatWithinOneTickInV3) {
  auto v3 = lint("<Repeat num_cycles=\"-1\"><AlwaysSuccess/></Repeat>", 3);
  ASSERT_EQ(v3.count("endless-loop"), 1);
  EXPECT_EQ(v3.first("endless-loop")->diagnostic.severity, logic::Severity::Error);
  auto v4 = lint("<Repeat num_cycles=\"-1\"><AlwaysSuccess/></Repeat>");
  ASSERT_EQ(v4.count("endless-loop"), 1);
  EXPECT_EQ(v4.first("endless-loop")->diagnostic.severity, logic::Severity::Warning);
  EXPECT_EQ(lint("<Repeat num_cycles=\"-1\"><Nav/></Repeat>").count("endless-loop"),
            0);  // may run, may fail
}

TEST(Lint, EndlessRepeatNeverEndsTheTickInTickModeOnce) {
  auto l = lint("<Repeat num_cycles=\"-1\"><AlwaysSuccess/></Repeat>");
  set_tick_mode(l.tree, TickMode::Once);
  auto findings = lint_tree(l.doc, l.tree, {});
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].diagnostic.severity, logic::Severity::Error);
  EXPECT_NE(findings[0].diagnostic.message.find("tick mode once"), std::string::npos);
}

// Nav2's RecoveryNode runs the recovery and the retry within the tick: RUNNING only from a child.
TEST(Lint, RecoveryNodeCanRunOnlyWhenAChildCan) {
  EXPECT_EQ(lint("<ReactiveSequence><RecoveryNode><Check/><AlwaysSuccess/></RecoveryNode><Nav/>"
                 "</ReactiveSequence>")
                .count("reactive-running"),
            0);
  EXPECT_EQ(lint("<ReactiveSequence><RecoveryNode><Check/><Nav/></RecoveryNode><Nav/>"
                 "</ReactiveSequence>")
                .count("reactive-running"),
            1);
}

TEST(Lint, ReactiveNodeWithTwoChildrenThatCanRun) {
  EXPECT_EQ(
      lint("<ReactiveSequence><Check/><Nav/><Nav/></ReactiveSequence>").count("reactive-running"),
      1);
  EXPECT_EQ(lint("<ReactiveSequence><Check/><Nav/></ReactiveSequence>").count("reactive-running"),
            0);
}

TEST(Lint, ChildrenAfterAFallbackChildThatNeverFailsAreUnreachable) {
  auto l = lint("<Fallback><ForceSuccess><Nav/></ForceSuccess><Nav name=\"never\"/></Fallback>");
  ASSERT_EQ(l.count("unreachable"), 1);
  EXPECT_NE(l.first("unreachable")->diagnostic.message.find("T/Fallback/never can never be ticked"),
            std::string::npos);
  EXPECT_EQ(lint("<Sequence><AlwaysFailure/><Nav/></Sequence>").count("unreachable"), 1);
  EXPECT_EQ(lint("<Fallback><Nav/><Nav/></Fallback>").count("unreachable"), 0);
  EXPECT_EQ(
      lint("<Fallback><AlwaysSuccess _skipIf=\"x == 1\"/><Nav/></Fallback>").count("unreachable"),
      0);
}

TEST(Lint, HouseSearchHasNoUngatedActionsAndNoUnreachableChildren) {
  auto m = load_mission(std::string(PDBT_SOURCE_DIR) + "/specs/house_search/mission.json");
  ASSERT_TRUE(m.ok());
  LintOptions o;
  o.policies = &m.value->policies;
  o.mission_keys = 1;
  auto findings = lint_tree(m.value->document, m.value->tree, o);
  for (const auto& f : findings) {
    EXPECT_NE(f.rule, "ungated-action") << logic::format(f.diagnostic);
    EXPECT_NE(f.rule, "unreachable") << logic::format(f.diagnostic);
  }
  m.value->tree
      .nodes[static_cast<std::size_t>(
          *m.value->tree.find_path("HouseSearch/Entry/FailSafe/AnnounceAbort"))]
      .leaf.gated = false;
  auto again = lint_tree(m.value->document, m.value->tree, o);
  int ungated = 0;
  for (const auto& f : again) ungated += f.rule == "ungated-action";
  EXPECT_EQ(ungated, 1);
}

TEST(Dot, ShapesByKindAndMarksGatedActions) {
  auto m = load_mission(std::string(PDBT_SOURCE_DIR) + "/specs/house_search/mission.json");
  ASSERT_TRUE(m.ok());
  std::string dot = to_dot(m.value->tree, &m.value->policies);
  EXPECT_EQ(dot.rfind("digraph \"HouseSearch\" {", 0), 0u);
  EXPECT_NE(dot.find("[gated: move]"), std::string::npos);
  EXPECT_NE(dot.find("shape=hexagon"), std::string::npos);
  EXPECT_NE(dot.find("n0 -> n1;"), std::string::npos);
}

}  // namespace
}  // namespace pdbt::bt
