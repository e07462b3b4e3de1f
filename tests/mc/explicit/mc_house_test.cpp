// Golden counterexamples and witnesses of the bundled house search (specs/house_search): the
// explicit engine's verdict per property, the shortest trace length (no shorter trace exists:
// a search bounded one tick below finds nothing), the trace itself pinned as text in
// tests/mc/explicit/golden/, and every trace replayed through the bt/ executor reproducing the
// outcome. Set PDBT_UPDATE_GOLDEN=1 to rewrite the golden files after a deliberate change.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "pdbt/bt/mission.hpp"
#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/model.hpp"

namespace pdbt::mc::test {
namespace {

const std::string kGolden = std::string(PDBT_SOURCE_DIR) + "/tests/mc/explicit/golden/";

// The house mission with a chosen subset of its properties (a test checks a few at a time so
// that each stays fast; the full run is bench_mc_house).
struct House {
  bt::LoadedMission mission;
  bt::PropertySet all;
  bt::PropertySet properties;
  std::shared_ptr<McModel> model;

  explicit House(const std::vector<std::string>& names) {
    auto loaded =
        bt::load_mission(std::string(PDBT_SOURCE_DIR) + "/specs/house_search/mission.json");
    for (const auto& d : loaded.diagnostics) ADD_FAILURE() << logic::format(d);
    mission = std::move(*loaded.value);
    auto compiled = bt::compile_properties(mission.mission.properties, mission.property_scope(),
                                           mission.mission.builtins);
    for (const auto& d : compiled.diagnostics) ADD_FAILURE() << logic::format(d);
    all = *compiled.value;
    for (const auto& name : names) {
      for (const auto& p : all.properties) {
        if (p.name != name) continue;
        properties.properties.push_back(p);
        if (p.form == bt::PropertyForm::Respond) {
          properties.properties.back().counter = static_cast<int>(properties.counter_count());
          properties.counter_limits.push_back(p.within);
        }
      }
    }
    EXPECT_EQ(properties.properties.size(), names.size());
    auto m = McModel::create(spec_of(mission, properties));
    for (const auto& d : m.diagnostics) ADD_FAILURE() << logic::format(d);
    model = *m.value;
  }
};

// A trace as stable, readable text: per tick the true facts and orders, the effective
// statuses, the oracle's answers, the root's return and the actions executed.
std::string trace_text(const House& h, const Counterexample& trace) {
  const auto& policies = h.mission.policies;
  const bt::Tree& tree = h.mission.tree;
  std::ostringstream out;
  for (const TraceStep& step : trace.steps) {
    out << "tick " << step.tick << ": root " << bt::to_string(step.result.root) << "\n  true:";
    for (std::size_t a = 0; a < step.facts.size(); ++a) {
      if (step.facts[a]) out << " " << policies.atoms[a].name;
    }
    out << "\n  statuses:";
    for (std::size_t x = 0; x < step.statuses.size(); ++x) {
      out << " " << policies.actions[x].name << "=" << logic::to_string(step.statuses[x]);
    }
    out << "\n";
    for (const bt::OracleChoice& c : step.choices) {
      out << "  oracle " << tree.nodes[static_cast<std::size_t>(c.node)].path << " "
          << (c.gate ? (c.open ? "open" : "closed") : bt::to_string(c.outcome)) << "\n";
    }
    for (int n : step.result.executed) {
      const bt::Node& node = tree.nodes[static_cast<std::size_t>(n)];
      out << "  executed " << policies.actions[static_cast<std::size_t>(node.leaf.performs)].name
          << " by " << node.path << "\n";
    }
    for (int n : step.result.gated) {
      out << "  gated " << tree.nodes[static_cast<std::size_t>(n)].path << "\n";
    }
  }
  out << "cause: " << trace.cause << "\n";
  return out.str();
}

void expect_golden(const std::string& name, const std::string& text) {
  std::string file = name;  // obligation-discharged(move) -> obligation-discharged-move
  for (char& c : file) c = c == '(' ? '-' : c;
  std::erase(file, ')');
  const std::string path = kGolden + "house_" + file + ".txt";
  if (std::getenv("PDBT_UPDATE_GOLDEN")) {
    std::ofstream(path) << text;
    return;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << "missing golden file " << path << " (PDBT_UPDATE_GOLDEN=1 writes it)";
  std::stringstream golden;
  golden << in.rdbuf();
  EXPECT_EQ(text, golden.str()) << "the trace of " << name << " changed (" << path << ")";
}

struct Expected {
  std::string property;
  Verdict verdict;
  int ticks;  // shortest trace length
  bt::TickOutcome outcome;
};

void check_golden(const std::vector<Expected>& expected) {
  std::vector<std::string> names;
  for (const auto& e : expected) names.push_back(e.property);
  House h(names);
  McResult result = check_explicit(*h.model);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Expected& e = expected[i];
    const PropertyResult& r = result.properties[i];
    SCOPED_TRACE(e.property);
    EXPECT_EQ(r.verdict, e.verdict);
    EXPECT_FALSE(r.bound);
    ASSERT_TRUE(r.trace);
    EXPECT_EQ(static_cast<int>(r.trace->steps.size()), e.ticks);
    EXPECT_EQ(replay_trace(*h.model, *r.trace, static_cast<int>(i)), e.outcome)
        << "the trace does not reproduce through the executor";
    expect_golden(e.property, trace_text(h, *r.trace));
  }
  // Shortest: one tick less decides nothing.
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (expected[i].ticks <= 1) continue;
    House one({expected[i].property});
    ExplicitOptions options;
    options.max_depth = expected[i].ticks - 1;
    const PropertyResult r = check_explicit(*one.model, options).properties[0];
    EXPECT_FALSE(r.trace) << expected[i].property << " has a shorter trace";
    EXPECT_EQ(r.bound, expected[i].ticks - 1) << expected[i].property;
  }
}

TEST(McHouse, DangerousObjectsAndFireOrBombAreNotAnsweredInTime) {
  check_golden({{"report-every-dangerous-object", Verdict::Violated, 2, bt::TickOutcome::Violated},
                {"leave-on-fire-or-bomb", Verdict::Violated, 2, bt::TickOutcome::Violated}});
}

TEST(McHouse, ObligationsAreLeftUndischargedWhenTheMissionEnds) {
  check_golden(
      {{"obligation-discharged(move)", Verdict::Violated, 1, bt::TickOutcome::Violated},
       {"obligation-discharged(communicate)", Verdict::Violated, 2, bt::TickOutcome::Violated},
       {"obligation-discharged(search)", Verdict::Violated, 1, bt::TickOutcome::Violated}});
}

TEST(McHouse, RoomElevenAndTheFailSafeAreReachable) {
  check_golden({{"can-finish-in-room-11", Verdict::Holds, 1, bt::TickOutcome::Witnessed},
                {"fail-safe-reachable", Verdict::Holds, 1, bt::TickOutcome::Witnessed}});
}

}  // namespace
}  // namespace pdbt::mc::test

namespace pdbt::mc::test {
namespace {

// The complete search of the always properties (about 1 s CPU: the house's whole state space
// without monitor counters).
TEST(McHouse, TheTreeHonoursItsProhibitionsInEveryRun) {
  const std::vector<std::string> names = {"never-move-near-boobytrap",
                                          "never-search-near-boobytrap",
                                          "fail-safe-only-when-mission-fails",
                                          "prohibition-respected",
                                          "no-reachable-conflict",
                                          "tick-terminates"};
  House h(names);
  McResult result = check_explicit(*h.model);
  EXPECT_TRUE(result.stats.complete);
  ASSERT_EQ(result.stats.passes.size(), 1u);
  for (const PropertyResult& r : result.properties) {
    EXPECT_EQ(r.verdict, Verdict::Holds) << r.name;
    EXPECT_FALSE(r.bound) << r.name;
    EXPECT_FALSE(r.trace) << r.name;
  }
}

}  // namespace
}  // namespace pdbt::mc::test
