// The explicit engine's caps and deadline hold inside one state's successor enumeration: 40
// free atoms read by the tree give 2^40 distinct environment choices per state.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "mc_fixture.hpp"
#include "pdbt/mc/symbolic.hpp"

namespace pdbt::mc::test {
namespace {

constexpr int kAtoms = 40;

std::string wide_policies() {
  std::string text = "atoms { ";
  for (int i = 0; i < kAtoms; ++i) text += (i ? ", a" : "a") + std::to_string(i);
  return text + " }\nactions { move }\npolicy Gate: a0 -> O move;\n";
}

// A fallback over one condition per atom: the tree reads every atom. `property` is checked
// (by default one that always holds).
TestMission wide_mission(bt::PropertySource property = always("ok", "true")) {
  std::string body = "<Fallback>";
  std::map<std::string, LeafSpec> leaves;
  std::map<std::string, Dynamics> dynamics;
  for (int i = 0; i < kAtoms; ++i) {
    const std::string a = "a" + std::to_string(i);
    body += "<X name=\"C" + std::to_string(i) + "\"/>";
    LeafSpec reads;
    reads.reads = a;
    leaves["C" + std::to_string(i)] = reads;
    dynamics[a] = Dynamics::Free;
  }
  return TestMission(wide_policies(), body + "</Fallback>", leaves, dynamics, {property},
                     no_builtins(), true);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Sets `stop` from another thread after `ms` milliseconds, as pdbt's SIGINT handler would.
std::thread interrupt_after(std::atomic<bool>& stop, int ms) {
  return std::thread([&stop, ms] {
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    stop = true;
  });
}
}  // namespace

TEST(McLimits, TheStateCapCountsTheEnvironmentChoicesOfOneState) {
  TestMission m = wide_mission();
  ASSERT_TRUE(m.ok);
  ExplicitOptions options;
  options.max_states = 1000;
  options.max_memory_mb = 200;
  auto start = std::chrono::steady_clock::now();
  McResult r = check_explicit(*m.model, options);
  EXPECT_LT(seconds_since(start), 5.0);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_EQ(r.properties[0].message,
            "stopped after 1001 environment choices of one state (--max-states 1000)");
}

TEST(McLimits, TheMemoryCapCountsTheEnvironmentChoicesOfOneState) {
  TestMission m = wide_mission();
  ASSERT_TRUE(m.ok);
  ExplicitOptions options;
  options.max_states = 0;
  options.max_memory_mb = 1;
  McResult r = check_explicit(*m.model, options);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_NE(r.properties[0].message.find("MB of environment choices of one state (--max-memory 1)"),
            std::string::npos)
      << r.properties[0].message;
}

// The explicit search with no cap but a 0.2 s deadline, which must stop it within 2 s.
static McResult check_with_short_deadline(const TestMission& m) {
  ExplicitOptions options;
  options.max_states = 0;
  options.max_memory_mb = 0;
  options.deadline = Deadline::after(0.2);
  auto start = std::chrono::steady_clock::now();
  McResult r = check_explicit(*m.model, options);
  EXPECT_LT(seconds_since(start), 2.0);
  return r;
}

TEST(McLimits, TheDeadlineStopsTheEnumerationOfOneState) {
  TestMission m = wide_mission();
  ASSERT_TRUE(m.ok);
  McResult r = check_with_short_deadline(m);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_EQ(r.properties[0].message, "timed out after 0.2 s at depth 0");
}

// One environment choice, but a Parallel of 16 leaves that may each return any status: 3^16
// answer sequences in one tick, all of them successors of the initial state.
static TestMission many_answers_mission() {
  std::string body = "<Parallel success_count=\"16\" failure_count=\"16\">";
  std::map<std::string, LeafSpec> leaves;
  for (int i = 0; i < 16; ++i) {
    body += "<X name=\"L" + std::to_string(i) + "\"/>";
    leaves["L" + std::to_string(i)] = LeafSpec{"", bt::kAnyOutcome, "", false, {}};
  }
  return TestMission(wide_policies(), body + "</Parallel>", leaves, {{"a0", Dynamics::Free}},
                     {always("ok", "true")}, no_builtins(), true);
}

TEST(McLimits, TheDeadlineStopsTheOracleAnswersOfOneTick) {
  TestMission m = many_answers_mission();
  ASSERT_TRUE(m.ok);
  McResult r = check_with_short_deadline(m);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_EQ(r.properties[0].message.rfind("timed out after 0.2 s at depth ", 0), 0u)
      << r.properties[0].message;
}

TEST(McLimits, TheMemoryCapCountsTheOracleAnswersOfOneTick) {
  TestMission m = many_answers_mission();
  ASSERT_TRUE(m.ok);
  ExplicitOptions options;
  options.max_states = 0;
  options.max_memory_mb = 8;
  McResult r = check_explicit(*m.model, options);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_NE(r.properties[0].message.find("MB of the successors of one state (--max-memory 8)"),
            std::string::npos)
      << r.properties[0].message;
}

TEST(McLimits, ADeadlineThatIsNotReachedChangesNoVerdict) {
  TestMission m(wide_policies(), R"(<X name="C"/>)",
                {{"C", LeafSpec{"", bt::kAnyOutcome, "a1", true, {}}}}, {{"a1", Dynamics::Free}},
                {always("ok", "true")}, no_builtins(), true);
  ASSERT_TRUE(m.ok);
  ExplicitOptions options;
  options.deadline = Deadline::after(60);
  McResult r = check_explicit(*m.model, options);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Holds);
  EXPECT_TRUE(r.stats.complete);
}

// SIGINT sets the flag from outside the search (pdbt's CLI does it in a signal handler).
TEST(McInterrupt, AnInterruptStopsTheExplicitSearchInsideOneStateWithUnknown) {
  TestMission m = wide_mission();
  ASSERT_TRUE(m.ok);
  std::atomic<bool> stop{false};
  ExplicitOptions options;
  options.max_states = 0;
  options.max_memory_mb = 0;
  options.deadline.interrupt = &stop;
  std::thread interrupter = interrupt_after(stop, 200);
  auto start = std::chrono::steady_clock::now();
  McResult r = check_explicit(*m.model, options);
  interrupter.join();
  EXPECT_LT(seconds_since(start), 3.0);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_EQ(r.properties[0].message, "interrupted at depth 0");
}

TEST(McInterrupt, AnInterruptStopsARunningZ3QueryWithUnknown) {
  TestMission m = wide_mission();
  ASSERT_TRUE(m.ok);
  std::atomic<bool> stop{false};
  SymbolicOptions options;
  options.engine = SymbolicEngine::Bmc;  // runs never end: it unrolls until stopped
  options.depth = 100000;
  options.timeout_ms = 0;
  options.deadline.interrupt = &stop;
  std::thread interrupter = interrupt_after(stop, 300);
  auto start = std::chrono::steady_clock::now();
  McResult r = verify_symbolic(*m.model, options);
  interrupter.join();
  EXPECT_LT(seconds_since(start), 5.0);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_EQ(r.properties[0].message.rfind("interrupted at depth ", 0), 0u)
      << r.properties[0].message;
}

// A counterexample Z3 finds in a state with 2^40 environment choices is not rebuilt by
// enumerating them: the property is unknown at once, saying why, never a bare verdict.
TEST(McLimits, AZ3CounterexampleInATooWideStateIsUnknownNotAnEndlessRebuild) {
  TestMission m = wide_mission(always("no-a0", "!a0"));
  ASSERT_TRUE(m.ok);
  SymbolicOptions options;
  options.engine = SymbolicEngine::Bmc;
  options.depth = 2;
  auto start = std::chrono::steady_clock::now();
  McResult r = verify_symbolic(*m.model, options);
  EXPECT_LT(seconds_since(start), 30.0);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_EQ(r.properties[0].message,
            "violated per Z3, but the trace cannot be rebuilt: tick 1 leaves more than 24 atoms "
            "to the environment");
}

}  // namespace pdbt::mc::test
