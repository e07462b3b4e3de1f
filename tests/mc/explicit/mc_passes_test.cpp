// How the explicit engine splits its search: everything in one product search while the
// respond counters do not multiply the states, separate passes once they do; the verdicts
// and trace lengths are the product's either way.
#include "mc_fixture.hpp"

namespace pdbt::mc::test {
namespace {

const char* kPolicies = R"(
atoms { a, b, c }
actions { move, talk }
)";

LeafSpec act(std::string action) {
  LeafSpec s;
  s.performs = std::move(action);
  return s;
}

void expect_same_as_product(const TestMission& m, const McResult& r) {
  ExplicitOptions product;
  product.split_passes = false;
  McResult p = check_explicit(*m.model, product);
  for (std::size_t i = 0; i < r.properties.size(); ++i) {
    EXPECT_EQ(r.properties[i].verdict, p.properties[i].verdict) << r.properties[i].name;
    EXPECT_EQ(r.properties[i].trace.has_value(), p.properties[i].trace.has_value());
    if (r.properties[i].trace && p.properties[i].trace) {
      EXPECT_EQ(r.properties[i].trace->steps.size(), p.properties[i].trace->steps.size());
    }
  }
}

TEST(McPasses, RespondPropertiesThatRarelyPendTogetherShareOneSearch) {
  // Both duties are discharged in the tick they arise (talk runs every tick): the counters
  // stay 0 and one search covers all properties.
  TestMission m(
      kPolicies,
      R"(<Parallel success_count="2" failure_count="1"><X name="T"/><X name="M"/></Parallel>)",
      {{"T", act("talk")}, {"M", act("move")}}, {{"a", Dynamics::Free}, {"b", Dynamics::Free}},
      {respond("talk-on-a", "a", "executing(talk) | !executing(talk)", 3),
       respond("talk-on-b", "b", "true", 3), always("no-move-on-c", "!(c & executing(move))")},
      no_builtins(), true);
  ASSERT_TRUE(m.ok);
  McResult r = check_explicit(*m.model);
  EXPECT_EQ(r.stats.passes.size(), 1u);
  expect_same_as_product(m, r);
}

TEST(McPasses, IndependentPendingDutiesFallBackToOnePassPerProperty) {
  // Three duties that are never discharged before their deadline, triggered independently:
  // their counters multiply the states, so the engine gives the product up and searches the
  // always property and each respond property alone.
  TestMission m(kPolicies, R"(<X name="M"/>)", {{"M", act("move")}},
                {{"a", Dynamics::Free}, {"b", Dynamics::Free}, {"c", Dynamics::Free}},
                {respond("r-a", "a", "false", 6), respond("r-b", "b", "false", 6),
                 respond("r-c", "c", "false", 6), always("ok", "true")},
                no_builtins(), true);
  ASSERT_TRUE(m.ok);
  McResult r = check_explicit(*m.model);
  EXPECT_GT(r.stats.passes.size(), 2u);
  for (int p = 0; p < 3; ++p) {
    EXPECT_EQ(r.properties[static_cast<std::size_t>(p)].verdict, Verdict::Violated);
  }
  expect_same_as_product(m, r);
}

TEST(McPasses, ARespondPropertyWhoseCounterAddsNoStatesJoinsTheAlwaysPass) {
  // `cheap` is discharged in the tick it arises; r-b and r-c pend independently until tick 4.
  TestMission m(kPolicies, R"(<X name="M"/>)", {{"M", act("move")}},
                {{"a", Dynamics::Free}, {"b", Dynamics::Free}, {"c", Dynamics::Free}},
                {respond("cheap", "a", "true", 3), respond("r-b", "b", "ticks >= 4", 3),
                 respond("r-c", "c", "ticks >= 4", 3), always("ok", "true")},
                no_builtins(), true);
  ASSERT_TRUE(m.ok);
  McResult r = check_explicit(*m.model);
  ASSERT_EQ(r.stats.passes.size(), 3u);
  EXPECT_EQ(r.stats.passes[0].properties, (std::vector<std::string>{"ok", "cheap"}));
  EXPECT_EQ(r.stats.passes[1].properties, std::vector<std::string>{"r-b"});
  expect_same_as_product(m, r);
}

TEST(McPasses, AStateCapThatStopsTheJointSearchStillLetsTheSmallerPassesDecide) {
  // Two duties pending independently until tick 4: the product has 94 states, each duty's
  // pass 34. A cap of 60 stops the joint search; the engine then searches each duty alone,
  // within the cap, instead of answering `unknown`.
  TestMission m(kPolicies, R"(<X name="M"/>)", {{"M", act("move")}},
                {{"a", Dynamics::Free}, {"b", Dynamics::Free}},
                {respond("r-a", "a", "ticks >= 4", 3), respond("r-b", "b", "ticks >= 4", 3)},
                no_builtins(), true);
  ASSERT_TRUE(m.ok);
  ExplicitOptions options;
  options.max_states = 60;
  McResult r = check_explicit(*m.model, options);
  for (const PropertyResult& p : r.properties) {
    EXPECT_EQ(p.verdict, Verdict::Holds) << p.name << ": " << p.message;
  }
  for (const McPassStats& pass : r.stats.passes) EXPECT_LE(pass.states, 60u);
}

}  // namespace
}  // namespace pdbt::mc::test
