// The environment quotient: valuations the tree, the gate and the properties cannot tell apart
// are explored once, and the verdicts stay those of the full enumeration.
#include "mc_fixture.hpp"
#include "pdbt/mc/property_observables.hpp"

namespace pdbt::mc::test {
namespace {

// Twelve hazards, each forbidding move; the tree never reads them.
std::string hazard_policies() {
  std::string atoms = "atoms { ", policies;
  for (int h = 1; h <= 12; ++h) {
    atoms += (h > 1 ? ", h" : "h") + std::to_string(h);
    policies += "policy P" + std::to_string(h) + ": h" + std::to_string(h) + " -> F move;\n";
  }
  return atoms + " }\nactions { move }\n" + policies;
}

std::map<std::string, Dynamics> all_free() {
  std::map<std::string, Dynamics> d;
  for (int h = 1; h <= 12; ++h) d["h" + std::to_string(h)] = Dynamics::Free;
  return d;
}

std::string any_hazard() {
  std::string f;
  for (int h = 1; h <= 12; ++h) f += (h > 1 ? " | h" : "h") + std::to_string(h);
  return "(" + f + ")";
}

bt::Formula formula(const TestMission& m, const std::string& text) {
  auto f = bt::parse_formula(text, m.scope, {});
  EXPECT_TRUE(f.ok());
  return f.ok() ? *f.value : bt::Formula{};
}

TEST(PropertyObservables, AreTheMaximalSubFormulasOverAtomsAlone) {
  TestMission m(hazard_policies(), R"(<X name="A"/>)", {}, all_free(), {}, no_builtins());
  ASSERT_TRUE(m.ok);
  const bt::Formula f = formula(m, "!((h1 | h2) & executing(move)) | (h3 & !h4) | forbidden(move)");
  const std::vector<int> roots = atom_only_roots(f);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(f.nodes[static_cast<std::size_t>(roots[0])].op, bt::FormulaOp::Or);   // h1 | h2
  EXPECT_EQ(f.nodes[static_cast<std::size_t>(roots[1])].op, bt::FormulaOp::And);  // h3 & !h4
  EXPECT_TRUE(atom_only_roots(formula(m, "executing(move) & ticks > 2")).empty());
  EXPECT_EQ(atom_only_roots(formula(m, "h1")).size(), 1u);
}

TEST(McQuotient, HazardsSeenOnlyThroughOneDisjunctionGiveTwoChoices) {
  // 2^12 valuations; the gate sees "move forbidden or not", the property "any hazard or not":
  // the same two classes, so two representatives.
  TestMission m(hazard_policies(), R"(<X name="A"/>)",
                {{"A", LeafSpec{"move", bt::kAnyOutcome, "", true, {}}}}, all_free(),
                {always("never-move-near-hazard", "!(" + any_hazard() + " & executing(move))")},
                no_builtins(), true);
  ASSERT_TRUE(m.ok);
  const McModel::Environment env = m.model->environment(true, 0);
  EXPECT_EQ(m.model->choices(env.base, env.open).size(), 2u);
  McResult r = check_explicit(*m.model);
  EXPECT_EQ(r.properties[0].verdict, Verdict::Holds);
}

TEST(McQuotient, AnUngatedActionNearAHazardIsStillFound) {
  // Without the gate the statuses still split the valuations in two, but the property must
  // find the class where a hazard is present and move runs; with `h3 & !h4` it must pick a
  // representative where exactly that holds.
  TestMission m(hazard_policies(), R"(<X name="A"/>)",
                {{"A", LeafSpec{"move", bt::kAnyOutcome, "", false, {}}}}, all_free(),
                {always("never-move-near-hazard", "!(" + any_hazard() + " & executing(move))"),
                 always("never-move-at-h3-without-h4", "!(h3 & !h4 & executing(move))")},
                no_builtins(), true);
  ASSERT_TRUE(m.ok);
  McResult r = check_explicit(*m.model);
  for (const PropertyResult& p : r.properties) {
    EXPECT_EQ(p.verdict, Verdict::Violated) << p.name;
    ASSERT_TRUE(p.trace.has_value()) << p.name;
    EXPECT_NE(replay_trace(*m.model, *p.trace, m.property(p.name)), bt::TickOutcome::None);
  }
  const auto& facts = r.properties[1].trace->steps[0].facts;
  EXPECT_TRUE(facts[static_cast<std::size_t>(*m.policies.find_atom("h3"))]);
  EXPECT_FALSE(facts[static_cast<std::size_t>(*m.policies.find_atom("h4"))]);
}

}  // namespace
}  // namespace pdbt::mc::test
