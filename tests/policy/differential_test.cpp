// The Z3 checker against brute force over every situation (logic::Evaluator), on generated sets:
// status, unresolved conflicts, overrides, findings, and minimality of every witness.
#include <gtest/gtest.h>

#include <random>

#include "brute_force.hpp"
#include "random_sets.hpp"

using namespace pdbt;

namespace {
std::string dump(const logic::PolicySet& set) {
  std::string out;
  auto names = set.atom_names();
  for (const auto& a : set.axioms) out += "axiom " + a.description + "\n";
  for (const auto& c : set.constraints) out += "constraint " + c.text + "\n";
  for (const auto& g : set.exclusives) {
    out += "exclusive";
    for (int x : g.actions) out += " " + set.actions[static_cast<std::size_t>(x)].name;
    out += "\n";
  }
  for (const auto& p : set.policies) {
    out += "policy " + p.name + " at L" + std::to_string(p.level) + ": " +
           p.condition.to_string(names) + " ->";
    for (const auto& l : p.head) out += " " + logic::to_string(set, l);
    out += "\n";
  }
  return out;
}

std::set<reference::LiteralPair> reported(const policy::CheckResult& r, bool overridden) {
  std::set<reference::LiteralPair> out;
  for (const auto& c : r.conflicts) {
    if (c.overridden == overridden)
      out.insert({c.first_policy, c.first_literal, c.second_policy, c.second_literal});
  }
  return out;
}
}  // namespace

TEST(Differential, CheckerAgreesWithBruteForceOnGeneratedSets) {
  std::mt19937 rng(20261213);
  policy::Solver solver;
  int conflicts = 0, overrides = 0, findings = 0;
  for (int round = 0; round < 1000; ++round) {
    logic::PolicySet set = reference::random_policy_set(rng);
    reference::BruteForce bf = reference::brute_force(set);
    policy::CheckResult r = policy::check(set, {}, solver);
    SCOPED_TRACE("round " + std::to_string(round) + "\n" + dump(set));
    ASSERT_FALSE(r.internal_error) << *r.internal_error;
    ASSERT_EQ(r.status,
              bf.unresolved.empty() ? policy::Status::Consistent : policy::Status::Conflicting);
    ASSERT_EQ(reported(r, false), bf.unresolved);
    ASSERT_EQ(reported(r, true), bf.overrides);
    std::set<std::pair<int, policy::Finding::Kind>> got;
    for (const auto& f : r.findings) got.insert({f.policy, f.kind});
    ASSERT_EQ(got, bf.findings);
    for (const auto& c : r.conflicts) {
      ASSERT_EQ(reference::witness_problem(set, bf, c), "")
          << c.first_policy << "/" << c.second_policy << (c.overridden ? " override" : " conflict");
    }
    conflicts += static_cast<int>(bf.unresolved.size());
    overrides += static_cast<int>(bf.overrides.size());
    findings += static_cast<int>(bf.findings.size());
  }
  // The generator must exercise every kind of answer, or the comparison proves little.
  EXPECT_GT(conflicts, 200);
  EXPECT_GT(overrides, 200);
  EXPECT_GT(findings, 200);
}
