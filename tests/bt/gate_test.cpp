// The policy gate (thesis 4.3): a gated action node performing a forbidden action
// fails without executing, on every tick, also while RUNNING.
#include "harness.hpp"

namespace pdbt::bt::test {
namespace {

using logic::ActionStatus;

struct Gate : ::testing::Test {
  Harness h{"<Sequence><Move name=\"move\"/><Talk name=\"talk\"/></Sequence>"};
  void SetUp() override {
    h.tree.nodes[static_cast<std::size_t>(h.id("move"))].leaf.performs = 0;
    h.tree.nodes[static_cast<std::size_t>(h.id("talk"))].leaf.performs = 1;
    h.statuses = {ActionStatus::Permitted, ActionStatus::Unregulated, ActionStatus::Unregulated};
  }
};

TEST_F(Gate, ForbiddenActionFailsWithoutExecuting) {
  h.statuses[0] = ActionStatus::Forbidden;
  EXPECT_EQ(h.tick(), F);
  EXPECT_EQ(h.returned("move"), F);
  EXPECT_TRUE(h.result.executed.empty());
  EXPECT_EQ(h.result.executing[0], 0);
  EXPECT_EQ(h.result.gated, std::vector<int>{h.id("move")});
}

TEST_F(Gate, ConflictGatesLikeForbidden) {
  h.statuses[0] = ActionStatus::Conflict;
  EXPECT_EQ(h.tick(), F);
}

TEST_F(Gate, PermittedObligedAndUnregulatedRun) {
  for (auto s : {ActionStatus::Permitted, ActionStatus::Obliged, ActionStatus::Unregulated}) {
    h.statuses[0] = s;
    EXPECT_EQ(h.tick(), S);
    EXPECT_EQ(h.result.executing[0], 1);
  }
}

TEST_F(Gate, RunningActionIsHaltedWhenItBecomesForbidden) {
  h.set("move", R);
  EXPECT_EQ(h.tick(), R);
  EXPECT_EQ(h.result.executing[0], 1);
  h.statuses[0] = ActionStatus::Forbidden;
  EXPECT_EQ(h.tick(), F);
  EXPECT_TRUE(h.halted("move"));
  EXPECT_EQ(h.stored("move"), Status::Idle);
}

TEST_F(Gate, UngatedBindingBypassesThePolicies) {
  h.tree.nodes[static_cast<std::size_t>(h.id("move"))].leaf.gated = false;
  h.statuses[0] = ActionStatus::Forbidden;
  EXPECT_EQ(h.tick(), S);
  EXPECT_EQ(h.result.executing[0], 1);
}

TEST_F(Gate, GateIsCheckedAfterPreConditions) {
  h.tree = tree_from(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Move name=\"move\" "
      "_successIf=\"true\"/></BehaviorTree></root>");
  h.tree.nodes[0].leaf.performs = 0;
  h.statuses[0] = ActionStatus::Forbidden;
  EXPECT_EQ(h.tick(), S);  // _successIf short-circuits before the gate, as in BT.CPP
  EXPECT_TRUE(h.result.gated.empty());
}

TEST_F(Gate, EffectsApplyOnlyOnSuccessAndFromTheNextTick) {
  auto& leaf = h.tree.nodes[static_cast<std::size_t>(h.id("move"))].leaf;
  leaf.effects.push_back({Effect::Atom, 0, 1});
  h.facts = {false};
  h.set("move", R);
  h.tick();
  EXPECT_FALSE(h.result.next_facts[0]);
  h.set("move", S);
  h.tick();
  EXPECT_TRUE(h.result.next_facts[0]);
  EXPECT_FALSE(h.facts[0]);  // the input facts are not changed
}

TEST(Successors, EnumeratesEveryLeafOutcomeSequence) {
  auto tree = tree_from(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Sequence><A name=\"a\"/><A "
      "name=\"b\"/></Sequence></BehaviorTree></root>");
  Executor ex(tree);
  std::vector<Status> roots;
  auto n = for_each_successor(
      ex, initial_state(tree), nullptr, nullptr,
      [&](const TreeState&, const TickResult& r, const std::vector<OracleChoice>&) {
        roots.push_back(r.root);
        return true;
      });
  // a RUNNING; a SUCCESS then b RUNNING/SUCCESS/FAILURE; a FAILURE.
  EXPECT_EQ(n, 5u);
  EXPECT_EQ(roots, (std::vector<Status>{R, R, S, F, F}));
}

TEST(Successors, AgreeWithDirectTicksForTheSameChoices) {
  auto tree = tree_from(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><ReactiveFallback><A name=\"a\"/><Parallel "
      "success_count=\"1\"><A name=\"b\"/><A "
      "name=\"c\"/></Parallel></ReactiveFallback></BehaviorTree></root>");
  Executor ex(tree);
  TreeState start = initial_state(tree);
  for_each_successor(
      ex, start, nullptr, nullptr,
      [&](const TreeState& next, const TickResult& r, const std::vector<OracleChoice>& choices) {
        TableOracle o;
        o.tree = &tree;
        for (const auto& c : choices)
          o.outcome[tree.nodes[static_cast<std::size_t>(c.node)].name] = c.outcome;
        TreeState again = start;
        TickResult r2;
        ex.tick(again, {nullptr, nullptr, &o}, r2);
        EXPECT_EQ(again, next);
        EXPECT_EQ(r2.root, r.root);
        return true;
      });
}

}  // namespace
}  // namespace pdbt::bt::test
