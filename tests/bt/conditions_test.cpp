// Pre/post-condition attributes: BT.CPP's order, and the rule that _failureIf, _successIf and
// _skipIf are checked only when the node is IDLE or SKIPPED.
#include "harness.hpp"

namespace pdbt::bt::test {
namespace {

BuildOptions with_keys(std::vector<std::pair<std::string, std::int32_t>> keys) {
  BuildOptions o;
  o.root_keys = std::move(keys);
  return o;
}

std::int32_t& key(Harness& h, int slot) {
  return h.state.words[static_cast<std::size_t>(h.tree.status_words + h.tree.memory_words + slot)];
}

TEST(PreConditions, FailureIfShortCircuitsTheTick) {
  Harness h("<A name=\"a\" _failureIf=\"x > 2\"/>", 4, with_keys({{"x", 3}}));
  EXPECT_EQ(h.tick(), F);
  EXPECT_TRUE(h.result.executed.empty());
}

TEST(PreConditions, FailureIfIsCheckedBeforeSuccessIfAndSkipIf) {
  Harness h("<A name=\"a\" _skipIf=\"true\" _successIf=\"true\" _failureIf=\"true\"/>");
  EXPECT_EQ(h.tick(), F);
  Harness g("<A name=\"a\" _skipIf=\"true\" _successIf=\"true\"/>");
  EXPECT_EQ(g.tick(), S);
}

TEST(PreConditions, AreNotCheckedWhileTheNodeIsRunning) {
  Harness h("<Sequence><A name=\"a\" _failureIf=\"x == 1\"/></Sequence>", 4, with_keys({{"x", 0}}));
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  key(h, 0) = 1;
  EXPECT_EQ(h.tick(), R);  // _failureIf does not stop a RUNNING node
}

TEST(PreConditions, WhileFalseHaltsARunningNodeAndSkipsIt) {
  Harness h("<Sequence><A name=\"a\" _while=\"x == 0\"/></Sequence>", 4, with_keys({{"x", 0}}));
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  key(h, 0) = 1;
  EXPECT_EQ(h.tick(), Status::Skipped);
  EXPECT_TRUE(h.halted("a"));
}

TEST(PreConditions, SkippedNodeKeepsItsIdleStatus) {
  Harness h("<Sequence><A name=\"a\" _skipIf=\"true\"/><A name=\"b\"/></Sequence>");
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.returned("a"), Status::Skipped);
}

TEST(PostConditions, RunOnSuccessOnFailureAndPostInOrder) {
  Harness h("<A name=\"a\" _onSuccess=\"x := 10\" _onFailure=\"x := 20\" _post=\"x += 1\"/>", 4,
            with_keys({{"x", 0}}));
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(key(h, 0), 11);
  h.set("a", F);
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(key(h, 0), 21);
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(key(h, 0), 21);  // not on RUNNING
}

TEST(PostConditions, OnHaltedRunsWhenARunningNodeIsHalted) {
  Harness h(
      "<ReactiveSequence><A name=\"c\"/><A name=\"a\" _onHalted=\"x := 5\"/></ReactiveSequence>", 4,
      with_keys({{"x", 0}}));
  h.set("a", R);
  h.tick();
  h.set("c", F);
  h.tick();
  EXPECT_EQ(key(h, 0), 5);
}

TEST(Scripts, BooleanIntegerSubset) {
  Harness h(
      "<Sequence><Script code=\"a := 3; b := a * 2 + 1; c := (b > 6) &amp;&amp; !(a == "
      "4)\"/></Sequence>",
      4, with_keys({{"a", 0}, {"b", 0}, {"c", 0}}));
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(key(h, 1), 7);
  EXPECT_EQ(key(h, 2), 1);
}

TEST(Scripts, RawAmpersandsInAttributesLoad) {
  Harness h(
      "<Sequence><Script code=\"a := 1\"/><ScriptCondition code=\"a == 1 && a != 2\"/></Sequence>");
  EXPECT_EQ(h.tick(), S);
}

TEST(Scripts, MalformedNumberIsALocatedError) {
  auto doc = load_xml_text(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<Script code=\"x := "
      "3.x\"/></BehaviorTree></root>",
      "f.xml");
  ASSERT_TRUE(doc.ok());
  auto tree = build_tree(*doc.value);
  ASSERT_FALSE(tree.ok());
  EXPECT_EQ(tree.diagnostics[0].location.line, 2);
  EXPECT_NE(tree.diagnostics[0].message.find("malformed number '3.x'"), std::string::npos);
}

TEST(Scripts, FactsAreReadableAsAtoms) {
  logic::PolicySet set;
  set.atoms.push_back({"Boobytrap", logic::AtomKind::Class, {}});
  BuildOptions o;
  o.symbols = &set;
  Harness h("<A name=\"a\" _failureIf=\"Boobytrap\"/>", 4, o);
  h.facts = {true};
  EXPECT_EQ(h.tick(), F);
  h.facts = {false};
  EXPECT_EQ(h.tick(), S);
}

}  // namespace
}  // namespace pdbt::bt::test
