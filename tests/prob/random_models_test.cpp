// The probabilistic model against a brute-force reference on generated missions: the
// reference enumerates, tick by tick up to a horizon, every valuation (conditioned on the
// axioms and constraints by renormalising) and every oracle answer sequence of the bt/
// executor, in long double, with the scheduler's choices (unquantified atoms and answers)
// enumerated afresh — independently of McModel and of the builder. Bounded values must agree
// to 1e-9; unbounded ones too, where the reference shows that runs have ended by the horizon.
#include <gtest/gtest.h>

#include <atomic>
#include <map>

#include "pdbt/bt/dynamics.hpp"
#include "pdbt/bt/property_monitor.hpp"
#include "pdbt/prob/build.hpp"
#include "pdbt/prob/sample.hpp"
#include "pdbt/prob/solve.hpp"
#include "random_models.hpp"

namespace pdbt::prob {
namespace {

using symbolic_test::ModelShape;
using symbolic_test::RandomModel;

struct RandomMission {
  RandomModel model;
  bt::PropertySet properties;
  mc::McSpec spec;
  ProbSpec prob;
};

bool random_mission(std::mt19937& rng, bool mdp, RandomMission& m, std::string& why) {
  ModelShape shape;
  shape.atoms = 2 + static_cast<int>(rng() % 2);
  shape.actions = 2;
  shape.policies = 2 + static_cast<int>(rng() % 2);
  shape.max_depth = 2;
  shape.scripts = false;
  shape.bounded = true;
  shape.nav2 = mdp;
  if (!symbolic_test::random_model(rng, shape, m.model, why)) return false;
  const logic::PolicySet& set = *m.model.policies;
  bt::PropertyScope scope{&set, &m.model.tree, {}, {}};
  std::vector<bt::PropertySource> sources(2);
  sources[0] = {"done", {}, bt::PropertyForm::Reachable, "status(root) == SUCCESS", {}, "", {}, 0};
  const std::string a = "a" + std::to_string(rng() % set.atoms.size());
  sources[1] = {"safe", {}, bt::PropertyForm::Always, "!(" + a + " & executing(x0))", {}, "",
                {},     0};
  bt::BuiltinSelection none{false, false, false, false, 1};
  auto props = bt::compile_properties(sources, scope, none);
  if (!props.ok()) return (why = "properties do not compile", false);
  m.properties = *props.value;
  m.spec = {&m.model.tree, &set, &m.properties, {}, false};
  std::uniform_real_distribution<double> unit(0.05, 0.95);
  for (std::size_t i = 0; i < set.atoms.size(); ++i) {
    m.spec.dynamics.push_back(static_cast<mc::Dynamics>(rng() % 5));
    m.prob.atoms.push_back(mdp && rng() % 2 ? std::nullopt : std::optional<double>(unit(rng)));
  }
  m.prob.leaves.resize(m.model.tree.nodes.size());
  for (std::size_t n = 0; n < m.model.tree.nodes.size(); ++n) {
    const bt::Node& node = m.model.tree.nodes[n];
    if (node.kind != bt::NodeKind::Action || (mdp && rng() % 2)) continue;
    bt::OutcomeWeights w;
    // RUNNING at most half the time, so that most runs end and unbounded values can be checked.
    if (bt::contains(node.leaf.outcomes, bt::Status::Running)) w.running = unit(rng) / 2;
    if (bt::contains(node.leaf.outcomes, bt::Status::Success)) w.success = unit(rng);
    if (bt::contains(node.leaf.outcomes, bt::Status::Failure)) w.failure = unit(rng);
    const double rest = w.success + w.failure;
    const double scale = rest > 0 ? (1 - (rest > 0 ? w.running : 1)) / rest : 0;
    if (rest > 0) {
      w.success *= scale;
      w.failure *= scale;
    } else {
      w.running = 1;
    }
    m.prob.leaves[n] = w;
  }
  return true;
}

// --- The brute-force reference -------------------------------------------------------------

struct Ref {
  using Key =
      std::tuple<std::vector<std::int32_t>, std::vector<bool>, std::vector<std::uint16_t>, int>;
  struct Next {
    Key key;
    std::array<bool, 2> hit{};  // per target: done witnessed, safe violated
    bool last = false;
    long double weight = 1;
    std::vector<std::pair<int, int>> answers;  // (question, answer) the scheduler fixed
  };
  struct Draw {  // one valuation
    std::uint64_t scheduled = 0;
    long double weight = 1;
    std::vector<Next> next;
  };
  struct Expansion {
    std::vector<Draw> draws;
    std::map<int, std::vector<int>> domains;  // per question, its answers
  };

  const RandomMission& m;
  bt::Executor executor;
  logic::Evaluator evaluator;
  std::map<Key, Expansion> expansions;
  std::map<std::tuple<Key, int, int>, std::pair<long double, long double>> memo;
  std::size_t limit = 2000;
  bool complete = true;

  explicit Ref(const RandomMission& mission)
      : m(mission),
        executor(*mission.spec.tree, static_cast<int>(mission.spec.policies->actions.size())),
        evaluator(*mission.spec.policies) {}

  const Expansion& expand(const Key& key) {
    auto it = expansions.find(key);
    if (it != expansions.end()) return it->second;
    static const Expansion kNone;  // past the limit the model is skipped: stop expanding
    if (expansions.size() > limit) complete = false;
    if (!complete) return kNone;
    const auto& [words, stored, counters, tick] = key;
    const std::size_t atoms = stored.size();
    Expansion x;
    for (std::uint32_t v = 0; v < (1u << atoms); ++v) {
      logic::Valuation facts(atoms);
      Draw d;
      bool allowed = true;
      for (std::size_t a = 0; a < atoms; ++a) {
        facts[a] = (v >> a) & 1;
        allowed = allowed && bt::allows(m.spec.dynamics[a], tick == 0, stored[a], facts[a]);
        if (bt::forced_value(m.spec.dynamics[a], tick == 0, stored[a])) continue;
        const auto& p = m.prob.atoms[a];
        if (p)
          d.weight *= facts[a] ? *p : 1 - *p;
        else if (facts[a])
          d.scheduled |= 1u << a;
      }
      if (!allowed || !evaluator.is_situation(facts)) continue;
      const logic::Evaluation eval = evaluator.evaluate(facts);
      bt::TreeState ts{words};
      bt::for_each_successor(executor, ts, &facts, &eval.status,
                             [&](const bt::TreeState& next, const bt::TickResult& r,
                                 const std::vector<bt::OracleChoice>& choices) {
                               d.next.push_back(successor(key, facts, eval, next, r, choices, x));
                               return true;
                             });
      x.draws.push_back(std::move(d));
    }
    return expansions.emplace(key, std::move(x)).first->second;
  }

  Next successor(const Key& key, const logic::Valuation& facts, const logic::Evaluation& eval,
                 const bt::TreeState& next, const bt::TickResult& r,
                 const std::vector<bt::OracleChoice>& choices, Expansion& x) {
    Next n;
    for (const auto& c : choices) {
      const auto& w = m.prob.leaves[static_cast<std::size_t>(c.node)];
      if (!c.gate && w) {
        n.weight *= w->of(c.outcome);
        continue;
      }
      const int q = 2 * c.node + c.gate, a = c.gate ? c.open : static_cast<int>(c.outcome);
      n.answers.emplace_back(q, a);
      auto& d = x.domains[q];
      if (std::find(d.begin(), d.end(), a) == d.end()) d.push_back(a);
    }
    std::vector<bool> executing(m.spec.policies->actions.size());
    for (std::size_t i = 0; i < executing.size(); ++i) executing[i] = r.executing[i];
    bt::TickView view;
    view.tick = 1;  // no property reads `ticks`: the model's tick word saturates at 1
    view.facts = &facts;
    view.statuses = &eval.status;
    view.any_conflict = !eval.unresolved.empty();
    view.executing = &executing;
    view.node_status = r.returned.data();
    view.blackboard = next.words.data() + m.spec.tree->status_words + m.spec.tree->memory_words;
    view.tick_ended = r.ok();
    n.last = !r.ok() || bt::is_completed(r.root);
    bt::MonitorState monitor{std::get<2>(key)};
    bt::MonitorResult out;
    bt::monitor_tick(*m.spec.properties, view, n.last, monitor, out);
    n.hit = {out.outcomes[0] == bt::TickOutcome::Witnessed,
             out.outcomes[1] == bt::TickOutcome::Violated};
    n.key = {next.words, r.next_facts, monitor.counters, 1};
    return n;
  }

  // (min, max) over schedulers of: P(target hit within h ticks) (alive = false), or P(the run
  // neither ended nor hit the target in h ticks) (alive = true).
  std::pair<long double, long double> value(const Key& key, int target, int h, bool alive) {
    if (h == 0) return {alive ? 1 : 0, alive ? 1 : 0};
    auto memo_key = std::make_tuple(key, target * 2 + alive, h);
    if (auto it = memo.find(memo_key); it != memo.end()) return it->second;
    const Expansion& x = expand(key);
    std::vector<int> questions;
    std::vector<std::vector<int>> domains;
    for (const auto& [q, d] : x.domains) {
      questions.push_back(q);
      domains.push_back(d);
    }
    std::map<std::uint64_t, long double> total;  // per scheduled atoms
    for (const Draw& d : x.draws) total[d.scheduled] += d.weight;
    long double lo = 2, hi = -1;
    for (const auto& [scheduled, z] : total) {
      if (z <= 0) continue;
      std::vector<std::size_t> pick(questions.size(), 0);
      while (true) {
        // The scheduler picks afresh at every tick: min and max recurse separately.
        lo = std::min(lo,
                      evaluate(x, questions, domains, pick, scheduled, z, target, h, alive, false));
        hi = std::max(hi,
                      evaluate(x, questions, domains, pick, scheduled, z, target, h, alive, true));
        std::size_t i = 0;
        while (i < pick.size() && ++pick[i] == domains[i].size()) pick[i++] = 0;
        if (i == pick.size()) break;
      }
    }
    if (hi < 0) lo = hi = 0;
    return memo[memo_key] = {lo, hi};
  }

  long double evaluate(const Expansion& x, const std::vector<int>& questions,
                       const std::vector<std::vector<int>>& domains,
                       const std::vector<std::size_t>& pick, std::uint64_t scheduled, long double z,
                       int target, int h, bool alive, bool maximise) {
    long double v = 0;
    for (const Draw& d : x.draws) {
      if (d.scheduled != scheduled) continue;
      for (const Next& n : d.next) {
        bool consistent = true;
        for (const auto& [q, a] : n.answers) {
          const auto i = static_cast<std::size_t>(std::find(questions.begin(), questions.end(), q) -
                                                  questions.begin());
          consistent = consistent && domains[i][pick[i]] == a;
        }
        if (!consistent) continue;
        long double here = 0;
        if (n.hit[static_cast<std::size_t>(target)]) {
          here = alive ? 0 : 1;
        } else if (!n.last) {
          const auto [nlo, nhi] = value(n.key, target, h - 1, alive);
          here = maximise ? nhi : nlo;
        }
        v += d.weight / z * n.weight * here;
      }
    }
    return v;
  }
};

// --- Comparison ------------------------------------------------------------------------------

struct Tally {
  int models = 0, unbounded = 0;
};

void expect_agrees(const RandomMission& m, bool mdp, Tally& tally) {
  auto model = mc::McModel::create(m.spec);
  ASSERT_TRUE(model.ok());
  const std::vector<Target> targets = {{0, bt::TickOutcome::Witnessed},
                                       {1, bt::TickOutcome::Violated}};
  auto built = build_chain(**model.value, m.prob, targets);
  ASSERT_TRUE(built.ok()) << logic::format(built.diagnostics.at(0));
  const Chain& chain = built.value->chain;
  if (!mdp) {
    ASSERT_TRUE(chain.deterministic()) << "every choice is quantified: a DTMC";
  }
  Ref ref(m);
  const Ref::Key init{bt::initial_state(*m.spec.tree).words,
                      std::vector<bool>(m.spec.policies->atoms.size()),
                      bt::initial_monitor_state(*m.spec.properties).counters, 0};
  constexpr int kHorizon = 24;
  for (int target = 0; target < 2; ++target) {
    const std::uint32_t bit = 1u << target;
    for (int k : {1, 2, 4, 7}) {
      const auto [lo, hi] = ref.value(init, target, k, false);
      if (!ref.complete) return;
      const Answer a = bounded_reach_probability(chain, bit, k);
      ASSERT_NEAR(a.min, static_cast<double>(lo), 1e-9) << "target " << target << " within " << k;
      ASSERT_NEAR(a.max, static_cast<double>(hi), 1e-9) << "target " << target << " within " << k;
    }
    const auto [lo, hi] = ref.value(init, target, kHorizon, false);
    const auto [alive_lo, alive_hi] = ref.value(init, target, kHorizon, true);
    if (!ref.complete) return;
    const Answer u = reach_probability(chain, bit);
    // Unbounded values lie above the bounded ones, and within what may still happen after the
    // horizon (the runs still going on).
    ASSERT_GE(u.min, static_cast<double>(lo) - 1e-9);
    ASSERT_GE(u.max, static_cast<double>(hi) - 1e-9);
    if (alive_hi <= 1e-10) {
      ++tally.unbounded;
      ASSERT_NEAR(u.min, static_cast<double>(lo), 1e-9 + static_cast<double>(alive_hi));
      ASSERT_NEAR(u.max, static_cast<double>(hi), 1e-9 + static_cast<double>(alive_hi));
    }
    (void)alive_lo;
  }
  ++tally.models;
}

void check_generated(bool mdp, unsigned seed) {
  std::mt19937 rng(seed);
  Tally tally;
  for (int attempt = 0; tally.models < 110 && attempt < 400; ++attempt) {
    RandomMission m;
    std::string why;
    ASSERT_TRUE(random_mission(rng, mdp, m, why)) << why;
    SCOPED_TRACE(m.model.xml + "\n" + m.model.policy);
    expect_agrees(m, mdp, tally);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GE(tally.models, 100);
  EXPECT_GE(tally.unbounded, 30) << "too few models where unbounded values could be checked";
}

TEST(ProbModel, DtmcsAgreeWithBruteForceOnGeneratedMissions) {
  check_generated(false, 11);
}

TEST(ProbModel, MdpsAgreeWithBruteForceOnGeneratedMissions) {
  check_generated(true, 12);
}

// The sampled runs go through the executor, not the builder: per generated DTMC and target,
// the exact P(within 7 ticks) must lie in the 99 % Wilson interval of 4000 runs. At a 99 %
// level about one case in a hundred may fall outside by chance (the seeds are fixed, so the
// test is deterministic); more than 3 % outside would be a disagreement.
TEST(MonteCarlo, ExactDtmcValuesLieInThe99PercentWilsonIntervals) {
  std::mt19937 rng(21);
  int cases = 0, outside = 0;
  for (int attempt = 0; cases < 60 && attempt < 200; ++attempt) {
    RandomMission m;
    std::string why;
    ASSERT_TRUE(random_mission(rng, false, m, why)) << why;
    auto model = mc::McModel::create(m.spec);
    ASSERT_TRUE(model.ok());
    const std::vector<Target> targets = {{0, bt::TickOutcome::Witnessed},
                                         {1, bt::TickOutcome::Violated}};
    auto built = build_chain(**model.value, m.prob, targets);
    ASSERT_TRUE(built.ok());
    auto sampled = sample_runs(**model.value, m.prob, targets,
                               {4000, static_cast<std::uint64_t>(attempt) + 1, 7, {}});
    ASSERT_TRUE(sampled.ok());
    for (int t = 0; t < 2; ++t) {
      const double exact = bounded_reach_probability(built.value->chain, 1u << t, 7).max;
      const auto& samples = sampled.value->targets[static_cast<std::size_t>(t)];
      const Interval i = wilson_99(samples.hits_within(7), samples.first_hit.size());
      ++cases;
      outside += exact < i.low - 1e-12 || exact > i.high + 1e-12;
    }
  }
  EXPECT_GE(cases, 60);
  EXPECT_LE(outside * 100, 3 * cases) << outside << " of " << cases << " outside";
}

// A deadline stops the runs between two runs: none starts after it passed, and the runs that
// finished are what the estimates count.
TEST(MonteCarlo, NoRunStartsAfterTheDeadline) {
  std::mt19937 rng(21);
  RandomMission m;
  std::string why;
  ASSERT_TRUE(random_mission(rng, false, m, why)) << why;
  auto model = mc::McModel::create(m.spec);
  ASSERT_TRUE(model.ok());
  const std::vector<Target> targets = {{0, bt::TickOutcome::Witnessed}};
  SampleOptions options{50, 1, 7, {}};
  auto all = sample_runs(**model.value, m.prob, targets, options);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all.value->runs, 50u);
  EXPECT_EQ(all.value->targets[0].first_hit.size(), 50u);
  std::atomic<bool> stop{true};
  options.deadline.interrupt = &stop;
  auto none = sample_runs(**model.value, m.prob, targets, options);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none.value->runs, 0u);
  EXPECT_TRUE(none.value->targets[0].first_hit.empty());
}

}  // namespace
}  // namespace pdbt::prob
