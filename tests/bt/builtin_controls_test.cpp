// BT.CPP 4.10's AsyncSequence, AsyncFallback, Switch2..6 and TryCatch: what each does per
// child status, how Switch compares, and TryCatch's catch child ticked while halting.
#include <set>

#include "harness.hpp"
#include "pdbt/bt/switch_match.hpp"

namespace pdbt::bt::test {
namespace {

TEST(AsyncSequence, ReturnsRunningAfterEachChildThatSucceedsWithinTheTick) {
  Harness h("<AsyncSequence><A name=\"a\"/><A name=\"b\"/></AsyncSequence>");
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 1);
  EXPECT_EQ(h.ticks("b"), 0);
  EXPECT_EQ(h.tick(), S);  // the last child's SUCCESS ends the node
  EXPECT_EQ(h.ticks("a"), 0);
  EXPECT_EQ(h.ticks("b"), 1);
}

TEST(AsyncSequence, DoesNotYieldAfterAChildThatWasRunning) {
  Harness h("<AsyncSequence><A name=\"a\"/><A name=\"b\"/></AsyncSequence>");
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  h.set("a", S);
  EXPECT_EQ(h.tick(), S);  // a completed from RUNNING: b is ticked in the same tick
  EXPECT_EQ(h.ticks("b"), 1);
}

TEST(AsyncSequence, RestartsFromTheFirstChildAfterAFailure) {
  Harness h("<AsyncSequence><A name=\"a\"/><A name=\"b\"/></AsyncSequence>");
  EXPECT_EQ(h.tick(), R);
  h.set("b", F);
  EXPECT_EQ(h.tick(), F);
  h.set("b", S);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 1);
}

TEST(AsyncFallback, ReturnsRunningAfterEachChildThatFailsWithinTheTick) {
  Harness h("<AsyncFallback><A name=\"a\"/><A name=\"b\"/></AsyncFallback>");
  h.set("a", F).set("b", F);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("b"), 0);
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(h.ticks("b"), 1);
  h.set("a", S);
  EXPECT_EQ(h.tick(), S);  // SUCCESS ends it at once
}

std::string switch2(const std::string& value) {
  return "<Sequence><Script code=\"k := " + value +
         "\"/><Switch2 variable=\"{k}\" case_1=\"1\" case_2=\"two\"><A name=\"a\"/><A "
         "name=\"b\"/><A name=\"d\"/></Switch2></Sequence>";
}

TEST(Switch2, TicksTheChildOfTheFirstMatchingCaseElseTheDefault) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"1", "a"}, {"'two'", "b"}, {"3", "d"}, {"'1'", "a"}};
  for (const auto& [value, ticked] : cases) {
    Harness h(switch2(value));
    EXPECT_EQ(h.tick(), S) << value;
    for (const char* leaf : {"a", "b", "d"})
      EXPECT_EQ(h.ticks(leaf), leaf == ticked ? 1 : 0) << value << " " << leaf;
  }
}

TEST(Switch2, HaltsTheRunningChildWhenAnotherCaseMatches) {
  Harness h(
      "<ReactiveSequence><A name=\"set\"/><Switch2 variable=\"{k}\" case_1=\"0\" "
      "case_2=\"1\"><A name=\"a\"/><A name=\"b\"/><A name=\"d\"/></Switch2></ReactiveSequence>");
  h.set("a", R).set("b", R);
  EXPECT_EQ(h.tick(), R);  // k is 0 (pdbt reads an unwritten entry as 0)
  EXPECT_EQ(h.stored("a"), R);
  const int k = *h.tree.find_key("k");
  h.state.words[h.tree.status_words + h.tree.memory_words + k] = 1;
  EXPECT_EQ(h.tick(), R);
  EXPECT_TRUE(h.halted("a"));
  EXPECT_EQ(h.ticks("b"), 1);
}

TEST(Switch2, WithoutAVariableTicksTheDefault) {
  Harness h(
      "<Switch2 case_1=\"1\" case_2=\"2\"><A name=\"a\"/><A name=\"b\"/><A name=\"d\"/></Switch2>");
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("d"), 1);
}

TEST(Switch3, FailsTheTickWithAnotherNumberOfChildren) {
  Harness h("<Switch3 variable=\"1\" case_1=\"1\"><A name=\"a\"/><A name=\"b\"/></Switch3>");
  TickInput in{nullptr, nullptr, &h.oracle};
  h.executor.tick(h.state, in, h.result);
  EXPECT_EQ(h.result.root, F);
  EXPECT_NE(h.result.error.find("wrong number of children"), std::string::npos);
}

TEST(SwitchMatch, ComparesAsTextThenIntegerThenRealAsBtcppDoes) {
  Tree t;
  t.enums = {{"RED", 3}};
  EXPECT_TRUE(switch_texts_match(t, "abc", "abc"));
  EXPECT_TRUE(switch_texts_match(t, "01", "1"));
  EXPECT_TRUE(switch_texts_match(t, "1", "1.0"));
  EXPECT_TRUE(switch_texts_match(t, "1", "1.0000001"));  // within float's epsilon
  EXPECT_FALSE(switch_texts_match(t, "1", "1.001"));
  EXPECT_FALSE(switch_texts_match(t, "true", "1"));  // no bool conversion
  EXPECT_FALSE(switch_texts_match(t, "+1", "1"));    // from_chars takes no '+'
  EXPECT_TRUE(switch_texts_match(t, "RED", "3"));
  EXPECT_FALSE(switch_texts_match(t, "abc", "abd"));
}

TEST(SwitchMatch, ListsTheValuesALiteralMatches) {
  Tree t;
  t.strings = {"1", "x", "1.0"};
  const std::int32_t s1 = Tree::kStringBase, sx = s1 + 1, s10 = s1 + 2;
  EXPECT_EQ(values_matching(t, "1"), (std::vector<std::int32_t>{1, s1, s10}));
  EXPECT_EQ(values_matching(t, "x"), (std::vector<std::int32_t>{sx}));
  const auto pairs = unequal_matches(t);
  const std::set<std::pair<std::int32_t, std::int32_t>> got(pairs.begin(), pairs.end());
  EXPECT_TRUE(got.count({s1, 1}) && got.count({1, s1}) && got.count({s1, s10}) &&
              got.count({s10, s1}));
  EXPECT_FALSE(got.count({sx, 1}));
  for (auto [a, b] : pairs) EXPECT_TRUE(switch_values_match(t, a, b));
}

const char* kTryCatch = "<TryCatch><A name=\"a\"/><A name=\"b\"/><A name=\"k\"/></TryCatch>";

TEST(TryCatch, RunsTheTryChildrenAsASequence) {
  Harness h(kTryCatch);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("b"), 1);
  EXPECT_EQ(h.ticks("k"), 0);
}

TEST(TryCatch, TicksTheCatchChildAfterAFailureUntilItCompletesThenFails) {
  Harness h(kTryCatch);
  h.set("b", F).set("k", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("k"), 1);
  h.set("b", S);
  EXPECT_EQ(h.tick(), R);  // still in the catch child: the try children are not ticked
  EXPECT_EQ(h.ticks("a"), 0);
  h.set("k", S);
  EXPECT_EQ(h.tick(), F);  // the catch child's SUCCESS is a FAILURE of the node
  EXPECT_EQ(h.tick(), S);  // and the next tick starts the try children again
}

std::string halted_try_catch(const char* catch_on_halt) {
  return std::string("<ReactiveSequence><A name=\"c\"/><TryCatch catch_on_halt=\"") +
         catch_on_halt + "\"><A name=\"a\"/><A name=\"k\"/></TryCatch></ReactiveSequence>";
}

TEST(TryCatch, WithCatchOnHaltTicksTheCatchChildWhenHalted) {
  Harness h(halted_try_catch("true"));
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  h.set("c", F).set("k", R);
  EXPECT_EQ(h.tick(), F);
  EXPECT_TRUE(h.halted("a"));
  EXPECT_EQ(h.ticks("k"), 1);
  EXPECT_TRUE(h.halted("k"));  // RUNNING while halting: halted too
  EXPECT_EQ(h.stored("k"), Status::Idle);
}

TEST(TryCatch, WithoutCatchOnHaltOnlyHalts) {
  Harness h(halted_try_catch("false"));
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  h.set("c", F);
  EXPECT_EQ(h.tick(), F);
  EXPECT_TRUE(h.halted("a"));
  EXPECT_EQ(h.ticks("k"), 0);
}

TEST(TryCatch, SuccessorsIncludeEveryOutcomeOfTheCatchChildTickedWhileHalting) {
  Harness h(halted_try_catch("true"));
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  // c RUNNING or FAILURE halts the TryCatch (3 outcomes of k each); c SUCCESS ticks a:
  // RUNNING, SUCCESS, or FAILURE and then k (3).
  std::set<std::vector<std::int32_t>> seen;
  std::size_t count = for_each_successor(
      h.executor, h.state, nullptr, nullptr,
      [&](const TreeState& next, const TickResult& r, const std::vector<OracleChoice>& choices) {
        TableOracle replay;
        replay.tree = &h.tree;
        for (const auto& c : choices)
          replay.outcome[h.tree.nodes[static_cast<std::size_t>(c.node)].name] = c.outcome;
        TreeState again = h.state;
        TickResult again_result;
        TickInput in{nullptr, nullptr, &replay};
        h.executor.tick(again, in, again_result);
        EXPECT_EQ(again, next);
        EXPECT_EQ(again_result.root, r.root);
        seen.insert(next.words);
        return true;
      });
  EXPECT_EQ(count, 11u);
}

// Halting the whole tree (a repeated mission's restart) ticks the catch child with the run's
// oracle, as halting inside a tick does.
TEST(TryCatch, HaltingTheTreeAsksTheOracleForTheCatchChild) {
  struct Counting : TableOracle {
    int asks = 0;
    Status leaf_outcome(int node, StatusMask allowed) override {
      ++asks;
      return TableOracle::leaf_outcome(node, allowed);
    }
  };
  Harness h("<TryCatch catch_on_halt=\"true\"><A name=\"a\"/><A name=\"k\"/></TryCatch>");
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  Counting oracle;
  oracle.tree = &h.tree;
  h.executor.halt_all(h.state, &oracle);
  EXPECT_EQ(oracle.asks, 1);  // k's outcome; without the oracle k would fail unasked
  EXPECT_EQ(h.stored("a"), Status::Idle);
  EXPECT_EQ(h.stored("k"), Status::Idle);
}

}  // namespace
}  // namespace pdbt::bt::test
