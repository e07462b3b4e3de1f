// The explicit engine against a brute-force reference on generated models (random_models.hpp,
// which draws every node kind): the reference walks every run up to a depth by ticking the bt/
// executor over all environment choices and all oracle answers, without any state store or
// quotient, and records the first tick at which each property is violated (or witnessed). The
// engine, bounded to the same depth, must give the same verdict and a trace of exactly that length,
// and the trace must replay.
#include <random>
#include <regex>
#include <set>

#include "mc_fixture.hpp"
#include "pdbt/bt/dynamics.hpp"
#include "pdbt/bt/property_monitor.hpp"
#include "pdbt/logic/evaluator.hpp"
#include "random_models.hpp"
#include "reference_view.hpp"

namespace pdbt::mc::test {
namespace {

constexpr int kDepth = 3;

struct Reference {
  const TestMission& m;
  std::vector<int> first;  // per property: first deciding tick, 0 = none within kDepth

  explicit Reference(const TestMission& mission)
      : m(mission), first(mission.properties.properties.size(), 0) {}

  void run() {
    std::vector<bool> persistent(m.policies.atoms.size(), false);
    walk(bt::initial_state(m.tree), persistent, bt::initial_monitor_state(m.properties), 1);
  }

  void walk(const bt::TreeState& state, const std::vector<bool>& previous,
            const bt::MonitorState& monitor, int tick) {
    if (tick > kDepth) return;
    const auto& dynamics = m.model->spec().dynamics;
    const std::size_t n = m.policies.atoms.size();
    logic::Evaluator evaluator(m.policies);
    for (std::uint64_t v = 0; v < (std::uint64_t{1} << n); ++v) {
      std::vector<bool> facts(n);
      bool allowed = true;
      for (std::size_t a = 0; a < n; ++a) {
        facts[a] = (v >> a) & 1;
        // The one definition of the dynamics (bt/dynamics.hpp).
        allowed = allowed && bt::allows(dynamics[a], tick == 1, previous[a], facts[a]);
      }
      if (!allowed || !evaluator.is_situation(facts)) continue;
      logic::Evaluation evaluation = evaluator.evaluate(facts);
      bt::for_each_successor(m.model->executor(), state, &facts, &evaluation.status,
                             [&](const bt::TreeState& next, const bt::TickResult& r,
                                 const std::vector<bt::OracleChoice>&) {
                               const std::vector<bool> executing =
                                   symbolic_test::executing_of(r, m.policies.actions.size());
                               const bt::TickView view = symbolic_test::reference_view(
                                   std::min(tick, m.model->layout().tick_cap), facts, evaluation,
                                   executing, r, next, m.tree);
                               bool last = !r.ok() || bt::is_completed(r.root);
                               bt::MonitorState after = monitor;
                               bt::MonitorResult outcomes;
                               bt::monitor_tick(m.properties, view, last, after, outcomes);
                               for (std::size_t i = 0; i < first.size(); ++i) {
                                 if (outcomes.outcomes[i] != bt::TickOutcome::None &&
                                     (first[i] == 0 || tick < first[i]))
                                   first[i] = tick;
                               }
                               if (!last) {
                                 std::vector<bool> persistent(n);
                                 for (std::size_t a = 0; a < n; ++a)
                                   persistent[a] = r.next_facts[a];
                                 walk(next, persistent, after, tick + 1);
                               }
                               return true;
                             });
    }
  }
};

// Bindings for the Action and Condition leaves of a generated tree (random_models.hpp names
// them n0, n1, ...): conditions read an atom, actions perform one with random outcomes, gates
// and effects.
std::map<std::string, LeafSpec> random_leaf_specs(std::mt19937& rng, const std::string& body) {
  std::map<std::string, LeafSpec> specs;
  static const std::regex leaf(R"re(<(Action|Condition) ID="(?:Act|Cond)" name="(n\d+)")re");
  for (std::sregex_iterator it(body.begin(), body.end(), leaf), end; it != end; ++it) {
    LeafSpec s;
    if ((*it)[1] == "Condition") {
      s.reads = rng() % 2 ? "a0" : "a1";
    } else {
      s.performs = rng() % 2 ? "x0" : "x1";
      s.outcomes = static_cast<bt::StatusMask>(1 + rng() % 7) << 1;  // non-empty subset
      s.gated = rng() % 5 != 0;
      if (rng() % 3 == 0) s.effects = {{"a2", true}};
    }
    specs[(*it)[2]] = s;
  }
  return specs;
}

// Small trees over every node kind the generator draws (bt::kAllNodeKinds), few oracle leaves:
// the reference enumerates every choice of every tick.
symbolic_test::ModelShape brute_force_shape() {
  symbolic_test::ModelShape shape;
  shape.max_depth = 3;
  shape.max_children = 2;
  shape.leaf_bias = 40;
  shape.bounded = true;
  shape.entry_kinds = true;  // the searches are depth-bounded: growing write counts are fine
  shape.max_oracle_leaves = 4;
  return shape;
}

TEST(McBruteForce, ExplicitEngineAgreesWithExhaustiveRunsOnGeneratedModels) {
  // a2 is the "done" fact that leaves set; scripts of the generated trees read a0..a2.
  const char* policies = R"(
atoms { a0, a1, a2 }
actions { x0, x1 }
policy StopMove: a0 -> F x0;
policy Talk: a1 -> O x1;
policy Go: !a0 & a1 -> O x0;
)";
  std::mt19937 rng(20261214);
  const Dynamics kinds[] = {Dynamics::Free, Dynamics::Sticky, Dynamics::Fixed, Dynamics::Operator,
                            Dynamics::Never};
  int models = 0, decided = 0;
  std::set<std::string> tags;  // the node kinds the generated trees used
  const symbolic_test::ModelShape shape = brute_force_shape();
  for (int round = 0; round < 220; ++round) {
    std::string body = symbolic_test::random_tree_body(rng, shape);
    static const std::regex tag("<([A-Za-z]+)");
    for (std::sregex_iterator it(body.begin(), body.end(), tag), end; it != end; ++it)
      tags.insert((*it)[1]);
    std::map<std::string, LeafSpec> specs = random_leaf_specs(rng, body);
    std::map<std::string, Dynamics> dynamics = {
        {"a0", kinds[rng() % 5]},
        {"a1", kinds[rng() % 5]},
        {"a2", rng() % 2 ? Dynamics::Never : kinds[rng() % 5]}};
    TestMission m(
        policies, body, specs, dynamics,
        {always("no-move-on-a", "!(a0 & executing(x0))"),
         reachable("success", "status(root) == SUCCESS"), reachable("done-late", "a2 & ticks >= 2"),
         respond("talk-on-b", "a1", "executing(x1)", 1),
         // Atoms mixed with the tick's result: the engine sees valuations only
         // through `a0 & !a1 | !a0 & a1`, `a0 <-> a1` and `a0 & a2` (its quotient).
         always("no-move-on-one-of-a-b",
                "!((a0 & !a1 | !a0 & a1) & executing(x0)) | executing(x1)"),
         respond("talk-when-a-iff-b", "a0 <-> a1", "executing(x1) | (a0 & a2)", 1)},
        {true, true, true, true, 1});
    ASSERT_TRUE(m.ok) << body;
    ++models;
    Reference reference(m);
    reference.run();
    ExplicitOptions options;
    options.max_depth = kDepth;
    McResult result = check_explicit(*m.model, options);
    // The product of all monitors in one search (no passes) must agree as well.
    options.split_passes = false;
    McResult product = check_explicit(*m.model, options);
    for (std::size_t i = 0; i < reference.first.size(); ++i) {
      const PropertyResult& r = result.properties[i];
      const int found = r.trace ? static_cast<int>(r.trace->steps.size()) : 0;
      EXPECT_EQ(found, reference.first[i]) << body << " property " << r.name;
      const PropertyResult& q = product.properties[i];
      EXPECT_EQ(q.verdict, r.verdict) << body << " property " << r.name << " (product)";
      EXPECT_EQ(q.trace ? static_cast<int>(q.trace->steps.size()) : 0, found)
          << body << " property " << r.name << " (product)";
      if (r.trace) {
        ++decided;
        EXPECT_NE(replay_trace(*m.model, *r.trace, static_cast<int>(i)), bt::TickOutcome::None)
            << body << " property " << r.name << ": the trace does not replay";
      }
    }
  }
  EXPECT_GE(models, 200);
  EXPECT_GT(decided, 200);  // the comparison is not vacuous
  std::string used;
  for (const auto& t : tags) used += " " + t;
  EXPECT_GE(tags.size(), 30u) << "the generated trees used only" << used;
  for (const char* kind : {"LoopInt", "LoopString", "UnsetBlackboard", "WasEntryUpdated"})
    EXPECT_TRUE(tags.count(kind)) << kind << " never generated; used" << used;
}

}  // namespace
}  // namespace pdbt::mc::test
