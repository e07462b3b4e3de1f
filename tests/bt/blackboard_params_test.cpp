// Parameters BT.CPP reads from the blackboard on every tick: RunOnce's then_skip, Repeat's
// num_cycles and RetryUntilSuccessful's num_attempts given as {key}.
#include "harness.hpp"

namespace pdbt::bt::test {
namespace {

TEST(RunOnce, ReadsThenSkipFromTheBlackboardOnEveryTick) {
  Harness h(
      "<Sequence><Script code=\"t := false\"/><RunOnce then_skip=\"{t}\"><A name=\"a\"/>"
      "</RunOnce></Sequence>");
  h.set("a", F);
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(h.tick(), F);  // then_skip false: the remembered FAILURE
  EXPECT_EQ(h.ticks("a"), 0);
}

TEST(RunOnce, KeepsTheDefaultWhenThenSkipNamesNothing) {
  Harness h(
      "<Sequence><RunOnce then_skip=\"{nothing}\"><A name=\"a\"/></RunOnce><A name=\"b\"/>"
      "</Sequence>");
  h.set("a", F);
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(h.tick(), S);  // skipped (the default), so the Sequence goes on to b
  EXPECT_EQ(h.ticks("b"), 1);
}

TEST(RetryUntilSuccessful, ReadsNumAttemptsFromAMissionVariable) {
  BuildOptions options;
  options.root_keys = {{"num_locs", 2}};
  Harness h(
      "<RetryUntilSuccessful num_attempts=\"{num_locs}\"><A name=\"a\"/>"
      "</RetryUntilSuccessful>",
      4, options);
  h.set("a", F);
  EXPECT_EQ(h.tick(), R);  // first attempt failed: yields
  EXPECT_EQ(h.tick(), F);  // the second was the last
}

TEST(Repeat, ReadsNumCyclesFromAScriptVariable) {
  Harness h(
      "<Sequence><Script code=\"n := 2.0\"/><Repeat num_cycles=\"{n}\"><A name=\"a\"/>"
      "</Repeat></Sequence>");
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.tick(), S);
}

TEST(Repeat, ThrowsWhenNumCyclesNamesAMissingEntry) {
  Harness h("<Repeat num_cycles=\"{n}\"><A/></Repeat>");
  TickInput in{nullptr, nullptr, &h.oracle};
  h.executor.tick(h.state, in, h.result);
  EXPECT_NE(h.result.error.find("Missing parameter [num_cycles]"), std::string::npos)
      << h.result.error;
}

}  // namespace
}  // namespace pdbt::bt::test
