// Decorators: every child status and halting, against BT.CPP v4's behaviour.
#include "harness.hpp"

namespace pdbt::bt::test {
namespace {

const Status kOutcomes[] = {S, F, R};

std::string wrap(const std::string& decorator) {
  auto space = decorator.find(' ');
  std::string tag = decorator.substr(0, space);
  return "<" + decorator + "><A name=\"a\"/></" + tag + ">";
}

TEST(Inverter, EveryChildStatus) {
  for (Status a : kOutcomes) {
    Harness h(wrap("Inverter"));
    h.set("a", a);
    EXPECT_EQ(h.tick(), a == S ? F : a == F ? S : R);
    EXPECT_EQ(h.stored("a"), a == R ? R : Status::Idle);  // completed children are reset
  }
}

TEST(ForceSuccess, EveryChildStatus) {
  for (Status a : kOutcomes) {
    Harness h(wrap("ForceSuccess"));
    h.set("a", a);
    EXPECT_EQ(h.tick(), a == R ? R : S);
    Harness g(wrap("ForceFailure"));
    g.set("a", a);
    EXPECT_EQ(g.tick(), a == R ? R : F);
  }
}

TEST(Inverter, PassesSkippedThrough) {
  Harness h("<Inverter><A name=\"a\" _skipIf=\"true\"/></Inverter>");
  EXPECT_EQ(h.tick(), Status::Skipped);
}

TEST(Repeat, YieldsBetweenSynchronousCyclesInV4) {
  Harness h(wrap("Repeat num_cycles=\"3\""));
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("a"), 1);
}

TEST(Repeat, LoopsWithinOneTickInV3) {
  Harness h(wrap("Repeat num_cycles=\"3\""), 3);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("a"), 3);
}

TEST(Repeat, ContinuesInTheSameTickAfterARunningChildSucceeds) {
  Harness h(wrap("Repeat num_cycles=\"3\""));
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  h.set("a", S);
  EXPECT_EQ(h.tick(), R);  // cycle 1 ends (no yield: a was RUNNING), cycle 2 completes and yields
  EXPECT_EQ(h.ticks("a"), 2);
  EXPECT_EQ(h.tick(), S);
}

TEST(Repeat, ChildFailureFailsAndResetsTheCount) {
  Harness h(wrap("Repeat num_cycles=\"2\""));
  EXPECT_EQ(h.tick(), R);
  h.set("a", F);
  EXPECT_EQ(h.tick(), F);
  h.set("a", S);
  EXPECT_EQ(h.tick(), R);  // counting again from zero
  EXPECT_EQ(h.tick(), S);
}

TEST(Repeat, EndlessLoopWithinATickIsReportedInV3) {
  Harness h(wrap("Repeat num_cycles=\"-1\""), 3);
  TickResult r;
  TickInput in{nullptr, nullptr, &h.oracle};
  h.executor.tick(h.state, in, r);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("does not terminate"), std::string::npos);
}

TEST(RetryUntilSuccessful, RetriesFailuresUpToTheLimit) {
  Harness h(wrap("RetryUntilSuccessful num_attempts=\"2\""));
  h.set("a", F);
  EXPECT_EQ(h.tick(), R);  // yield after the first failed attempt
  EXPECT_EQ(h.tick(), F);
  h.set("a", S);
  EXPECT_EQ(h.tick(), S);
  Harness v3(wrap("RetryUntilSuccessful num_attempts=\"3\""), 3);
  v3.set("a", F);
  EXPECT_EQ(v3.tick(), F);
  EXPECT_EQ(v3.ticks("a"), 3);
}

TEST(KeepRunningUntilFailure, TurnsSuccessIntoRunning) {
  for (Status a : kOutcomes) {
    Harness h(wrap("KeepRunningUntilFailure"));
    h.set("a", a);
    EXPECT_EQ(h.tick(), a == F ? F : R);
  }
}

TEST(RunOnce, SkipsAfterTheFirstCompletion) {
  Harness h(wrap("RunOnce"));
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  h.set("a", F);
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(h.tick(), Status::Skipped);
  EXPECT_EQ(h.ticks("a"), 0);
  Harness g(wrap("RunOnce then_skip=\"false\""));
  g.set("a", F);
  EXPECT_EQ(g.tick(), F);
  EXPECT_EQ(g.tick(), F);
  EXPECT_EQ(g.ticks("a"), 0);
}

TEST(Delay, TicksTheChildAfterTheDelayInTicks) {
  Harness h(wrap("Delay delay_msec=\"200\""));  // 100 ms per tick: two ticks
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 0);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("a"), 1);
  EXPECT_EQ(h.tick(), R);  // completed: the next tick starts a new delay
}

TEST(Delay, RoundsMillisecondsUpToTicks) {
  Harness h(wrap("Delay delay_msec=\"150\""));
  EXPECT_EQ(h.tree.nodes[0].params[0], 2);
}

TEST(Timeout, HaltsTheRunningChildWhenTheTimeIsUp) {
  Harness h(wrap("Timeout msec=\"200\""));
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), F);
  EXPECT_TRUE(h.halted("a"));
  EXPECT_EQ(h.ticks("a"), 0);
  EXPECT_EQ(h.tick(), R);  // a new timer
}

TEST(Timeout, ChildCompletingInTimeStopsTheTimer) {
  Harness h(wrap("Timeout msec=\"200\""));
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  h.set("a", S);
  EXPECT_EQ(h.tick(), S);
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), F);
}

TEST(Precondition, ReturnsElseWhenFalseAndDoesNotRecheckWhileRunning) {
  BuildOptions o;
  o.root_keys = {{"go", 0}};
  Harness h("<Precondition if=\"go == 1\" else=\"SKIPPED\"><A name=\"a\"/></Precondition>", 4, o);
  EXPECT_EQ(h.tick(), Status::Skipped);
  EXPECT_EQ(h.ticks("a"), 0);
  h.state.words[h.tree.state_words() - 1] = 1;
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  h.state.words[h.tree.state_words() - 1] = 0;
  EXPECT_EQ(h.tick(), R);  // the child is running: `if` is not checked again
  EXPECT_EQ(h.ticks("a"), 1);
}

TEST(SubTree, IsTransparentAndRemapsLiteralPorts) {
  auto tree = tree_from(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><Sequence><SubTree ID="Go" target="Room1"/><SubTree ID="Go" target="Room2"/></Sequence></BehaviorTree>
    <BehaviorTree ID="Go"><Move name="m" goal="{target}"/></BehaviorTree></root>)");
  ASSERT_EQ(tree.nodes.size(), 5u);
  EXPECT_EQ(tree.nodes[2].path, "Main/Sequence/Go[0]/m");
  EXPECT_EQ(tree.nodes[2].port("goal")->value, "Room1");
  EXPECT_EQ(tree.nodes[4].port("goal")->value, "Room2");
}

TEST(SubTree, BlackboardRemappingAndAutoremap) {
  auto tree = tree_from(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><Sequence>
      <SubTree ID="W" out="{result}"/><SubTree ID="W2" _autoremap="true"/></Sequence></BehaviorTree>
    <BehaviorTree ID="W"><Script code="out := 7"/></BehaviorTree>
    <BehaviorTree ID="W2"><Script code="result += 1"/></BehaviorTree></root>)");
  Executor ex(tree);
  TreeState st = initial_state(tree);
  TickResult r;
  ex.tick(st, {}, r);
  ASSERT_TRUE(r.ok()) << r.error;
  auto slot = tree.find_key("result");
  ASSERT_TRUE(slot.has_value());
  // W wrote 7 through the remapping; the autoremapped W2 added 1.
  EXPECT_EQ(st.words[tree.status_words + tree.memory_words + static_cast<std::size_t>(*slot)], 8);
}

TEST(SubTree, APrivateScopeDoesNotSeeTheParentsEntries) {
  auto tree = tree_from(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><Sequence>
      <Script code="result := 7"/><SubTree ID="W2"/></Sequence></BehaviorTree>
    <BehaviorTree ID="W2"><Script code="result += 1"/></BehaviorTree></root>)");
  Executor ex(tree);
  TreeState st = initial_state(tree);
  TickResult r;
  ex.tick(st, {}, r);
  // BT.CPP throws: `+=` needs an entry, and the subtree's own blackboard has none.
  EXPECT_NE(r.error.find("The blackboard entry [result] doesn't exist"), std::string::npos)
      << r.error;
}

TEST(SubTree, V3RemappingValuesAreParentKeys) {
  auto tree = tree_from(R"(<root main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><SequenceStar><SubTree ID="W" out="result"/></SequenceStar></BehaviorTree>
    <BehaviorTree ID="W"><SetBlackboard output_key="out" value="5"/></BehaviorTree></root>)");
  EXPECT_EQ(tree.format, 3);
  Executor ex(tree);
  TreeState st = initial_state(tree);
  TickResult r;
  ex.tick(st, {}, r);
  auto slot = tree.find_key("result");
  ASSERT_TRUE(slot.has_value());
  EXPECT_EQ(st.words[tree.status_words + tree.memory_words + static_cast<std::size_t>(*slot)], 5);
}

TEST(RateController, TicksChildOnlyWhenTheGateOpensAfterCompletion) {
  Harness h(
      "<PipelineSequence><RateController name=\"rate\" hz=\"1\"><A "
      "name=\"plan\"/></RateController><A name=\"follow\"/></PipelineSequence>");
  h.set("follow", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("plan"), 1);  // first tick
  h.oracle.gate["rate"] = false;
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("plan"), 0);
  h.oracle.gate["rate"] = true;
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("plan"), 1);
}

// Nav2's first_time_ is set at construction only: completing and re-entering from IDLE does not
// make the next tick a first tick again.
TEST(PathLongerOnApproach, KeepsItsFirstTimeFlagWhenReenteredFromIdle) {
  Harness h(
      "<PathLongerOnApproach name=\"longer\" path=\"{p}\" prox_len=\"3\" length_factor=\"2\">"
      "<A name=\"replan\"/></PathLongerOnApproach>");
  EXPECT_EQ(h.tick(), S);  // the first tick never ticks the child
  EXPECT_EQ(h.ticks("replan"), 0);
  h.set("replan", F);
  EXPECT_EQ(h.tick(), F);  // the gate is open: the child runs
  EXPECT_EQ(h.ticks("replan"), 1);
  EXPECT_EQ(h.tick(), F);  // re-entered from FAILURE: still not a first tick
  EXPECT_EQ(h.ticks("replan"), 1);
  h.oracle.gate["longer"] = false;
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("replan"), 0);
}

}  // namespace
}  // namespace pdbt::bt::test
