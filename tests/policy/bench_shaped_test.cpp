// The checker's fast paths (syntactic compatibility cones, concrete evidence for findings) on
// sets shaped like the benchmark's (bench/policy_generator.hpp: zone chains, ontology forests,
// conjunctive conditions, planted clashes, vacuous policies), small enough for brute force:
// status, conflicts, overrides, findings and witness minimality must equal the enumeration.
#include <gtest/gtest.h>

#include "../../bench/policy_generator.hpp"
#include "brute_force.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/policy_writer.hpp"

using namespace pdbt;

TEST(BenchShaped, CheckerAgreesWithBruteForceOnZoneChainSets) {
  policy::Solver solver;
  int conflicts = 0, overrides = 0, findings = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    bench::PolicyBenchShape shape;
    shape.policies = 200;
    shape.atoms = 10;
    shape.actions = 4;
    shape.levels = 3;
    shape.seed = seed;
    logic::PolicySet set = bench::generate_policy_set(shape);
    // Brute-force redundancy costs policies^2 * situations: keep the first 48 policies and the
    // planted clashing one (policy 199), whose cell-mates are among them.
    logic::Policy planted = set.policies[199];
    set.policies.resize(48);
    set.policies.push_back(planted);
    reference::BruteForce bf = reference::brute_force(set);
    policy::CheckResult r = policy::check(set, {}, solver);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_FALSE(r.internal_error) << *r.internal_error;
    std::set<reference::LiteralPair> unresolved, overridden;
    for (const auto& c : r.conflicts) {
      (c.overridden ? overridden : unresolved)
          .insert({c.first_policy, c.first_literal, c.second_policy, c.second_literal});
      ASSERT_EQ(reference::witness_problem(set, bf, c), "");
    }
    ASSERT_EQ(unresolved, bf.unresolved);
    ASSERT_EQ(overridden, bf.overrides);
    std::set<std::pair<int, policy::Finding::Kind>> got;
    for (const auto& f : r.findings) got.insert({f.policy, f.kind});
    ASSERT_EQ(got, bf.findings);
    conflicts += static_cast<int>(bf.unresolved.size());
    overrides += static_cast<int>(bf.overrides.size());
    findings += static_cast<int>(bf.findings.size());
  }
  // Every kind of answer must occur, or the comparison proves little.
  EXPECT_GT(conflicts, 0);
  EXPECT_GT(overrides, 0);
  EXPECT_GT(findings, 0);
  std::printf("bench-shaped: %d unresolved, %d overrides, %d findings\n", conflicts, overrides,
              findings);
}

// The numeric bench shape names its comparisons as the parser does: the written set parses
// back (to the comparisons its policies use; the generator also makes some no policy keeps),
// and checking it finds the same conflicts as the generated one.
TEST(BenchShaped, NumericSetRoundTripsThroughTheWriterAndChecksTheSame) {
  bench::PolicyBenchShape shape;
  shape.policies = 1000;
  shape.atoms = 200;
  shape.numeric = 0.3;
  logic::PolicySet set = bench::generate_policy_set(shape);
  ASSERT_GT(set.comparisons.size(), 100u);
  auto back = logic::parse_policy_text(logic::write_policy_text(set), "generated.policy");
  ASSERT_TRUE(back.ok()) << logic::format(back.diagnostics.at(0));
  ASSERT_GT(back.value->comparisons.size(), set.comparisons.size() * 9 / 10);
  for (const auto& c : back.value->comparisons) {
    const auto& name = back.value->atoms[static_cast<std::size_t>(c.atom)].name;
    ASSERT_TRUE(set.find_atom(name).has_value()) << name;
  }
  policy::CheckResult a = policy::check(set);
  policy::CheckResult b = policy::check(*back.value);
  ASSERT_FALSE(a.internal_error) << *a.internal_error;
  EXPECT_EQ(a.status, policy::Status::Conflicting);
  EXPECT_EQ(a.conflicts.size(), b.conflicts.size());
  EXPECT_EQ(a.findings.size(), b.findings.size());
}
