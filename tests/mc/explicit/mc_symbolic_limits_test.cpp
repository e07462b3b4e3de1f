// The symbolic engines' deadline holds while the encoding is built, not only between Z3
// queries: a wide tree takes seconds to encode before the first query is asked.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "mc_fixture.hpp"
#include "pdbt/mc/symbolic.hpp"

namespace pdbt::mc::test {
namespace {

// Reactive sequences under a memory sequence, each over a few conditions and an action: every
// tick may halt and reset every branch, so one tick's encoding grows with the width.
TestMission wide_reactive_mission(int width) {
  std::string body = "<SequenceWithMemory>";
  std::map<std::string, LeafSpec> leaves;
  for (int i = 0; i < width; ++i) {
    const std::string n = std::to_string(i);
    body += "<ReactiveSequence><X name=\"C" + n + "\"/><X name=\"D" + n + "\"/><X name=\"A" + n +
            "\"/></ReactiveSequence>";
    LeafSpec reads;
    reads.reads = "a";
    leaves["C" + n] = reads;
    reads.reads = "b";
    leaves["D" + n] = reads;
    LeafSpec acts;
    acts.performs = "move";
    leaves["A" + n] = acts;
  }
  return TestMission("atoms { a, b }\nactions { move }\npolicy Gate: a -> F move;\n",
                     body + "</SequenceWithMemory>", leaves,
                     {{"a", Dynamics::Free}, {"b", Dynamics::Free}}, {always("ok", "true")},
                     no_builtins(), true);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

// Unbounded, k-induction spends 60 s building the encoding of this tree's free-state tick
// (measured); the deadline stops it within a fraction of a second.
TEST(McSymbolicLimits, TheDeadlineStopsKInductionWhileItEncodesAWideTree) {
  TestMission m = wide_reactive_mission(60);
  ASSERT_TRUE(m.ok);
  SymbolicOptions options;
  options.engine = SymbolicEngine::Kind;
  options.depth = 1;
  options.timeout_ms = 0;
  options.deadline = Deadline::after(0.2);
  auto start = std::chrono::steady_clock::now();
  McResult r = verify_symbolic(*m.model, options);
  EXPECT_LT(seconds_since(start), 1.5);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_EQ(r.properties[0].message, "timed out after 0.2 s at depth 0");
}

// The engine's own budget (SymbolicOptions::timeout_ms) holds during the encoding too.
TEST(McSymbolicLimits, TheTimeoutBudgetStopsKInductionWhileItEncodesAWideTree) {
  TestMission m = wide_reactive_mission(60);
  ASSERT_TRUE(m.ok);
  SymbolicOptions options;
  options.engine = SymbolicEngine::Kind;
  options.depth = 1;
  options.timeout_ms = 200;
  auto start = std::chrono::steady_clock::now();
  McResult r = verify_symbolic(*m.model, options);
  EXPECT_LT(seconds_since(start), 1.5);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_EQ(r.properties[0].message, "the solver ran out of time after 0 ticks");
}

// In tick mode once the encoder first proves, from any state, how often tickOnce may tick the
// root again (SequenceWithMemory yields after each child): encoding that query for this tree
// takes as long as the tick itself. The deadline, and an interrupt (the portfolio's stop),
// stop the proof too: undecided, not refused, in every engine that encodes the tree.
TEST(McSymbolicLimits, TheDeadlineAndTheInterruptStopTheProofOfTheInnerTickBound) {
  TestMission m = wide_reactive_mission(60);
  ASSERT_TRUE(m.ok);
  bt::set_tick_mode(m.tree, bt::TickMode::Once);
  auto once = McModel::create(m.model->spec());  // the layout now has the pending-signal word
  ASSERT_TRUE(once.ok());
  for (SymbolicEngine engine : {SymbolicEngine::Kind, SymbolicEngine::Pdr}) {
    SymbolicOptions options;
    options.engine = engine;
    options.depth = 1;
    options.timeout_ms = 0;
    options.deadline = Deadline::after(0.2);
    auto start = std::chrono::steady_clock::now();
    McResult r = verify_symbolic(**once.value, options);
    EXPECT_LT(seconds_since(start), 1.5) << to_string(engine);
    ASSERT_EQ(r.properties.size(), 1u);
    EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
    EXPECT_EQ(r.properties[0].message, "timed out after 0.2 s at depth 0") << to_string(engine);

    std::atomic<bool> interrupt{false};
    options.deadline = {};
    options.deadline.interrupt = &interrupt;
    std::thread stop([&interrupt] {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      interrupt = true;
    });
    start = std::chrono::steady_clock::now();
    r = verify_symbolic(**once.value, options);
    stop.join();
    EXPECT_LT(seconds_since(start), 1.5) << to_string(engine);
    ASSERT_EQ(r.properties.size(), 1u);
    EXPECT_EQ(r.properties[0].message, "interrupted at depth 0") << to_string(engine);
  }
}

}  // namespace pdbt::mc::test
