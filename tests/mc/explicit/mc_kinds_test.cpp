// The abstraction per node kind and per environment dynamics: verdicts the semantics fix, and
// agreement of every model successor with a direct executor tick for the same choices.
#include <set>

#include "mc_fixture.hpp"

namespace pdbt::mc::test {
namespace {

const char* kPolicies = R"(
atoms { a, b, done }
actions { move, talk }
policy StopMove: a -> F move;
policy Talk: b -> O talk;
)";

const std::map<std::string, Dynamics> kFree = {{"a", Dynamics::Free}, {"b", Dynamics::Free}};

LeafSpec act(std::string action, bt::StatusMask outcomes = bt::kAnyOutcome) {
  LeafSpec s;
  s.performs = std::move(action);
  s.outcomes = outcomes;
  return s;
}
LeafSpec cond(std::string atom) {
  LeafSpec s;
  s.reads = std::move(atom);
  return s;
}
constexpr bt::StatusMask kSF = bt::mask_of(bt::Status::Success) | bt::mask_of(bt::Status::Failure);
constexpr bt::StatusMask kRS = bt::mask_of(bt::Status::Running) | bt::mask_of(bt::Status::Success);

Verdict verdict(const TestMission& m, const std::string& property, int* ticks = nullptr) {
  McResult r = check_explicit(*m.model);
  const PropertyResult& p = r.properties[static_cast<std::size_t>(m.property(property))];
  if (ticks) *ticks = p.trace ? static_cast<int>(p.trace->steps.size()) : 0;
  if (p.trace) {
    EXPECT_NE(replay_trace(*m.model, *p.trace, m.property(property)), bt::TickOutcome::None)
        << property << ": the trace does not reproduce through the executor";
  }
  return p.verdict;
}

// Every successor the model enumerates equals the executor's tick for the same facts,
// statuses and oracle answers (the abstraction agrees with bt/ by test, not only by sharing).
void expect_agreement(const TestMission& m) {
  std::vector<std::vector<std::int32_t>> frontier{m.model->initial_state()};
  std::set<std::vector<std::int32_t>> seen(frontier.begin(), frontier.end());
  const int tree_words = m.model->layout().tree_words;
  for (int depth = 0; depth < 4 && !frontier.empty(); ++depth) {
    std::vector<std::vector<std::int32_t>> next_frontier;
    for (const auto& state : frontier) {
      m.model->for_each_transition(state, [&](const McTransition& t) {
        std::vector<bool> facts = m.model->facts_of(t.valuation);
        std::vector<logic::ActionStatus> statuses =
            logic::Evaluator(m.policies).evaluate(facts).status;
        EXPECT_EQ(statuses, t.situation->statuses);
        struct Replay : bt::Oracle {
          const std::vector<bt::OracleChoice>* c;
          std::size_t i = 0;
          bt::Status leaf_outcome(int, bt::StatusMask) override { return (*c)[i++].outcome; }
          bool gate_open(int) override { return (*c)[i++].open; }
        } oracle;
        oracle.c = t.choices;
        bt::TreeState ts;
        ts.words.assign(state.begin(), state.begin() + tree_words);
        bt::TickResult r;
        bt::TickInput in{&facts, &statuses, &oracle};
        m.model->executor().tick(ts, in, r);
        EXPECT_EQ(r.root, t.root);
        EXPECT_EQ(oracle.i, t.choices->size());
        if (t.next) {
          EXPECT_TRUE(std::equal(ts.words.begin(), ts.words.end(), t.next->begin()));
          if (seen.insert(*t.next).second) next_frontier.push_back(*t.next);
        }
        return true;
      });
    }
    frontier = std::move(next_frontier);
  }
}

TEST(McSequence, NeverTicksTheNextChildAfterAFailure) {
  TestMission m(kPolicies, R"(<Sequence name="S"><X name="A"/><X name="B"/></Sequence>)",
                {{"A", act("move", kSF)}, {"B", act("talk")}}, kFree,
                {always("no-b-after-a-fails", "status(A) == FAILURE -> status(B) == IDLE"),
                 reachable("b-runs", "status(B) == RUNNING")},
                no_builtins());
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(verdict(m, "no-b-after-a-fails"), Verdict::Holds);
  EXPECT_EQ(verdict(m, "b-runs"), Verdict::Holds);
  expect_agreement(m);
}

TEST(McFallback, TicksTheNextChildOnlyAfterAFailure) {
  TestMission m(kPolicies, R"(<Fallback name="F"><X name="A"/><X name="B"/></Fallback>)",
                {{"A", act("move")}, {"B", act("talk", kSF)}}, kFree,
                {always("b-only-after-a-fails", "status(B) != IDLE -> status(A) == FAILURE"),
                 reachable("fails", "status(root) == FAILURE")},
                no_builtins());
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(verdict(m, "b-only-after-a-fails"), Verdict::Holds);
  int ticks = 0;
  EXPECT_EQ(verdict(m, "fails", &ticks), Verdict::Holds);
  EXPECT_EQ(ticks, 1);
  expect_agreement(m);
}

TEST(McReactiveSequence, HaltsTheRunningActionWhenItsConditionFails) {
  const char* reactive = R"(<ReactiveSequence><X name="C"/><X name="A"/></ReactiveSequence>)";
  const char* plain = R"(<Sequence><X name="C"/><X name="A"/></Sequence>)";
  for (const char* body : {reactive, plain}) {
    TestMission m(kPolicies, body, {{"C", cond("b")}, {"A", act("move", kRS)}}, kFree,
                  {always("moves-only-while-b", "executing(move) -> b")}, no_builtins());
    ASSERT_TRUE(m.ok);
    int ticks = 0;
    EXPECT_EQ(verdict(m, "moves-only-while-b", &ticks),
              body == reactive ? Verdict::Holds : Verdict::Violated);
    // b at tick 1 starts A; !b at tick 2, A still runs.
    if (body == plain) {
      EXPECT_EQ(ticks, 2);
    }
    expect_agreement(m);
  }
}

TEST(McSequenceWithMemory, DoesNotReTickASucceededChild) {
  TestMission m(kPolicies, R"(<SequenceWithMemory><X name="A"/><X name="B"/></SequenceWithMemory>)",
                {{"A", act("move", kSF)}, {"B", act("talk")}}, kFree,
                {always("a-once",
                        "!(status(A) == SUCCESS & status(B) == RUNNING & ticks > 1 & "
                        "executing(move))")},
                no_builtins());
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(verdict(m, "a-once"), Verdict::Holds);
  expect_agreement(m);
}

TEST(McInverter, SwapsSuccessAndFailure) {
  TestMission m(kPolicies, R"(<Inverter name="I"><X name="A"/></Inverter>)", {{"A", act("move")}},
                kFree,
                {always("swap",
                        "(status(I) == SUCCESS <-> status(A) == FAILURE) & "
                        "(status(I) == RUNNING <-> status(A) == RUNNING)")},
                no_builtins());
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(verdict(m, "swap"), Verdict::Holds);
  expect_agreement(m);
}

TEST(McForceSuccess, NeverFails) {
  TestMission m(kPolicies, R"(<ForceSuccess><X name="A"/></ForceSuccess>)",
                {{"A", act("move", kSF)}}, kFree, {reachable("fails", "status(root) == FAILURE")},
                no_builtins());
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(verdict(m, "fails"), Verdict::Violated);  // unreachable
}

TEST(McRetry, FailsOnlyAfterEveryAttemptFailed) {
  TestMission m(kPolicies,
                R"(<RetryUntilSuccessful num_attempts="3"><X name="A"/></RetryUntilSuccessful>)",
                {{"A", act("move", kSF)}}, kFree, {reachable("fails", "status(root) == FAILURE")},
                no_builtins());
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(verdict(m, "fails"), Verdict::Holds);
  expect_agreement(m);
}

TEST(McGate, GatedActionNeverExecutesWhileForbiddenButUngatedDoes) {
  for (bool gated : {true, false}) {
    LeafSpec a = act("move", kRS);
    a.gated = gated;
    TestMission m(kPolicies, R"(<Sequence><X name="A"/></Sequence>)", {{"A", a}}, kFree, {});
    ASSERT_TRUE(m.ok);
    int ticks = 0;
    EXPECT_EQ(verdict(m, "prohibition-respected", &ticks),
              gated ? Verdict::Holds : Verdict::Violated);
    if (!gated) {
      EXPECT_EQ(ticks, 1);
    }
    expect_agreement(m);
  }
}

TEST(McObligation, UndischargedObligationIsFoundWithTheShortestTrace) {
  // Talking happens only in the fallback's second branch, after `move` failed.
  TestMission m(kPolicies, R"(<Fallback><X name="A"/><X name="T"/></Fallback>)",
                {{"A", act("move", bt::mask_of(bt::Status::Running))}, {"T", act("talk", kRS)}},
                kFree, {respond("talk-within-1", "b", "executing(talk)", 1)},
                {false, true, false, false, 2});
  ASSERT_TRUE(m.ok);
  int ticks = 0;
  EXPECT_EQ(verdict(m, "talk-within-1", &ticks), Verdict::Violated);
  EXPECT_EQ(ticks, 2);  // b at tick 1; A runs forever, so T is never ticked
  EXPECT_EQ(verdict(m, "obligation-discharged(talk)", &ticks), Verdict::Violated);
  EXPECT_EQ(ticks, 3);  // deadline 2: ticks 1..3
}

TEST(McDynamics, StickyFactsStayTrueFixedFactsKeepTheirValueNeverFactsStayFalse) {
  // C reads a; A succeeds and sets `done` (from the next tick on). The run repeats.
  LeafSpec a = act("talk", bt::mask_of(bt::Status::Success));
  a.effects = {{"done", true}};
  for (Dynamics d : {Dynamics::Sticky, Dynamics::Fixed, Dynamics::Free, Dynamics::Never}) {
    TestMission m(kPolicies, R"(<Sequence><X name="C"/><X name="A"/></Sequence>)",
                  {{"C", cond("a")}, {"A", a}}, {{"a", d}},
                  {reachable("a-at-all", "a"), reachable("a-then-not-a", "done & !a"),
                   reachable("not-a-then-a", "a & ticks == 2 & !done")},
                  no_builtins(), true);
    ASSERT_TRUE(m.ok);
    const bool never = d == Dynamics::Never, free = d == Dynamics::Free;
    EXPECT_EQ(verdict(m, "a-at-all"), never ? Verdict::Violated : Verdict::Holds) << to_string(d);
    EXPECT_EQ(verdict(m, "a-then-not-a"), free ? Verdict::Holds : Verdict::Violated)
        << to_string(d);
    EXPECT_EQ(verdict(m, "not-a-then-a"),
              free || d == Dynamics::Sticky ? Verdict::Holds : Verdict::Violated)
        << to_string(d);
    expect_agreement(m);
  }
}

TEST(McEffects, SuccessSetsAPersistentFactFromTheNextTickOn) {
  LeafSpec a = act("move", kRS);
  a.effects = {{"done", true}};
  TestMission m(kPolicies, R"(<Sequence><X name="A"/><X name="B"/></Sequence>)",
                {{"A", a}, {"B", act("talk", kRS)}}, kFree,
                {always("done-after-a", "status(B) == RUNNING & ticks == 1 -> !done"),
                 reachable("done", "done"), always("done-only-later", "done -> ticks > 1")},
                no_builtins());
  ASSERT_TRUE(m.ok);
  int ticks = 0;
  EXPECT_EQ(verdict(m, "done", &ticks), Verdict::Holds);
  EXPECT_EQ(ticks, 2);
  EXPECT_EQ(verdict(m, "done-after-a"), Verdict::Holds);
  EXPECT_EQ(verdict(m, "done-only-later"), Verdict::Holds);
  expect_agreement(m);
}

TEST(McRun, EndsWhenTheRootCompletesUnlessTheMissionRepeats) {
  for (bool repeat : {false, true}) {
    TestMission m(kPolicies, R"(<Sequence><X name="A"/></Sequence>)", {{"A", act("move", kSF)}},
                  kFree, {reachable("tick-3", "ticks == 3")}, no_builtins(), repeat);
    ASSERT_TRUE(m.ok);
    EXPECT_EQ(verdict(m, "tick-3"), repeat ? Verdict::Holds : Verdict::Violated);
  }
}

TEST(McExplicit, StateCapGivesUnknownWithAClearMessage) {
  TestMission m(kPolicies, R"(<Sequence><X name="A"/><X name="B"/></Sequence>)",
                {{"A", act("move")}, {"B", act("talk")}}, kFree, {always("never", "true")},
                no_builtins(), true);
  ASSERT_TRUE(m.ok);
  ExplicitOptions options;
  options.max_states = 2;
  McResult r = check_explicit(*m.model, options);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Unknown);
  EXPECT_NE(r.properties[0].message.find("--max-states 2"), std::string::npos);
}

TEST(McExplicit, DepthBoundSaysHoldsUpToN) {
  TestMission m(kPolicies, R"(<Sequence><X name="A"/></Sequence>)", {{"A", act("move")}}, kFree,
                {always("late", "ticks < 5")}, no_builtins(), true);
  ASSERT_TRUE(m.ok);
  ExplicitOptions options;
  options.max_depth = 3;
  McResult r = check_explicit(*m.model, options);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Holds);
  EXPECT_EQ(r.properties[0].bound, 3);
  options.max_depth = 5;
  EXPECT_EQ(check_explicit(*m.model, options).properties[0].verdict, Verdict::Violated);
}

}  // namespace
}  // namespace pdbt::mc::test
