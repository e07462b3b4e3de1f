// All engines give the same verdicts on generated missions: a brute-force reference (BFS over
// the executor's ticks for every environment choice and oracle answer, written here
// independently of McModel), the explicit engine, BMC to a depth covering the reference's
// diameter, k-induction and PDR. Shortest counterexamples have the same length everywhere; every
// symbolic trace was replayed through the executor by the engine itself. The portfolio (engine
// auto) gives what the explicit engine alone gives, also when its explicit leg is starved and
// the symbolic legs decide.
#include <gtest/gtest.h>

#include <map>

#include "pdbt/bt/dynamics.hpp"
#include "pdbt/bt/number_dynamics.hpp"
#include "pdbt/bt/property_monitor.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/number_regions.hpp"
#include "pdbt/mc/portfolio.hpp"
#include "pdbt/mc/symbolic.hpp"
#include "random_models.hpp"
#include "reference_view.hpp"

namespace pdbt::symbolic_test {
namespace {

using mc::Verdict;

struct RandomMission {
  RandomModel model;
  bt::PropertySet properties;
  mc::McSpec spec;
};

// With `numbers`, that many comparisons of two numbers among the policies' leaves; the spec then
// reads them through their regions' constraints (mc/number_regions.hpp), as spec_of does.
// A held n0 (bt/number_dynamics.hpp): a drop within [0, 2], an initial interval inside [0, 6],
// leaves that set it, conditions that read and properties that compare it.
void hold_n0(std::mt19937& rng, RandomMission& m, std::vector<bt::PropertySource>& sources) {
  logic::PolicySet& set = *m.model.policies;
  bt::NumberDynamics held;
  held.free = false;
  held.drop_min = static_cast<std::int64_t>(rng() % 2);
  held.drop_max = held.drop_min + logic::Rational(static_cast<std::int64_t>(rng() % 2));
  held.initial_min = static_cast<std::int64_t>(rng() % 7);
  held.initial_max = held.initial_min + logic::Rational(static_cast<std::int64_t>(rng() % 3));
  if (logic::Rational(6) < held.initial_max) held.initial_max = 6;
  m.spec.numbers.assign(set.numbers.size(), bt::NumberDynamics{});
  m.spec.numbers[0] = held;
  const char* ops[] = {"<", "<=", ">", ">=", "==", "!="};
  const std::string read = std::string("n0 ") + ops[rng() % 6] + " " + std::to_string(rng() % 7);
  const std::string compared =
      "n0 " + std::string(ops[rng() % 6]) + " " + std::to_string(rng() % 7);
  auto atom = logic::add_comparison_atom(set, read, {});
  auto property_atom = logic::add_comparison_atom(set, compared, {});
  for (bt::Node& n : m.model.tree.nodes) {
    if (n.kind == bt::NodeKind::Condition && rng() % 2 == 0) n.leaf.reads = *atom.value;
    if (n.kind == bt::NodeKind::Action && rng() % 3 == 0)
      n.leaf.sets.push_back({0, logic::Rational(static_cast<std::int64_t>(rng() % 7))});
  }
  auto add = [&](const char* name, bt::PropertyForm form, std::string f) {
    bt::PropertySource source;
    source.name = name;
    source.form = form;
    source.formula = std::move(f);
    sources.push_back(source);
  };
  (void)property_atom;
  add("n0-compared", bt::PropertyForm::Always, compared + " | executing(x0)");
  add("n0-reached", bt::PropertyForm::Reachable, compared + " & status(root) != RUNNING");
}

bool random_mission(std::mt19937& rng, RandomMission& m, std::string& why, int numbers = 0,
                    bool held = false) {
  ModelShape shape;
  shape.atoms = (numbers > 0 ? 1 : 2) + static_cast<int>(rng() % 2);
  shape.numbers = numbers;
  shape.actions = 2;
  shape.policies = 2 + static_cast<int>(rng() % 2);
  shape.max_depth = 2;
  shape.scripts = false;
  shape.bounded = true;
  if (!random_model(rng, shape, m.model, why)) return false;
  const logic::PolicySet& set = *m.model.policies;
  bt::PropertyScope scope;
  scope.policies = &set;
  scope.tree = &m.model.tree;
  std::vector<bt::PropertySource> sources;
  auto add = [&](const char* name, bt::PropertyForm form, std::string f, std::string q = "",
                 int within = 0) {
    bt::PropertySource s;
    s.name = name;
    s.form = form;
    s.formula = std::move(f);
    s.response = std::move(q);
    s.within = within;
    sources.push_back(s);
  };
  std::string a = "a" + std::to_string(rng() % static_cast<unsigned>(shape.atoms));
  add("never-x0-when", bt::PropertyForm::Always, "!(" + a + " & executing(x0))");
  add("root-succeeds", bt::PropertyForm::Reachable, "status(root) == SUCCESS");
  add("x1-while-forbidden", bt::PropertyForm::Reachable, "executing(x1) & forbidden(x1)");
  add("answer", bt::PropertyForm::Respond, "a0", "executing(x1) | !a0",
      static_cast<int>(rng() % 3));
  add("late", bt::PropertyForm::Always, "ticks <= 3 | status(root) != RUNNING");
  if (held) hold_n0(rng, m, sources);
  bt::BuiltinSelection builtins;
  builtins.obligation_deadline = 1 + static_cast<int>(rng() % 2);
  auto props = bt::compile_properties(sources, scope, builtins);
  if (!props.ok()) {
    why = "properties do not compile";
    for (const auto& d : props.diagnostics) why += "\n" + logic::format(d);
    return false;
  }
  m.properties = *props.value;
  m.spec.tree = &m.model.tree;
  m.spec.policies = &set;
  m.spec.properties = &m.properties;
  m.spec.repeat = rng() % 3 == 0;
  for (std::size_t i = 0; i < set.atoms.size(); ++i)
    m.spec.dynamics.push_back(static_cast<mc::Dynamics>(rng() % 5));
  for (const auto& c : set.comparisons)  // numbers are free: any value of the range each tick
    m.spec.dynamics[static_cast<std::size_t>(c.atom)] = mc::Dynamics::Free;
  mc::add_number_regions(m.spec);
  return true;
}

// --- The brute-force reference ------------------------------------------------------------

struct Reference {
  bool complete = true;
  int diameter = 0;             // ticks of the longest shortest path to a state
  std::vector<int> first_tick;  // per property: first tick it is hit (violated / witnessed), 0
};

// Some values of the numbers give the comparison atoms these values: n0 over its integers, n1
// over the quarters of its range, which hold a point of every region of constants k / 2.
// A held n0 (`held` >= 0) takes that value only.
bool numbers_allow(const logic::PolicySet& set, const logic::Valuation& facts, int held = -1) {
  if (set.comparisons.empty()) return true;
  std::vector<logic::Rational> values(set.numbers.size());
  for (int n0 = held < 0 ? 0 : held; n0 <= (held < 0 ? 6 : held); ++n0) {
    for (int q = 0; q <= 12; ++q) {
      values[0] = logic::Rational(n0);
      values[1] = logic::Rational(q, 4);
      bool all = true;
      for (const auto& c : set.comparisons)
        all = all && c.comparison.holds(values) == facts[static_cast<std::size_t>(c.atom)];
      if (all) return true;
    }
  }
  return false;
}

// Written against the policies as parsed (no region constraints): numbers enter by their values.
Reference brute_force(const RandomMission& m, std::size_t max_states) {
  const mc::McSpec& spec = m.spec;
  const logic::PolicySet& set = *m.model.policies;
  const auto& props = spec.properties->properties;
  bt::Executor executor(*spec.tree, static_cast<int>(set.actions.size()));
  logic::Evaluator evaluator(set);
  const int tick_cap = 4;  // "ticks <= 3" is the largest constant
  struct Node {
    bt::TreeState tree;
    std::vector<bool> stored;  // per atom, after the last tick's effects
    bt::MonitorState monitor;
    int tick = 0;
    int n0 = 0;           // a held n0: its value at the last tick, or the value a leaf set
    bool n0_set = false;  // a leaf set it: the next tick takes it without a drop
    auto key() const {
      return std::make_tuple(tree.words, stored, monitor.counters, tick, n0, n0_set);
    }
  };
  const bool held = !spec.numbers.empty() && !spec.numbers[0].free;
  // The values a held n0 may take at the tick after `n`: any of the initial interval at tick 1,
  // the value a leaf set, or the last value minus a drop, never below 0.
  auto n0_values = [&](const Node& n) {
    std::vector<int> out;
    if (!held) return std::vector<int>{-1};
    const bt::NumberDynamics& d = spec.numbers[0];
    if (n.tick == 0) {
      for (auto v = d.initial_min.floor(); v <= d.initial_max.floor(); ++v)
        out.push_back(static_cast<int>(v));
    } else if (n.n0_set) {
      out.push_back(n.n0);
    } else {
      for (auto drop = d.drop_min.floor(); drop <= d.drop_max.floor(); ++drop)
        out.push_back(std::max(0, n.n0 - static_cast<int>(drop)));
    }
    return out;
  };
  Reference ref;
  ref.first_tick.assign(props.size(), 0);
  std::map<decltype(Node{}.key()), int> seen;
  Node init{bt::initial_state(*spec.tree), std::vector<bool>(set.atoms.size()),
            bt::initial_monitor_state(*spec.properties), 0};
  std::vector<Node> frontier{init};
  seen[init.key()] = 0;
  for (int depth = 0; !frontier.empty(); ++depth) {
    std::vector<Node> next_frontier;
    for (const Node& n : frontier) {
      for (int n0 : n0_values(n)) {
        for (std::uint32_t v = 0; v < (1u << set.atoms.size()); ++v) {
          logic::Valuation facts(set.atoms.size());
          bool allowed = true;
          for (std::size_t a = 0; a < facts.size(); ++a) {
            facts[a] = (v >> a) & 1;
            // The one definition of the dynamics (bt/dynamics.hpp): the Z3 unrolling is held to it.
            allowed = allowed && bt::allows(spec.dynamics[a], n.tick == 0, n.stored[a], facts[a]);
          }
          if (!allowed || !evaluator.is_situation(facts) || !numbers_allow(set, facts, n0))
            continue;
          logic::Evaluation eval = evaluator.evaluate(facts);
          bt::for_each_successor(
              executor, n.tree, &facts, &eval.status,
              [&](const bt::TreeState& next, const bt::TickResult& r,
                  const std::vector<bt::OracleChoice>&) {
                const std::vector<bool> executing = executing_of(r, set.actions.size());
                const bt::TickView view = reference_view(std::min(n.tick + 1, tick_cap), facts,
                                                         eval, executing, r, next, *spec.tree);
                bool last = !r.ok() || (!spec.repeat && bt::is_completed(r.root));
                Node succ{next, {}, n.monitor, view.tick};
                bt::MonitorResult outcomes;
                bt::monitor_tick(*spec.properties, view, last, succ.monitor, outcomes);
                for (std::size_t p = 0; p < props.size(); ++p) {
                  if (outcomes.outcomes[p] != bt::TickOutcome::None && ref.first_tick[p] == 0)
                    ref.first_tick[p] = depth + 1;
                }
                if (last) return true;
                succ.stored = r.next_facts;
                succ.n0 = std::max(n0, 0);
                for (const bt::TickEvent& e : r.events) {
                  const auto& sets = spec.tree->nodes[static_cast<std::size_t>(e.node)].leaf.sets;
                  if (e.status != bt::Status::Success || sets.empty()) continue;
                  succ.n0 = static_cast<int>(sets.back().value.floor());
                  succ.n0_set = true;
                }
                if (seen.emplace(succ.key(), depth + 1).second) next_frontier.push_back(succ);
                return true;
              });
        }
      }
    }
    if (!next_frontier.empty()) ref.diameter = depth + 1;
    frontier = std::move(next_frontier);
    if (seen.size() > max_states) {
      ref.complete = false;
      break;
    }
  }
  return ref;
}

// --- Comparison -------------------------------------------------------------------------------

// The verdict the reference implies, and the tick a trace must have (0: no trace).
std::pair<Verdict, int> expected(const bt::Property& p, const Reference& ref, std::size_t i) {
  int t = ref.first_tick[i];
  if (p.form == bt::PropertyForm::Reachable) return {t ? Verdict::Holds : Verdict::Violated, t};
  return {t ? Verdict::Violated : Verdict::Holds, t};
}

void expect_agrees(const char* engine, const RandomMission& m, const Reference& ref,
                   const mc::McResult& result, int* proved = nullptr) {
  const auto& props = m.properties.properties;
  ASSERT_EQ(result.properties.size(), props.size());
  for (std::size_t i = 0; i < props.size(); ++i) {
    const mc::PropertyResult& r = result.properties[i];
    auto [verdict, tick] = expected(props[i], ref, i);
    SCOPED_TRACE(std::string(engine) + " on '" + props[i].name + "': " + r.message + "\n" +
                 m.model.xml + "\n" + m.model.policy);
    ASSERT_STREQ(mc::to_string(r.verdict), mc::to_string(verdict));
    if (tick) {
      ASSERT_TRUE(r.trace.has_value());
      EXPECT_EQ(static_cast<int>(r.trace->steps.size()), tick) << "not a shortest trace";
    }
    if (proved && !r.bound) ++*proved;
  }
}

// In tick mode once the symbolic engines refuse a tree whose inner ticks Z3 cannot bound:
// every property unknown, with the located reason.
bool refuses_wake_up(const mc::McResult& result) {
  return !result.properties.empty() && result.properties[0].verdict == Verdict::Unknown &&
         result.properties[0].message.find("tick mode once") != std::string::npos;
}

void expect_refuses_wake_up(const char* engine, const mc::McResult& result) {
  for (const mc::PropertyResult& r : result.properties) {
    EXPECT_EQ(r.verdict, Verdict::Unknown) << engine;
    EXPECT_NE(r.message.find("tick mode once"), std::string::npos) << engine << ": " << r.message;
  }
}

struct Agreement {
  int missions = 0, proved = 0, properties = 0, refused = 0, with_emitter = 0;
  int proved_by_pdr = 0, pdr_properties = 0;
};

Agreement agree_on_generated_missions(bt::TickMode mode, int numbers = 0, bool held = false) {
  std::mt19937 rng(5);
  Agreement a;
  for (int attempt = 0; a.missions < 200 && attempt < 400 && !::testing::Test::HasFailure();
       ++attempt) {
    RandomMission m;
    std::string why;
    EXPECT_TRUE(random_mission(rng, m, why, numbers, held)) << why;
    if (!why.empty()) break;
    bt::set_tick_mode(m.model.tree, mode);
    Reference ref = brute_force(m, 3000);
    if (!ref.complete) continue;
    ++a.missions;
    auto model = mc::McModel::create(m.spec);
    EXPECT_TRUE(model.ok());
    if (!model.ok()) break;
    expect_agrees("explicit", m, ref, mc::check_explicit(**model.value));
    mc::SymbolicOptions bmc;
    bmc.depth = ref.diameter + 1;
    mc::McResult by_bmc = mc::verify_symbolic(**model.value, bmc);
    mc::SymbolicOptions kind;
    kind.engine = mc::SymbolicEngine::Kind;
    kind.depth = ref.diameter + 2;
    mc::McResult by_kind = mc::verify_symbolic(**model.value, kind);
    if (refuses_wake_up(by_bmc)) {
      expect_refuses_wake_up("bmc", by_bmc);
      expect_refuses_wake_up("kind", by_kind);
      ++a.refused;
      continue;
    }
    a.with_emitter += m.model.tree.wake_words;
    expect_agrees("bmc", m, ref, by_bmc);
    expect_agrees("kind", m, ref, by_kind, &a.proved);
    // PDR on every twentieth mission of the Boolean and the held exactly_once runs: Spacer
    // takes about 2 s per mission here, and the suite must stay fast on 2 cores.
    if (mode == bt::TickMode::ExactlyOnce && (numbers == 0 || held) && a.missions % 20 == 0) {
      mc::SymbolicOptions pdr;
      pdr.engine = mc::SymbolicEngine::Pdr;
      pdr.timeout_ms = 0;
      expect_agrees("pdr", m, ref, mc::verify_symbolic(**model.value, pdr), &a.proved_by_pdr);
      a.pdr_properties += static_cast<int>(m.properties.properties.size());
    }
    a.properties += static_cast<int>(m.properties.properties.size());
  }
  return a;
}

TEST(SymbolicEngines, AgreeWithBruteForceAndExplicitOnGeneratedMissions) {
  Agreement a = agree_on_generated_missions(bt::TickMode::ExactlyOnce);
  EXPECT_EQ(a.missions, 200);
  EXPECT_EQ(a.refused, 0);
  // Most properties are decided outright (proved or complete), not only up to a depth; PDR
  // decides every one it is given.
  EXPECT_GT(a.proved, a.properties / 2);
  EXPECT_GT(a.pdr_properties, 0);
  EXPECT_EQ(a.proved_by_pdr, a.pdr_properties);
}

// Policies compare an int and a real with constants (every operator): the engines read them
// through the regions' constraints, the reference through the numbers' values.
TEST(SymbolicEngines, AgreeWithBruteForceAndExplicitOnGeneratedNumericMissions) {
  Agreement a = agree_on_generated_missions(bt::TickMode::ExactlyOnce, 3);
  EXPECT_EQ(a.missions, 200);
  EXPECT_GT(a.proved, a.properties / 2);
}

// A held n0 that drops, is set by leaves, read by conditions and compared by properties: the
// explicit engine, BMC, k-induction and PDR agree with the reference, which chooses n0's value
// every tick, on verdicts and trace lengths.
TEST(SymbolicEngines, AgreeWithBruteForceAndExplicitOnGeneratedMissionsWithHeldNumbers) {
  Agreement a = agree_on_generated_missions(bt::TickMode::ExactlyOnce, 3, true);
  EXPECT_EQ(a.missions, 200);
  EXPECT_EQ(a.refused, 0);
  EXPECT_GT(a.proved, a.properties / 2);
  EXPECT_GT(a.pdr_properties, 0);
  EXPECT_EQ(a.proved_by_pdr, a.pdr_properties);
}

// The brute-force reference ticks the executor in mode once too (its successors continue into
// tickOnce's inner ticks); the explicit engine agrees with it, and so do BMC and k-induction,
// whose steps unroll the inner ticks, on every tree whose inner ticks Z3 bounds.
TEST(SymbolicEngines, AgreeWithBruteForceAndExplicitInTickModeOnce) {
  Agreement a = agree_on_generated_missions(bt::TickMode::Once);
  EXPECT_EQ(a.missions, 200);
  EXPECT_GT(a.with_emitter, 20);
  EXPECT_LT(a.refused, a.with_emitter);
  EXPECT_GT(a.proved, a.properties / 2);
}

// The same verdict and, where there is a trace, one of the same length.
void expect_same(const mc::McResult& reference, const mc::McResult& result,
                 const RandomMission& m) {
  ASSERT_EQ(result.properties.size(), reference.properties.size());
  for (std::size_t i = 0; i < result.properties.size(); ++i) {
    const auto& want = reference.properties[i];
    const auto& got = result.properties[i];
    SCOPED_TRACE("auto on '" + got.name + "' (" + got.engine + "): " + got.message + "\n" +
                 m.model.xml + "\n" + m.model.policy);
    ASSERT_STREQ(mc::to_string(got.verdict), mc::to_string(want.verdict));
    ASSERT_EQ(got.trace.has_value(), want.trace.has_value());
    if (want.trace) {
      EXPECT_EQ(got.trace->steps.size(), want.trace->steps.size());
    }
    EXPECT_FALSE(got.engine.empty());
  }
}

TEST(Portfolio, GivesTheVerdictsAndTraceLengthsOfTheExplicitEngineAlone) {
  std::mt19937 rng(5);  // the missions of the agreement test above
  int missions = 0, properties = 0, by_symbolic = 0;
  for (int attempt = 0; missions < 200 && attempt < 400 && !HasFailure(); ++attempt) {
    RandomMission m;
    std::string why;
    ASSERT_TRUE(random_mission(rng, m, why)) << why;
    if (!brute_force(m, 3000).complete) continue;
    ++missions;
    auto model = mc::McModel::create(m.spec);
    ASSERT_TRUE(model.ok());
    mc::McResult alone = mc::check_explicit(**model.value);
    mc::PortfolioOptions options;
    options.jobs = 3;
    options.symbolic_after_cpu_seconds = 0;  // all three side by side from the start
    expect_same(alone, mc::check_portfolio(**model.value, options), m);
    // Starve the explicit leg (on every fourth mission, k-induction alone beside it, to keep
    // the test short): what k-induction decides must still be the explicit engine's verdict,
    // with a trace as short.
    if (missions % 4 != 0) continue;
    options.jobs = 2;
    options.max_states = 1;
    mc::McResult starved = mc::check_portfolio(**model.value, options);
    ASSERT_EQ(starved.properties.size(), alone.properties.size());
    for (std::size_t i = 0; i < alone.properties.size(); ++i) {
      const auto& got = starved.properties[i];
      const auto& want = alone.properties[i];
      ++properties;
      if (got.verdict == Verdict::Unknown) continue;
      by_symbolic += got.engine == "kind";
      SCOPED_TRACE("starved auto on '" + got.name + "' (" + got.engine + "): " + got.message);
      ASSERT_STREQ(mc::to_string(got.verdict), mc::to_string(want.verdict));
      ASSERT_EQ(got.trace.has_value(), want.trace.has_value());
      if (want.trace) {
        EXPECT_EQ(got.trace->steps.size(), want.trace->steps.size());
      }
    }
  }
  EXPECT_EQ(missions, 200);
  // The symbolic legs decide most properties on their own.
  EXPECT_GT(by_symbolic, properties / 2);
}

// One generated mission and its model, for the portfolio's single-mission tests.
class PortfolioOnOneMission : public ::testing::Test {
 protected:
  void build(unsigned seed) {
    std::mt19937 rng(seed);
    std::string why;
    ASSERT_TRUE(random_mission(rng, mission_, why)) << why;
    auto created = mc::McModel::create(mission_.spec);
    ASSERT_TRUE(created.ok());
    model_ = *created.value;
  }
  RandomMission mission_;  // not movable: its spec points into it
  std::shared_ptr<mc::McModel> model_;
};

TEST_F(PortfolioOnOneMission, SymbolicLegsWaitForTheExplicitEngineToTakeItsTime) {
  ASSERT_NO_FATAL_FAILURE(build(5));
  mc::PortfolioOptions options;
  options.jobs = 3;
  options.symbolic_after_cpu_seconds = 60;  // the explicit engine settles all long before
  mc::McResult result = mc::check_portfolio(*model_, options);
  ASSERT_EQ(result.stats.engines.size(), 1u);
  expect_same(mc::check_explicit(*model_), result, mission_);
}

TEST_F(PortfolioOnOneMission, OneJobIsTheExplicitEngineAlone) {
  ASSERT_NO_FATAL_FAILURE(build(11));
  mc::PortfolioOptions options;
  options.jobs = 1;
  options.symbolic_after_cpu_seconds = 0;
  mc::McResult result = mc::check_portfolio(*model_, options);
  ASSERT_EQ(result.stats.engines.size(), 1u);
  EXPECT_EQ(result.stats.engines[0].engine, "explicit");
  expect_same(mc::check_explicit(*model_), result, mission_);
}

TEST_F(PortfolioOnOneMission, AnInterruptStopsEveryEngine) {
  ASSERT_NO_FATAL_FAILURE(build(5));
  std::atomic<bool> interrupt{true};
  mc::PortfolioOptions options;
  options.jobs = 3;
  options.symbolic_after_cpu_seconds = 0;
  options.deadline.interrupt = &interrupt;
  mc::McResult result = mc::check_portfolio(*model_, options);
  ASSERT_FALSE(result.stats.engines.empty());
  for (const auto& r : result.properties) {
    EXPECT_EQ(r.verdict, Verdict::Unknown) << r.name;
    EXPECT_NE(r.message.find("interrupted"), std::string::npos) << r.message;
  }
}

}  // namespace
}  // namespace pdbt::symbolic_test
