// Tick modes: BT.CPP's Tree::tickOnce() re-ticks the root while it returns RUNNING with the
// wake-up signal pending; Tree::tickExactlyOnce() ticks it once (bt_factory.cpp, tickRoot).
#include "harness.hpp"

namespace pdbt::bt::test {
namespace {

struct Once : Harness {
  explicit Once(const std::string& body, TickMode mode = TickMode::Once) : Harness(body) {
    set_tick_mode(tree, mode);
    state = initial_state(tree);
  }
};

TEST(TickMode, OnceTicksTheRootAgainWhileAWakeUpIsPending) {
  Once h("<Repeat num_cycles=\"3\"><A name=\"a\"/></Repeat>");
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.ticks("a"), 3);
  EXPECT_EQ(h.result.root_ticks, (std::vector<Status>{R, R, S}));
}

TEST(TickMode, ExactlyOnceShowsTheIntermediateRunning) {
  Once h("<Repeat num_cycles=\"3\"><A name=\"a\"/></Repeat>", TickMode::ExactlyOnce);
  EXPECT_EQ(h.tree.wake_words, 0);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.ticks("a"), 1);
  EXPECT_EQ(h.result.root_ticks, std::vector<Status>{R});
}

TEST(TickMode, OnceDoesNotTickAgainWithoutAWakeUp) {
  Once h("<Sequence><A name=\"a\"/><A name=\"b\"/></Sequence>");
  EXPECT_EQ(h.tree.wake_words, 0);  // no node emits the signal: nothing to keep
  h.set("b", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.result.root_ticks, std::vector<Status>{R});
}

// A signal emitted in a tick whose root completed is not consumed (waitFor runs only after a
// RUNNING root): the next tickOnce ticks again after its first RUNNING, with no new emission.
TEST(TickMode, ASignalFromACompletedTickWakesTheNextTick) {
  Once h(
      "<Parallel success_count=\"1\" failure_count=\"1\"><Repeat num_cycles=\"2\"><A "
      "name=\"a\"/></Repeat><A name=\"b\"/></Parallel>");
  EXPECT_EQ(h.tick(), S);  // a succeeded (Repeat yields: signal), b succeeded: SUCCESS
  EXPECT_EQ(h.result.root_ticks, std::vector<Status>{S});
  h.set("a", R).set("b", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.result.root_ticks, (std::vector<Status>{R, R}));
  EXPECT_EQ(h.ticks("a"), 2);
  EXPECT_EQ(h.tick(), R);  // consumed
  EXPECT_EQ(h.result.root_ticks, std::vector<Status>{R});
}

// No time passes between tickOnce's inner ticks: a Sleep started in the first one has not
// advanced by the second.
TEST(TickMode, TimersDoNotAdvanceInInnerTicks) {
  Once h(
      "<Parallel success_count=\"-1\" failure_count=\"1\"><Repeat num_cycles=\"3\"><A "
      "name=\"a\"/></Repeat><Sleep msec=\"200\"/></Parallel>");
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.result.root_ticks, (std::vector<Status>{R, R, R}));
  EXPECT_EQ(h.tick(), R);  // 100 ms
  EXPECT_EQ(h.tick(), S);  // 200 ms: the Sleep is done
}

TEST(TickMode, AWakeUpOnEveryInnerTickNeverEndsTheTick) {
  Once h("<Repeat num_cycles=\"-1\"><AlwaysSuccess/></Repeat>");
  TickInput in{nullptr, nullptr, &h.oracle};
  h.executor.tick(h.state, in, h.result);
  EXPECT_NE(h.result.error.find("does not terminate"), std::string::npos) << h.result.error;
}

TEST(TickMode, ATimerThatFiresWakesTheTree) {
  Once h("<Sequence><Delay delay_msec=\"100\"><A name=\"a\"/></Delay><A name=\"b\"/></Sequence>");
  h.set("a", R);
  EXPECT_EQ(h.tick(), R);  // the delay starts
  EXPECT_EQ(h.result.root_ticks, std::vector<Status>{R});
  EXPECT_EQ(h.tick(), R);  // it fires: a runs, and tickOnce ticks once more
  EXPECT_EQ(h.result.root_ticks, (std::vector<Status>{R, R}));
}

TEST(TickMode, SuccessorsTickAgainLikeTheExecutor) {
  Once h("<Repeat num_cycles=\"2\"><A name=\"a\"/></Repeat>");
  std::vector<Status> roots;
  for_each_successor(h.executor, h.state, nullptr, nullptr,
                     [&](const TreeState&, const TickResult& r, const std::vector<OracleChoice>&) {
                       roots.push_back(r.root);
                       return true;
                     });
  // a: RUNNING; SUCCESS then (woken) RUNNING, SUCCESS or FAILURE; FAILURE.
  EXPECT_EQ(roots, (std::vector<Status>{R, R, S, F, F}));
}

TEST(TickMode, ParsesItsNames) {
  EXPECT_EQ(parse_tick_mode("once"), TickMode::Once);
  EXPECT_EQ(parse_tick_mode("exactly_once"), TickMode::ExactlyOnce);
  EXPECT_EQ(parse_tick_mode("twice"), std::nullopt);
  EXPECT_EQ(to_string(TickMode::ExactlyOnce), "exactly_once");
}

TEST(TickMode, EmittersAreTheCallersOfEmitWakeUpSignal) {
  for (NodeKind k : kAllNodeKinds) {
    const bool listed = k == NodeKind::SequenceWithMemory || k == NodeKind::AsyncSequence ||
                        k == NodeKind::AsyncFallback || k == NodeKind::Repeat ||
                        k == NodeKind::RetryUntilSuccessful || k == NodeKind::Delay ||
                        k == NodeKind::Timeout || k == NodeKind::Sleep;
    EXPECT_EQ(emits_wake_up(k), listed) << kind_info(k).name;
  }
}

}  // namespace
}  // namespace pdbt::bt::test
