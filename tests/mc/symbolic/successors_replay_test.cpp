// for_each_successor branches the tick machine at each oracle question instead of replaying
// the tick. Held here against the plain Executor::tick driven by an oracle that replays the
// recorded answers: every successor must be exactly that tick, and the answer sequences must
// be distinct, in depth-first order and complete (every alternative answer of every question
// on every branch is enumerated).
#include <gtest/gtest.h>

#include <set>

#include "random_models.hpp"

namespace pdbt::symbolic_test {
namespace {

// Answers from a recorded sequence; notes any question that differs from the recording.
class ScriptedOracle final : public bt::Oracle {
 public:
  explicit ScriptedOracle(const std::vector<bt::OracleChoice>& script) : script_(script) {}
  bt::Status leaf_outcome(int node, bt::StatusMask allowed) override {
    const bt::OracleChoice* c = next(node, false);
    if (!c) return bt::Status::Failure;
    if (!bt::contains(allowed, c->outcome)) mismatch = true;
    return c->outcome;
  }
  bool gate_open(int node) override {
    const bt::OracleChoice* c = next(node, true);
    return c && c->open;
  }
  bool consumed() const { return at_ == script_.size(); }
  bool mismatch = false;

 private:
  const bt::OracleChoice* next(int node, bool gate) {
    if (at_ == script_.size() || script_[at_].node != node || script_[at_].gate != gate) {
      mismatch = true;
      return nullptr;
    }
    return &script_[at_++];
  }
  const std::vector<bt::OracleChoice>& script_;
  std::size_t at_ = 0;
};

// The option index of an answer in for_each_successor's order (RUNNING < SUCCESS < FAILURE
// among the leaf's allowed outcomes; closed < open).
int option_of(const bt::Tree& tree, const bt::OracleChoice& c) {
  if (c.gate) return c.open ? 1 : 0;
  const bt::StatusMask allowed = tree.nodes[static_cast<std::size_t>(c.node)].leaf.outcomes;
  int index = 0;
  for (bt::Status s : {bt::Status::Running, bt::Status::Success, bt::Status::Failure}) {
    if (s == c.outcome) return index;
    index += bt::contains(allowed, s);
  }
  return -1;
}

std::vector<int> options_of(const bt::Tree& tree, const std::vector<bt::OracleChoice>& choices) {
  std::vector<int> out;
  for (const auto& c : choices) out.push_back(option_of(tree, c));
  return out;
}

struct Compared {
  int successors = 0;
  int branching = 0;  // successors of ticks with at least two answer sequences
};

void check_state(const RandomModel& m, const bt::Executor& executor, const bt::TreeState& state,
                 const logic::Valuation& facts, const std::vector<logic::ActionStatus>& statuses,
                 Compared& compared) {
  std::vector<std::vector<int>> sequences;
  bt::for_each_successor(executor, state, &facts, &statuses,
                         [&](const bt::TreeState& next, const bt::TickResult& r,
                             const std::vector<bt::OracleChoice>& choices) {
                           ScriptedOracle oracle(choices);
                           bt::TickResult expected;
                           bt::TreeState replayed = state;
                           bt::TickInput in{&facts, &statuses, &oracle};
                           executor.tick(replayed, in, expected);
                           EXPECT_FALSE(oracle.mismatch) << m.xml;
                           EXPECT_TRUE(oracle.consumed()) << m.xml;
                           EXPECT_EQ(next, replayed) << m.xml;
                           EXPECT_EQ(r.root, expected.root);
                           EXPECT_EQ(r.root_ticks, expected.root_ticks);
                           EXPECT_EQ(r.returned, expected.returned);
                           EXPECT_EQ(r.halted, expected.halted);
                           EXPECT_EQ(r.gated, expected.gated);
                           EXPECT_EQ(r.executed, expected.executed);
                           EXPECT_EQ(r.executing, expected.executing);
                           EXPECT_EQ(r.next_facts, expected.next_facts);
                           EXPECT_EQ(r.error, expected.error);
                           EXPECT_EQ(r.events.size(), expected.events.size());
                           for (std::size_t e = 0;
                                e < r.events.size() && e < expected.events.size(); ++e) {
                             EXPECT_EQ(r.events[e].node, expected.events[e].node);
                             EXPECT_EQ(r.events[e].status, expected.events[e].status);
                           }
                           sequences.push_back(options_of(m.tree, choices));
                           ++compared.successors;
                           return !::testing::Test::HasFailure();
                         });
  if (::testing::Test::HasFailure()) return;
  if (sequences.size() > 1) compared.branching += static_cast<int>(sequences.size());
  // Depth-first order is lexicographic order of the option indices; strictly so: distinct.
  for (std::size_t i = 1; i < sequences.size(); ++i)
    EXPECT_LT(sequences[i - 1], sequences[i]) << m.xml;
  // Completeness: a sequence that answered option k > 0 at a question has a sibling that
  // answered k - 1 there (the same prefix), so every option down to 0 was explored.
  std::set<std::vector<int>> prefixes;
  for (const auto& s : sequences) {
    for (std::size_t j = 0; j <= s.size(); ++j) prefixes.insert({s.begin(), s.begin() + j});
  }
  for (const auto& s : sequences) {
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (s[j] == 0) continue;
      std::vector<int> sibling(s.begin(), s.begin() + j + 1);
      --sibling.back();
      EXPECT_TRUE(prefixes.count(sibling)) << m.xml;
    }
  }
}

// Both tick modes: in mode once the machine continues into tickOnce's inner ticks. Mode once
// draws bounded loops only: a Repeat num_cycles="-1" over a leaf that may succeed at once wakes
// the tree after every cycle, and its tick has one successor per cycle count up to the
// non-termination ceiling (2^20 returns), too many to replay here.
Compared check_generated_trees(bt::TickMode mode) {
  std::mt19937 rng(20261216);
  ModelShape shape;
  shape.bounded = mode == bt::TickMode::Once;
  Compared compared;
  for (int i = 0; i < 600 && !::testing::Test::HasFailure(); ++i) {
    RandomModel m;
    std::string why;
    EXPECT_TRUE(random_model(rng, shape, m, why)) << why;
    if (!why.empty()) break;
    bt::set_tick_mode(m.tree, mode);
    const int actions = static_cast<int>(m.policies->actions.size());
    bt::Executor executor(m.tree, actions);
    logic::Evaluator evaluator(*m.policies);
    bt::TreeState state = bt::initial_state(m.tree);
    RandomOracle oracle(rng);
    for (int step = 0; step < 8 && !::testing::Test::HasFailure(); ++step) {
      logic::Valuation facts = random_facts(rng, m.policies->atoms.size());
      auto statuses = evaluator.evaluate(facts).status;
      check_state(m, executor, state, facts, statuses, compared);
      bt::TickResult result;
      bt::TickInput in{&facts, &statuses, &oracle};
      executor.tick(state, in, result);
      if (bt::is_completed(result.root) && rng() % 3 == 0) state = bt::initial_state(m.tree);
    }
  }
  return compared;
}

TEST(Successors, EachEqualsATickReplayingItsAnswersOnGeneratedTrees) {
  Compared compared = check_generated_trees(bt::TickMode::ExactlyOnce);
  EXPECT_GT(compared.successors, 5000);
  EXPECT_GT(compared.branching, 1000);
}

TEST(Successors, EachEqualsATickReplayingItsAnswersInTickModeOnce) {
  Compared compared = check_generated_trees(bt::TickMode::Once);
  EXPECT_GT(compared.successors, 5000);
  EXPECT_GT(compared.branching, 1000);
}

}  // namespace
}  // namespace pdbt::symbolic_test
