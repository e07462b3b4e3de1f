// The symbolic tick equals bt::Executor::step word for word: for generated trees over every
// node kind, random reachable states and every oracle answer sequence of one tick.
#include <gtest/gtest.h>

#include "random_models.hpp"
#include "symbolic_probe.hpp"

namespace pdbt::symbolic_test {
namespace {

// Walks a few random ticks from the initial state and checks every successor of the states
// passed on the way. Returns the number of successors compared.
int check_model(std::mt19937& rng, const RandomModel& m, int walk) {
  const int actions = static_cast<int>(m.policies->actions.size());
  bt::Executor executor(m.tree, actions);
  mc::SymbolicTickProbe probe(m.tree, *m.policies);
  EXPECT_EQ(probe.unsupported(), "") << m.xml;
  if (!probe.unsupported().empty()) return 0;
  logic::Evaluator evaluator(*m.policies);
  bt::TreeState state = bt::initial_state(m.tree);
  RandomOracle oracle(rng);
  int compared = 0;
  for (int step = 0; step < walk; ++step) {
    logic::Valuation facts = random_facts(rng, m.policies->atoms.size());
    auto statuses = evaluator.evaluate(facts).status;
    std::size_t seen = 0;
    bt::for_each_successor(
        executor, state, &facts, &statuses,
        [&](const bt::TreeState& next, const bt::TickResult& result,
            const std::vector<bt::OracleChoice>& choices) {
          std::string why = probe.compare(state, facts, choices, next, result);
          EXPECT_EQ(why, "") << "step " << step << "\n" << m.xml << "\n" << m.policy;
          ++compared;
          return why.empty() && ++seen < 6;
        });
    if (::testing::Test::HasFailure()) return compared;
    bt::TickResult result;
    bt::TickInput in{&facts, &statuses, &oracle};
    executor.tick(state, in, result);
    if (bt::is_completed(result.root) && rng() % 3 == 0) state = bt::initial_state(m.tree);
  }
  return compared;
}

TEST(SymbolicTick, EqualsExecutorOnGeneratedTrees) {
  std::mt19937 rng(20261214);
  ModelShape shape;
  shape.scripts = false;  // refused (RefusesTreesWithScriptsNamingTheFirstScript)
  int compared = 0;
  for (int i = 0; i < 160 && !HasFailure(); ++i) {
    RandomModel m;
    std::string why;
    ASSERT_TRUE(random_model(rng, shape, m, why)) << why;
    compared += check_model(rng, m, 5);
  }
  EXPECT_GT(compared, 900);
}

TEST(SymbolicTick, EqualsExecutorOnDeepTreesWithoutScripts) {
  std::mt19937 rng(7);
  ModelShape shape;
  shape.scripts = false;
  shape.max_depth = 5;
  shape.leaf_bias = 35;
  int compared = 0;
  for (int i = 0; i < 30 && !HasFailure(); ++i) {
    RandomModel m;
    std::string why;
    ASSERT_TRUE(random_model(rng, shape, m, why)) << why;
    compared += check_model(rng, m, 6);
  }
  EXPECT_GT(compared, 200);
}

// Leaves that set the number n0 on SUCCESS, to values that differ, so that the last SUCCESS of a
// tick must win: the symbolic tick sets n0 exactly when a SUCCESS event of such a leaf does,
// to that event's value (as the model checker reads the events).
TEST(SymbolicTick, EqualsExecutorOnTheNumbersLeavesSet) {
  std::mt19937 rng(20261218);
  ModelShape shape;
  shape.scripts = false;
  shape.numbers = 1;
  int compared = 0, trees_with_two = 0;
  for (int i = 0; i < 80 && !HasFailure(); ++i) {
    RandomModel m;
    std::string why;
    ASSERT_TRUE(random_model(rng, shape, m, why)) << why;
    int setting = 0;
    for (bt::Node& n : m.tree.nodes) {
      const bool leaf = n.kind == bt::NodeKind::Action || n.kind == bt::NodeKind::Condition;
      if (!leaf || rng() % 3 == 0) continue;
      n.leaf.sets.push_back({0, logic::Rational(static_cast<std::int64_t>(rng() % 7))});
      ++setting;
    }
    trees_with_two += setting >= 2;
    compared += check_model(rng, m, 5);
  }
  EXPECT_GT(trees_with_two, 30);
  EXPECT_GT(compared, 400);
}

// Tick mode once: the encoding unrolls tickOnce's inner root ticks and equals the executor on
// every tree with an emitter whose inner ticks Z3 bounds; a tree it cannot bound is refused,
// located at an emitter, naming the engines and the mode.
TEST(SymbolicTick, InTickModeOnceEqualsExecutorWithTheInnerTicks) {
  std::mt19937 rng(20261217);
  ModelShape shape;
  shape.scripts = false;
  int compared = 0, with_emitter = 0, refused = 0;
  for (int i = 0; i < 160 && !HasFailure(); ++i) {
    RandomModel m;
    std::string why;
    ASSERT_TRUE(random_model(rng, shape, m, why)) << why;
    bt::set_tick_mode(m.tree, bt::TickMode::Once);
    mc::SymbolicTickProbe probe(m.tree, *m.policies);
    if (const std::string& refusal = probe.unsupported(); !refusal.empty()) {
      EXPECT_EQ(refusal.rfind("random.xml:", 0), 0u) << refusal;
      EXPECT_NE(refusal.find(": tick mode once: node kind "), std::string::npos) << refusal;
      EXPECT_NE(refusal.find("symbolic engines (bmc, kind)"), std::string::npos) << refusal;
      ++refused;
      continue;
    }
    with_emitter += m.tree.wake_words;
    compared += check_model(rng, m, 5);
  }
  EXPECT_GT(compared, 300);
  EXPECT_GT(with_emitter, 20);
  EXPECT_LT(refused, with_emitter);
}

// BT.CPP's typed script values have no symbolic encoding: a tree with a script is refused,
// located at the script, naming it and the engine to use instead.
TEST(SymbolicTick, RefusesTreesWithScriptsNamingTheFirstScript) {
  std::mt19937 rng(20261214);
  ModelShape shape;
  int refused = 0;
  for (int i = 0; i < 40 && !HasFailure(); ++i) {
    RandomModel m;
    std::string why;
    ASSERT_TRUE(random_model(rng, shape, m, why)) << why;
    mc::SymbolicTickProbe probe(m.tree, *m.policies);
    if (m.tree.scripts.empty()) {
      EXPECT_EQ(probe.unsupported(), "") << m.xml;
      continue;
    }
    const std::string& message = probe.unsupported();
    EXPECT_NE(message.find("script '" + m.tree.scripts[0].text + "'"), std::string::npos)
        << message;
    EXPECT_NE(message.find("--engine explicit"), std::string::npos) << message;
    EXPECT_NE(message.find(":" + std::to_string(m.tree.scripts[0].location.line) + ":"),
              std::string::npos)
        << message;
    ++refused;
  }
  EXPECT_GT(refused, 10);
}

}  // namespace
}  // namespace pdbt::symbolic_test
