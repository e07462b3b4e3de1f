// The explicit engine against a brute-force reference on generated models: the reference
// walks every run up to a depth by ticking the bt/ executor over all environment choices and
// all oracle answers, without any state store or quotient, and records the first tick at which
// each property is violated (or witnessed). The engine, bounded to the same depth, must give
// the same verdict and a trace of exactly that length, and the trace must replay.
#include <random>

#include "mc_fixture.hpp"
#include "pdbt/bt/dynamics.hpp"
#include "pdbt/bt/property_monitor.hpp"
#include "pdbt/logic/evaluator.hpp"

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
                               std::vector<bool> executing(m.policies.actions.size());
                               for (std::size_t x = 0; x < executing.size(); ++x)
                                 executing[x] = r.executing[x] != 0;
                               bt::TickView view;
                               view.tick = std::min(tick, m.model->layout().tick_cap);
                               view.facts = &facts;
                               view.statuses = &evaluation.status;
                               view.any_conflict = !evaluation.unresolved.empty();
                               view.executing = &executing;
                               view.node_status = r.returned.data();
                               view.blackboard =
                                   next.words.data() + m.tree.status_words + m.tree.memory_words;
                               view.tick_ended = r.ok();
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

// A random tree of controls and decorators over leaves L0, L1, ... (at most 4).
std::string random_tree(std::mt19937& rng, int depth, int& leaves) {
  std::uniform_int_distribution<int> pick(0, 9);
  int k = depth >= 2 || leaves >= 4 ? 9 : pick(rng);
  auto leaf = [&] { return "<X name=\"L" + std::to_string(leaves++) + "\"/>"; };
  auto kids = [&](int count) {
    std::string out;
    for (int i = 0; i < count; ++i) out += random_tree(rng, depth + 1, leaves);
    return out;
  };
  switch (k) {
    case 0:
      return "<Sequence>" + kids(2) + "</Sequence>";
    case 1:
      return "<Fallback>" + kids(2) + "</Fallback>";
    case 2:
      return "<ReactiveSequence>" + kids(2) + "</ReactiveSequence>";
    case 3:
      return "<ReactiveFallback>" + kids(2) + "</ReactiveFallback>";
    case 4:
      return "<SequenceWithMemory>" + kids(2) + "</SequenceWithMemory>";
    case 5:
      return "<Inverter>" + kids(1) + "</Inverter>";
    case 6:
      return "<RetryUntilSuccessful num_attempts=\"2\">" + kids(1) + "</RetryUntilSuccessful>";
    case 7:
      return "<Repeat num_cycles=\"2\">" + kids(1) + "</Repeat>";
    case 8:
      return "<ForceSuccess>" + kids(1) + "</ForceSuccess>";
    default:
      return leaf();
  }
}

TEST(McBruteForce, ExplicitEngineAgreesWithExhaustiveRunsOnGeneratedModels) {
  const char* policies = R"(
atoms { a, b, done }
actions { move, talk }
policy StopMove: a -> F move;
policy Talk: b -> O talk;
policy Go: !a & b -> O move;
)";
  std::mt19937 rng(20261214);
  const Dynamics kinds[] = {Dynamics::Free, Dynamics::Sticky, Dynamics::Fixed, Dynamics::Operator,
                            Dynamics::Never};
  int models = 0, decided = 0;
  for (int round = 0; round < 220; ++round) {
    int leaves = 0;
    std::string body = random_tree(rng, 0, leaves);
    std::map<std::string, LeafSpec> specs;
    for (int i = 0; i < leaves; ++i) {
      LeafSpec s;
      int what = static_cast<int>(rng() % 4);
      if (what == 0) {
        s.reads = rng() % 2 ? "a" : "b";
      } else {
        s.performs = what == 1 ? "move" : "talk";
        s.outcomes = static_cast<bt::StatusMask>(1 + rng() % 7) << 1;  // non-empty subset
        s.gated = rng() % 5 != 0;
        if (rng() % 3 == 0) s.effects = {{"done", true}};
      }
      specs["L" + std::to_string(i)] = s;
    }
    std::map<std::string, Dynamics> dynamics = {
        {"a", kinds[rng() % 5]},
        {"b", kinds[rng() % 5]},
        {"done", rng() % 2 ? Dynamics::Never : kinds[rng() % 5]}};
    TestMission m(policies, body, specs, dynamics,
                  {always("no-move-on-a", "!(a & executing(move))"),
                   reachable("success", "status(root) == SUCCESS"),
                   reachable("done-late", "done & ticks >= 2"),
                   respond("talk-on-b", "b", "executing(talk)", 1),
                   // Atoms mixed with the tick's result: the engine sees valuations only
                   // through `a & !b | !a & b`, `a <-> b` and `a & done` (its quotient).
                   always("no-move-on-one-of-a-b",
                          "!((a & !b | !a & b) & executing(move)) | executing(talk)"),
                   respond("talk-when-a-iff-b", "a <-> b", "executing(talk) | (a & done)", 1)},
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
}

}  // namespace
}  // namespace pdbt::mc::test
