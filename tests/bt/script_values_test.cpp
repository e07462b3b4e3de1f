// BT.CPP 4.10's script values: real arithmetic, 64-bit integers, entries that keep their first
// type, and the throws that make a tick error (script.hpp).
#include "harness.hpp"

namespace pdbt::bt::test {
namespace {

// The status the ScriptCondition named "check" returned after one tick of `body`, and the
// tick's error (empty when none).
struct Tick {
  Status check = Status::Idle;
  std::string error;
  int error_node = -1;
};

Tick tick_tree(const Tree& tree) {
  Executor executor(tree, 3);
  TreeState state = initial_state(tree);
  TableOracle oracle;
  oracle.tree = &tree;
  TickResult result;
  TickInput in{nullptr, nullptr, &oracle};
  executor.tick(state, in, result);
  Tick t;
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    if (tree.nodes[i].name == "check") t.check = result.returned[i];
  }
  t.error = result.error;
  t.error_node = result.error_node;
  return t;
}

Tick tick_once(const std::string& body, BuildOptions options = {}) {
  return tick_tree(tree_from("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Sequence>" + body +
                                 "</Sequence></BehaviorTree></root>",
                             std::move(options)));
}

Tick check(const std::string& script, const std::string& condition) {
  return tick_once("<Script code=\"" + script + "\"/><ScriptCondition name=\"check\" code=\"" +
                   condition + "\"/>");
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Script, DivisionIsRealSoFiveOverTwoIsNotTwo) {
  EXPECT_EQ(check("k := 5 / 2", "k == 2").check, F);
  EXPECT_EQ(check("k := 5 / 2", "k * 2 == 5").check, S);
}

TEST(Script, DivisionByZeroIsInfinityNotZero) {
  EXPECT_EQ(check("k := 1 / 0", "k == 0").check, F);
  EXPECT_EQ(check("k := 1 / 0", "k &gt; 10000000000").check, S);
}

TEST(Script, IntegersAreSixtyFourBit) {
  EXPECT_EQ(check("k := 2147483647; k += 1", "k &gt; 2147483647").check, S);
  EXPECT_EQ(check("k := 100000; k := k * k", "k == 10000000000").check, S);
}

TEST(Script, RealLiteralsAreValues) {
  EXPECT_EQ(check("k := 3.14", "k &gt; 3.1 &amp;&amp; k &lt; 3.2").check, S);
  EXPECT_EQ(check("k := 2.5e1", "k == 25").check, S);
}

TEST(Script, EqualityOfRealsIsWithinFloatEpsilon) {
  EXPECT_EQ(check("k := 0.1 + 0.2", "k == 0.3").check, S);
  EXPECT_EQ(check("k := 1 / 0", "k == k").check, F);  // inf - inf is NaN
}

TEST(Script, StoringAFractionIntoAnIntegerEntryIsATickError) {
  Tick t = check("k := 2; k /= 4", "k == 0");
  EXPECT_TRUE(has(t.error, "Invalid floating point to integer conversion")) << t.error;
  EXPECT_TRUE(has(t.error, "[k := 2; k /= 4]")) << t.error;
  EXPECT_TRUE(has(t.error, "T/Sequence/Script")) << t.error;
  EXPECT_EQ(t.error_node, 1);
}

TEST(Script, AnIntegerOtherThanZeroOrOneIsNotABoolean) {
  Tick t = check("k := 2", "k");
  EXPECT_TRUE(has(t.error, "Implicit casting to bool is not allowed")) << t.error;
  EXPECT_EQ(t.error_node, 2);  // the ScriptCondition
  EXPECT_EQ(check("k := 1", "k").check, S);
}

TEST(Script, ANonZeroRealIsTrue) {
  Tick t = check("k := 1 + 1", "k");  // arithmetic yields a double
  EXPECT_EQ(t.error, "");
  EXPECT_EQ(t.check, S);
  EXPECT_EQ(check("k := 5", "!k == false").check, S);
}

TEST(Script, ReadingAVariableNeverWrittenIsATickError) {
  Tick t = check("k := 1", "zz == 0");
  EXPECT_TRUE(has(t.error, "Variable not found: zz")) << t.error;
}

TEST(Script, PlainAssignmentToAMissingEntryIsATickError) {
  Tick t = check("zz = 1", "zz == 1");
  EXPECT_TRUE(has(t.error, "The blackboard entry [zz] doesn't exist")) << t.error;
}

TEST(Script, AnEntryKeepsItsFirstType) {
  Tick t = check("k := 1; k := 'x'", "k == 'x'");
  EXPECT_TRUE(has(t.error, "Any failed string to number conversion")) << t.error;
  EXPECT_EQ(check("k := 1; k := '3'", "k == 3").check, S);  // a numeric string is parsed
  EXPECT_TRUE(has(check("s := 'a'; s := 1", "true").error, "can't be converted")) << "";
}

TEST(Script, CompoundAssignmentOnAStringEntryIsATickError) {
  Tick t = check("s := 'a'; s += 1", "true");
  EXPECT_TRUE(has(t.error, "can't be used with a non-numeric type")) << t.error;
}

TEST(Script, StringsCompareAsStringsAndWithNumbersByParsing) {
  EXPECT_EQ(check("s := 'abc'", "s == 'abc'").check, S);
  EXPECT_EQ(check("s := 'abc'", "s != 'abd'").check, S);
  EXPECT_EQ(check("s := '7'", "s == 7").check, S);
  EXPECT_TRUE(has(check("s := 'abc'", "s == 7").error, "string to number")) << "";
}

TEST(Script, LogicOperatorsEvaluateBothSides) {
  Tick t = check("k := 0", "false &amp;&amp; zz == 1");
  EXPECT_TRUE(has(t.error, "Variable not found: zz")) << t.error;
  Tick u = check("k := 2", "k == 2 || k");
  EXPECT_TRUE(has(u.error, "Logic operators are not allowed")) << u.error;
}

TEST(Script, SetBlackboardStoresItsLiteralAsAString) {
  Tick t = tick_once(
      "<SetBlackboard output_key=\"k\" value=\"3\"/><ScriptCondition name=\"check\" "
      "code=\"k == 3\"/><Script code=\"k += 1\"/>");
  EXPECT_EQ(t.check, S);
  EXPECT_TRUE(has(t.error, "can't be used with a non-numeric type")) << t.error;
}

TEST(Script, ASubTreeLiteralPortIsAString) {
  Tick t = tick_tree(tree_from(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><SubTree "
      "ID=\"S\" p=\"3\"/></BehaviorTree><BehaviorTree ID=\"S\"><ScriptCondition name=\"check\" "
      "code=\"p == 3 &amp;&amp; p == '3'\"/></BehaviorTree></root>"));
  EXPECT_EQ(t.error, "");
  EXPECT_EQ(t.check, S);
}

TEST(Script, AMissionVariableStaysAThirtyTwoBitInteger) {
  BuildOptions o;
  o.root_keys = {{"x", 0}};
  Tick t = tick_once("<Script code=\"x := 10000000000\"/>", o);
  EXPECT_TRUE(has(t.error, "32-bit integer")) << t.error;
  Tick u = tick_once("<Script code=\"x := 5 / 2\"/>", o);
  EXPECT_TRUE(has(u.error, "can't be converted")) << u.error;
  Tick v = tick_once(
      "<Script code=\"x := 6 / 2\"/><ScriptCondition name=\"check\" code=\"x == 3\"/>", o);
  EXPECT_EQ(v.error, "");
  EXPECT_EQ(v.check, S);
}

TEST(Script, AStringNamingAMissionEnumParsesAsItsValue) {
  BuildOptions o;
  o.enums = {{"Hall", 0}, {"Kitchen", 2}};
  o.root_keys = {{"location", 0}};
  Tick t = tick_once(
      "<Script code=\"location := 'Kitchen'\"/><ScriptCondition name=\"check\" "
      "code=\"location == Kitchen &amp;&amp; location == 'Kitchen' &amp;&amp; location == 2\"/>",
      o);
  EXPECT_EQ(t.error, "");
  EXPECT_EQ(t.check, S);
}

TEST(Script, TreesWithoutScriptsHaveNoTypeWords) {
  Harness h("<Sequence><SetBlackboard output_key=\"k\" value=\"3\"/><A name=\"a\"/></Sequence>");
  EXPECT_TRUE(h.tree.type_init.empty());
  EXPECT_EQ(h.tree.state_words(), h.tree.nodes.size() + std::size_t(h.tree.memory_words) + 1);
  Harness g("<Sequence><Script code=\"k := 1\"/></Sequence>");
  EXPECT_EQ(g.tree.type_init.size(), 2u);
}

TEST(Script, ChainedComparisonsAreALocatedError) {
  auto doc = load_xml_text(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<ScriptCondition code=\"1 &lt; 2 "
      "&lt; 3\"/></BehaviorTree></root>",
      "f.xml");
  ASSERT_TRUE(doc.ok());
  auto tree = build_tree(*doc.value);
  ASSERT_FALSE(tree.ok());
  EXPECT_EQ(tree.diagnostics[0].location.line, 2);
  EXPECT_TRUE(has(tree.diagnostics[0].message, "chained comparison"));
}

}  // namespace
}  // namespace pdbt::bt::test
