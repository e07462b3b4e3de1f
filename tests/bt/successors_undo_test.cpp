// for_each_successor explores the answers of a question one after the other on one machine and
// undoes what an answer wrote before the next (bt/src/undo_trail.hpp). Held here against
// Executor::tick replaying each successor's answers, on trees whose earlier answers write what
// a later answer's tick reads or returns: the blackboard, node memory, the wake-up signal,
// statuses, the effects and a tick error.
#include "harness.hpp"
#include "pdbt/bt/tick_mode.hpp"

namespace pdbt::bt::test {
namespace {

// Answers from a recorded sequence.
class Replay final : public Oracle {
 public:
  explicit Replay(const std::vector<OracleChoice>& choices) : choices_(choices) {}
  Status leaf_outcome(int, StatusMask) override { return choices_.at(at_++).outcome; }
  bool gate_open(int) override { return choices_.at(at_++).open; }

 private:
  const std::vector<OracleChoice>& choices_;
  std::size_t at_ = 0;
};

// Every successor of h's state from h.state, compared with the replayed tick; the number of
// successors.
int expect_each_successor_replays(Harness& h) {
  int successors = 0;
  for_each_successor(
      h.executor, h.state, nullptr, nullptr,
      [&](const TreeState& next, const TickResult& r, const std::vector<OracleChoice>& choices) {
        Replay oracle(choices);
        TreeState replayed = h.state;
        TickResult expected;
        h.executor.tick(replayed, {nullptr, nullptr, &oracle}, expected);
        ++successors;
        EXPECT_EQ(next.words, replayed.words) << "successor " << successors;
        EXPECT_EQ(r.root, expected.root);
        EXPECT_EQ(r.root_ticks, expected.root_ticks);
        EXPECT_EQ(r.returned, expected.returned) << "successor " << successors;
        EXPECT_EQ(r.halted, expected.halted);
        EXPECT_EQ(r.executed, expected.executed);
        EXPECT_EQ(r.error, expected.error) << "successor " << successors;
        EXPECT_EQ(r.error_node, expected.error_node);
        EXPECT_EQ(r.events.size(), expected.events.size()) << "successor " << successors;
        return true;
      });
  return successors;
}

TEST(SuccessorsUndo, AnAnswerDoesNotSeeTheBlackboardWritesOfAnEarlierOne) {
  Harness h(
      "<Sequence><Script code=\"x := 0\"/><A name=\"a\"/><Script code=\"x := x + 1\"/>"
      "<A name=\"b\"/><ScriptCondition code=\"x == 1\"/></Sequence>");
  EXPECT_EQ(expect_each_successor_replays(h), 5);  // a R; a S then b R, S, F; a F
}

TEST(SuccessorsUndo, AnAnswerDoesNotSeeTheStatusWritesOfAnEarlierOne) {
  Harness h(
      "<Fallback><SequenceWithMemory name=\"s\"><A name=\"a\"/><A name=\"b\"/>"
      "</SequenceWithMemory><Repeat num_cycles=\"3\"><A name=\"c\"/></Repeat></Fallback>");
  h.set("a", S).set("b", R);
  h.tick();                                        // s now resumes at b, RUNNING
  EXPECT_EQ(expect_each_successor_replays(h), 5);  // b R; b S; b F then c R, S, F
}

TEST(SuccessorsUndo, AnAnswerDoesNotSeeTheMemoryWritesOfAnEarlierOne) {
  // a SUCCESS, c FAILURE leaves the retry's count at 1; a FAILURE must not see it.
  Harness h(
      "<Sequence><A name=\"a\"/><RetryUntilSuccessful num_attempts=\"3\"><A name=\"c\"/>"
      "</RetryUntilSuccessful></Sequence>");
  EXPECT_EQ(expect_each_successor_replays(h), 5);  // a R; a S then c R, S, F; a F
}

TEST(SuccessorsUndo, AnAnswerDoesNotSeeTheWakeUpSignalOfAnEarlierOne) {
  // a SUCCESS leaves the repeat's wake-up signal pending when b fails the parallel node; a
  // FAILURE must not see it.
  Harness h(
      "<Parallel success_count=\"2\" failure_count=\"1\"><Repeat num_cycles=\"2\">"
      "<A name=\"a\"/></Repeat><A name=\"b\"/></Parallel>");
  set_tick_mode(h.tree, TickMode::Once);
  h.state = initial_state(h.tree);
  EXPECT_EQ(expect_each_successor_replays(h), 15);  // with the re-ticks of tickOnce
}

TEST(SuccessorsUndo, AnAnswerDoesNotSeeTheTickErrorOrEffectsOfAnEarlierOne) {
  Harness h(
      "<Sequence><A name=\"a\" _onSuccess=\"y := z\"/><A name=\"b\" _onFailure=\"w := 1\"/>"
      "</Sequence>");
  EXPECT_EQ(expect_each_successor_replays(h), 5);  // the script of a's success throws
}

}  // namespace
}  // namespace pdbt::bt::test
