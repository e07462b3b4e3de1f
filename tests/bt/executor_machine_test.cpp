// The executor's tick machine (bt/src/executor_context.hpp) keeps its frame stack in a buffer
// reused across ticks of a thread; a tick started from inside an oracle callback must not
// clobber the tick that is asking.
#include "harness.hpp"

namespace pdbt::bt::test {
namespace {

class NestedOracle final : public Oracle {
 public:
  explicit NestedOracle(Harness& inner) : inner_(inner) {}
  Status leaf_outcome(int, StatusMask) override {
    ++questions;
    inner_.tick();  // a whole tick of another tree, from inside this tick
    return Status::Success;
  }
  bool gate_open(int) override { return true; }
  int questions = 0;

 private:
  Harness& inner_;
};

TEST(Executor, TickStartedInsideAnOracleCallbackLeavesTheAskingTickIntact) {
  Harness inner(
      "<Sequence name=\"i\"><Action ID=\"A\" name=\"a\"/>"
      "<Action ID=\"B\" name=\"b\"/></Sequence>");
  inner.set("a", Status::Running);
  Harness outer(
      "<Sequence name=\"s\"><Action ID=\"X\" name=\"x\"/><Action ID=\"Y\" name=\"y\"/>"
      "<Action ID=\"Z\" name=\"z\"/></Sequence>");
  NestedOracle nested(inner);
  TickInput in{nullptr, nullptr, &nested};
  outer.executor.tick(outer.state, in, outer.result);
  ASSERT_TRUE(outer.result.ok()) << outer.result.error;
  EXPECT_EQ(outer.result.root, Status::Success);
  EXPECT_EQ(nested.questions, 3);
  ASSERT_EQ(outer.result.events.size(), 4u);  // x, y, z, then the sequence
  EXPECT_EQ(outer.result.events.back().node, outer.id("s"));
  EXPECT_EQ(inner.result.root, Status::Running);
  EXPECT_EQ(inner.returned("a"), Status::Running);
}

}  // namespace
}  // namespace pdbt::bt::test
