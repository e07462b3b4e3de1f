// Control nodes: every child-status combination and halting, against BT.CPP v4's behaviour.
#include "harness.hpp"

namespace pdbt::bt::test {
namespace {

const Status kOutcomes[] = {S, F, R};

std::string three_leaves(const std::string& control) {
  return "<" + control + "><A name=\"a\"/><A name=\"b\"/><A name=\"c\"/></" + control + ">";
}

// Reference: a sequence returns the first non-SUCCESS child, ticking the children up to it.
TEST(Sequence, EveryChildStatusCombination) {
  for (Status a : kOutcomes)
    for (Status b : kOutcomes)
      for (Status c : kOutcomes) {
        Harness h(three_leaves("Sequence"));
        h.set("a", a).set("b", b).set("c", c);
        Status got = h.tick();
        Status want = a != S ? a : b != S ? b : c;
        EXPECT_EQ(got, want);
        EXPECT_EQ(h.ticks("a"), 1);
        EXPECT_EQ(h.ticks("b"), a == S ? 1 : 0);
        EXPECT_EQ(h.ticks("c"), a == S && b == S ? 1 : 0);
      }
}

TEST(Fallback, EveryChildStatusCombination) {
  for (Status a : kOutcomes)
    for (Status b : kOutcomes)
      for (Status c : kOutcomes) {
        Harness h(three_leaves("Fallback"));
        h.set("a", a).set("b", b).set("c", c);
        Status got = h.tick();
        Status want = a != F ? a : b != F ? b : c;
        EXPECT_EQ(got, want);
        EXPECT_EQ(h.ticks("b"), a == F ? 1 : 0);
        EXPECT_EQ(h.ticks("c"), a == F && b == F ? 1 : 0);
      }
}

TEST(Sequence, ResumesAtRunningChildWithoutRetickingEarlierOnes) {
  Harness h(three_leaves("Sequence"));
  h.set("b", R);
  EXPECT_EQ(h.tick(), R);
  h.set("b", S);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("a"), 0);
  EXPECT_EQ(h.ticks("b"), 1);
  EXPECT_EQ(h.ticks("c"), 1);
}

TEST(Sequence, RestartsFromFirstChildAfterFailure) {
  Harness h(three_leaves("Sequence"));
  h.set("b", F);
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(h.stored("a"), Status::Idle);  // resetChildren
  h.set("b", S);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("a"), 1);
}

TEST(Sequence, AllChildrenSkippedIsSkipped) {
  Harness h(
      "<Sequence><A name=\"a\" _skipIf=\"true\"/><A name=\"b\" _skipIf=\"true\"/></Sequence>");
  EXPECT_EQ(h.tick(), Status::Skipped);
  EXPECT_EQ(h.ticks("a"), 1);
}

TEST(SequenceWithMemory, ResumesAtFailedChildAfterFailure) {
  Harness h(three_leaves("SequenceWithMemory"), 3);  // v3: no yield between children
  h.set("b", F);
  EXPECT_EQ(h.tick(), F);
  h.set("b", S);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("a"), 0);
  EXPECT_EQ(h.ticks("b"), 1);
}

TEST(SequenceWithMemory, V3SpellingSequenceStarIsAccepted) {
  Harness h(three_leaves("SequenceStar"), 3);
  EXPECT_EQ(h.tree.nodes[0].kind, NodeKind::SequenceWithMemory);
  EXPECT_EQ(h.tick(), S);
}

TEST(SequenceWithMemory, YieldsAfterEachChildThatCompletedWithinTheTickInV4) {
  Harness h(three_leaves("SequenceWithMemory"));
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("b"), 0);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("b"), 1);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("c"), 1);
}

TEST(SequenceWithMemory, HaltKeepsTheCurrentChild) {
  Harness h(three_leaves("SequenceWithMemory"), 3);
  h.set("b", R);
  EXPECT_EQ(h.tick(), R);
  h.executor.halt_all(h.state);
  EXPECT_EQ(h.stored("b"), Status::Idle);
  h.set("b", S);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("a"), 0);  // BT.CPP leaves current_child_idx_ untouched on halt
}

TEST(ReactiveSequence, EveryChildStatusCombination) {
  for (Status a : kOutcomes)
    for (Status b : kOutcomes) {
      Harness h("<ReactiveSequence><A name=\"a\"/><A name=\"b\"/></ReactiveSequence>");
      h.set("a", a).set("b", b);
      EXPECT_EQ(h.tick(), a != S ? a : b);
      EXPECT_EQ(h.ticks("b"), a == S ? 1 : 0);
    }
}

TEST(ReactiveSequence, RetickesEveryChildFromTheFirst) {
  Harness h("<ReactiveSequence><A name=\"cond\"/><A name=\"act\"/></ReactiveSequence>");
  h.set("act", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("cond"), 1);
  EXPECT_EQ(h.ticks("act"), 1);
}

TEST(ReactiveSequence, HaltsRunningChildWhenConditionFails) {
  Harness h("<ReactiveSequence><A name=\"cond\"/><A name=\"act\"/></ReactiveSequence>");
  h.set("act", R);
  EXPECT_EQ(h.tick(), R);
  h.set("cond", F);
  EXPECT_EQ(h.tick(), F);
  EXPECT_TRUE(h.halted("act"));
  EXPECT_EQ(h.stored("act"), Status::Idle);
}

TEST(ReactiveSequence, HaltsAnotherRunningChildWhenAnEarlierOneRuns) {
  Harness h("<ReactiveSequence><A name=\"a\"/><A name=\"b\"/></ReactiveSequence>");
  h.set("b", R);
  EXPECT_EQ(h.tick(), R);
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_TRUE(h.halted("b"));
}

TEST(ReactiveFallback, EveryChildStatusCombination) {
  for (Status a : kOutcomes)
    for (Status b : kOutcomes) {
      Harness h("<ReactiveFallback><A name=\"a\"/><A name=\"b\"/></ReactiveFallback>");
      h.set("a", a).set("b", b);
      EXPECT_EQ(h.tick(), a != F ? a : b);
    }
}

TEST(ReactiveFallback, HaltsRunningChildWhenHigherPriorityChildSucceeds) {
  Harness h("<ReactiveFallback><A name=\"cond\"/><A name=\"act\"/></ReactiveFallback>");
  h.set("cond", F).set("act", R);
  EXPECT_EQ(h.tick(), R);
  h.set("cond", S);
  EXPECT_EQ(h.tick(), S);
  EXPECT_TRUE(h.halted("act"));
}

TEST(Parallel, DefaultNeedsEverySuccessAndFailsOnFirstFailure) {
  for (Status a : kOutcomes)
    for (Status b : kOutcomes)
      for (Status c : kOutcomes) {
        Harness h(three_leaves("Parallel"));
        h.set("a", a).set("b", b).set("c", c);
        Status got = h.tick();
        bool any_fail = a == F || b == F || c == F;
        Status want = any_fail ? F : (a == S && b == S && c == S) ? S : R;
        EXPECT_EQ(got, want);
        // It stops ticking at the first failure (checked after every child).
        EXPECT_EQ(h.ticks("c"), a == F || b == F ? 0 : 1);
      }
}

TEST(Parallel, SuccessCountStopsAtThreshold) {
  Harness h(
      "<Parallel success_count=\"2\" failure_count=\"2\"><A name=\"a\"/><A name=\"b\"/><A "
      "name=\"c\"/></Parallel>");
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("c"), 0);
}

TEST(Parallel, NegativeSuccessCountCountsFromChildren) {
  // -2 with three children: two successes suffice.
  Harness h(
      "<Parallel success_count=\"-2\" failure_count=\"2\"><A name=\"a\"/><A name=\"b\"/><A "
      "name=\"c\"/></Parallel>");
  h.set("a", R);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("c"), 1);
  EXPECT_TRUE(h.halted("a"));
}

TEST(Parallel, NegativeFailureCountNeedsEveryFailure) {
  Harness h(
      "<Parallel success_count=\"1\" failure_count=\"-1\"><A name=\"a\"/><A name=\"b\"/><A "
      "name=\"c\"/></Parallel>");
  h.set("a", F).set("b", F).set("c", R);
  EXPECT_EQ(h.tick(), R);
  h.set("c", F);
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(h.ticks("a"), 0);  // completed children are not ticked again
}

TEST(Parallel, CompletedChildrenAreNotTickedAgain) {
  Harness h(three_leaves("Parallel"));
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);
  h.set("a", S);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("b"), 0);
}

TEST(Parallel, ThresholdAboveChildCountIsAnError) {
  Harness h("<Parallel success_count=\"3\"><A name=\"a\"/><A name=\"b\"/></Parallel>");
  TickResult r;
  TickInput in{nullptr, nullptr, &h.oracle};
  h.executor.tick(h.state, in, r);
  EXPECT_FALSE(r.ok());
}

TEST(ParallelAll, WaitsForEveryChildThenCountsFailures) {
  Harness h(
      "<ParallelAll max_failures=\"2\"><A name=\"a\"/><A name=\"b\"/><A "
      "name=\"c\"/></ParallelAll>");
  h.set("a", F).set("b", R);
  EXPECT_EQ(h.tick(), R);
  h.set("b", S);
  EXPECT_EQ(h.tick(), S);  // one failure < 2
  Harness g("<ParallelAll max_failures=\"1\"><A name=\"a\"/><A name=\"b\"/></ParallelAll>");
  g.set("a", F);
  EXPECT_EQ(g.tick(), F);
  EXPECT_EQ(g.ticks("b"), 1);  // still ticks every child
}

TEST(IfThenElse, EveryConditionAndBranchStatus) {
  for (Status cond : kOutcomes)
    for (Status branch : kOutcomes) {
      Harness h("<IfThenElse><A name=\"if\"/><A name=\"then\"/><A name=\"else\"/></IfThenElse>");
      h.set("if", cond).set("then", branch).set("else", branch);
      EXPECT_EQ(h.tick(), cond == R ? R : branch);
      EXPECT_EQ(h.ticks("then"), cond == S ? 1 : 0);
      EXPECT_EQ(h.ticks("else"), cond == F ? 1 : 0);
    }
  Harness two("<IfThenElse><A name=\"if\"/><A name=\"then\"/></IfThenElse>");
  two.set("if", F);
  EXPECT_EQ(two.tick(), F);
}

TEST(IfThenElse, DoesNotRecheckConditionWhileBranchRuns) {
  Harness h("<IfThenElse><A name=\"if\"/><A name=\"then\"/><A name=\"else\"/></IfThenElse>");
  h.set("then", R);
  EXPECT_EQ(h.tick(), R);
  h.set("if", F);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("if"), 0);
}

TEST(WhileDoElse, RechecksConditionAndHaltsTheOtherBranch) {
  Harness h("<WhileDoElse><A name=\"if\"/><A name=\"do\"/><A name=\"else\"/></WhileDoElse>");
  h.set("do", R).set("else", R);
  EXPECT_EQ(h.tick(), R);
  h.set("if", F);
  EXPECT_EQ(h.tick(), R);
  EXPECT_TRUE(h.halted("do"));
  EXPECT_EQ(h.ticks("else"), 1);
}

TEST(PipelineSequence, RetickesCompletedChildrenWhileALaterOneRuns) {
  Harness h(three_leaves("PipelineSequence"));
  h.set("b", R);
  EXPECT_EQ(h.tick(), R);
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);  // a runs, but b was the last ticked: b is ticked too
  EXPECT_EQ(h.ticks("a"), 1);
  EXPECT_EQ(h.ticks("b"), 1);
  h.set("a", F);
  EXPECT_EQ(h.tick(), F);
  EXPECT_TRUE(h.halted("b"));
}

// Nav2's recovery_node.cpp loops in one tick: a failed action runs the recovery at once, and a
// recovery that succeeds retries the action at once.
TEST(RecoveryNode, TicksTheRecoveryInTheSameTickAsTheFailedAction) {
  Harness h(
      "<RecoveryNode number_of_retries=\"1\"><A name=\"act\"/><A name=\"fix\"/></RecoveryNode>");
  h.set("act", F).set("fix", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("act"), 1);
  EXPECT_EQ(h.ticks("fix"), 1);
  h.set("fix", S).set("act", R);
  EXPECT_EQ(h.tick(), R);  // the recovery succeeded: the action is retried in this tick
  EXPECT_EQ(h.ticks("fix"), 1);
  EXPECT_EQ(h.ticks("act"), 1);
}

TEST(RecoveryNode, RetriesTheActionInTheSameTickAfterTheRecoverySucceeds) {
  Harness h(
      "<RecoveryNode number_of_retries=\"2\"><A name=\"act\"/><A name=\"fix\"/></RecoveryNode>");
  h.set("act", F);
  EXPECT_EQ(h.tick(), F);  // act, fix, act, fix, act: no retries left
  EXPECT_EQ(h.ticks("act"), 3);
  EXPECT_EQ(h.ticks("fix"), 2);
  h.set("act", S);
  EXPECT_EQ(h.tick(), S);  // the retry count was reset
  EXPECT_EQ(h.ticks("fix"), 0);
}

TEST(RecoveryNode, FailsWithoutTickingWhenTheRetriesAreNegative) {
  Harness h(
      "<RecoveryNode number_of_retries=\"-1\"><A name=\"act\"/><A name=\"fix\"/></RecoveryNode>");
  EXPECT_EQ(h.tick(), F);  // the while condition retry_count <= number_of_retries fails at once
  EXPECT_EQ(h.ticks("act"), 0);
}

TEST(RoundRobin, StartsAfterTheLastChildTicked) {
  Harness h(three_leaves("RoundRobin"));
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("a"), 1);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("b"), 1);
  EXPECT_EQ(h.ticks("a"), 0);
  h.set("a", F).set("b", F).set("c", F);
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(h.ticks("a"), 1);
}

BuildOptions nav2(Nav2Distribution d) {
  BuildOptions o;
  o.nav2 = d;
  return o;
}

// Nav2 main without wrap_around: the last child's completion ends the node before its status is
// looked at (round_robin_node.cpp's `break`), so even its SUCCESS is a FAILURE.
TEST(RoundRobin, WithoutWrapAroundFailsAfterTheLastChild) {
  Harness h(three_leaves("RoundRobin"), 4, nav2(Nav2Distribution::Main));
  h.set("a", F).set("b", F).set("c", S);
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(h.ticks("a"), 1);
  EXPECT_EQ(h.ticks("c"), 1);
  EXPECT_EQ(h.stored("c"), Status::Idle);  // halt() resets every child
  h.set("a", S);
  EXPECT_EQ(h.tick(), S);  // and starts again from the first child
  EXPECT_EQ(h.ticks("a"), 1);
}

TEST(RoundRobin, WithWrapAroundWrapsLikeJazzy) {
  Harness h("<RoundRobin wrap_around=\"true\"><A name=\"a\"/><A name=\"b\"/></RoundRobin>", 4,
            nav2(Nav2Distribution::Main));
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.tick(), S);  // b
  h.set("a", F).set("b", F);
  EXPECT_EQ(h.tick(), F);  // a, b: the failures count, wrapping from b to a
  EXPECT_EQ(h.ticks("a"), 1);
  EXPECT_EQ(h.ticks("b"), 1);
  h.set("b", S);
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("a"), 1);  // from the first child again, then b
}

}  // namespace
}  // namespace pdbt::bt::test
