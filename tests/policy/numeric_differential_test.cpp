// The Z3 checker on numeric sets against brute force over their situations: one-number
// comparisons over a grid that has a point in every threshold region (exact), comparisons of
// two numbers over the valuations an independent Z3 encoding finds realisable.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "brute_force.hpp"
#include "numeric_sets.hpp"
#include "pdbt/logic/parser.hpp"

using namespace pdbt;

namespace {
std::set<reference::LiteralPair> reported(const policy::CheckResult& r, bool overridden) {
  std::set<reference::LiteralPair> out;
  for (const auto& c : r.conflicts) {
    if (c.overridden == overridden)
      out.insert({c.first_policy, c.first_literal, c.second_policy, c.second_literal});
  }
  return out;
}

std::vector<logic::Valuation> sorted(std::vector<logic::Valuation> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

struct Tally {
  int conflicts = 0, overrides = 0, findings = 0;
};

void compare(const logic::PolicySet& set, const std::vector<logic::Valuation>& situations,
             policy::Solver& solver, Tally& tally) {
  reference::BruteForce bf = reference::brute_force_over(set, situations);
  policy::CheckResult r = policy::check(set, {}, solver);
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
        << c.first_policy << "/" << c.second_policy;
  }
  tally.conflicts += static_cast<int>(bf.unresolved.size());
  tally.overrides += static_cast<int>(bf.overrides.size());
  tally.findings += static_cast<int>(bf.findings.size());
}

void run_rounds(bool multi, int rounds, std::uint32_t seed, Tally& tally) {
  std::mt19937 rng(seed);
  policy::Solver solver;
  for (int round = 0; round < rounds; ++round) {
    std::string text = reference::random_numeric_policy_text(rng, multi);
    SCOPED_TRACE("round " + std::to_string(round) + "\n" + text);
    auto parsed = logic::parse_policy_text(text, "random.policy");
    ASSERT_TRUE(parsed.ok()) << logic::format(parsed.diagnostics.at(0));
    const logic::PolicySet& set = *parsed.value;
    std::vector<logic::Valuation> by_z3 = sorted(reference::z3_situations(set));
    if (!multi) {
      // Both references must agree where the grid is exact.
      ASSERT_EQ(sorted(reference::grid_situations(set)), by_z3);
    }
    compare(set, by_z3, solver, tally);
    if (::testing::Test::HasFatalFailure()) return;
  }
}
}  // namespace

TEST(NumericDifferential, CheckerAgreesWithTheGridOnOneNumberComparisons) {
  Tally tally;
  run_rounds(false, 1000, 20261217, tally);
  EXPECT_GT(tally.conflicts, 100);
  EXPECT_GT(tally.overrides, 100);
  EXPECT_GT(tally.findings, 100);
}

TEST(NumericDifferential, CheckerAgreesWithASecondZ3EncodingOnTwoNumberComparisons) {
  Tally tally;
  // 500 sets: the Z3 reference asks up to 32 queries per set, and the test must stay well inside
  // ctest's 300 s on a loaded machine (1,500 numeric sets in all with the grid test).
  run_rounds(true, 500, 20261218, tally);
  EXPECT_GT(tally.conflicts, 100);
  EXPECT_GT(tally.findings, 100);
}
