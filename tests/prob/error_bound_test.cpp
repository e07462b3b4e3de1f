// The solvers' error bounds hold the true error on ill-conditioned chains: a lazy symmetric
// walk that moves with a tiny probability, whose exact values are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "chains.hpp"
#include "pdbt/prob/solve.hpp"

namespace pdbt::prob::test {
namespace {

// States 0..n-1; each moves left or right with probability q and otherwise stays. Left of 0
// the run ends (or hits, when `hit_both_ends`); right of n-1 it hits.
Chain lazy_walk(int n, double q, bool hit_both_ends, int initial) {
  std::vector<std::vector<Choice>> states(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) {
    const Edge left = s > 0 ? to(s - 1, q) : (hit_both_ends ? hit(q) : end(q));
    const Edge right = s + 1 < n ? to(s + 1, q) : hit(q);
    states[static_cast<std::size_t>(s)] = {{left, right, to(s, 1 - 2 * q)}};
  }
  Chain c = chain_of(states);
  c.initial = initial;
  return c;
}

TEST(ReachProbability, ErrorBoundHoldsTheTrueErrorOnAnIllConditionedChain) {
  // Moving left or right is equally likely, whatever the stay weight: P(hit from s) is
  // (s + 1) / (n + 1) exactly (gambler's ruin), for the chain as stored.
  const int n = 30'000;
  for (int initial : {0, n / 3}) {
    const Chain c = lazy_walk(n, std::ldexp(1.0, -23), false, initial);
    const Answer a = reach_probability(c, kGoal);
    const long double exact = (initial + 1.0L) / (n + 1.0L);
    const long double error = std::fabs(a.max - exact);
    EXPECT_LE(error, a.error_bound) << "initial " << initial << ", value " << a.max;
    EXPECT_LE(a.error_bound, 1e-6 * exact) << "the bound is sound but should stay useful";
    EXPECT_TRUE(a.converged);
  }
}

TEST(ExpectedTicks, ErrorBoundHoldsTheTrueErrorOnAnIllConditionedChain) {
  // Hit at both ends: from s the walk needs (s + 1)(n - s) moves, each taking 1 / (2q) ticks
  // on average, with 2q the move probability as stored.
  const int n = 30'000;
  const double q = std::ldexp(1.0, -23);  // 1 - 2q is exact: the rows sum to 1
  const int initial = n / 2;
  const Chain c = lazy_walk(n, q, true, initial);
  const Answer a = expected_ticks(c, kGoal);
  const long double move = 1.0L - static_cast<long double>(1 - 2 * q);
  const long double exact = (initial + 1.0L) * (n - initial) / move;
  EXPECT_LE(std::fabs(a.max - exact), a.error_bound) << "value " << a.max;
  EXPECT_LE(a.error_bound, 1e-6 * exact);
}

TEST(ReachProbability, AnUncertifiedSolveFallsBackToIntervalIterationsSoundBounds) {
  // One BiCGSTAB iteration leaves x far from the solution: no box certifies, and interval
  // iteration (here also cut after one sweep) answers with bounds that still hold.
  const int n = 2000;
  const Chain c = lazy_walk(n, 0.25, false, n / 2);
  SolveOptions options;
  options.direct_limit = 0;
  options.max_iterations = 1;
  const Answer a = reach_probability(c, kGoal, options);
  EXPECT_EQ(a.method, "interval iteration");
  EXPECT_FALSE(a.converged);
  const long double exact = (n / 2 + 1.0L) / (n + 1.0L);
  EXPECT_LE(std::fabs(a.max - exact), a.error_bound);
}

TEST(BoundedReach, ErrorBoundHoldsTheRoundingOfTheProducts) {
  // 0 hits with 1/3, ends with 1/3, loops with 1/3 (none exact in binary): the long double
  // recursion is a reference a thousand times finer than the bound.
  const Chain c = chain_of({{{hit(1.0 / 3), end(1.0 / 3), to(0, 1.0 / 3)}}});
  const int k = 200;
  const Answer a = bounded_reach_probability(c, kGoal, k);
  long double x = 0;
  for (int j = 0; j < k; ++j) x = static_cast<long double>(1.0 / 3) * (1 + x);
  EXPECT_GT(a.error_bound, 0);
  EXPECT_LE(std::fabs(a.max - x), a.error_bound);
  EXPECT_LE(a.error_bound, 1e-12);
}

}  // namespace
}  // namespace pdbt::prob::test
