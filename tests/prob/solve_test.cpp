// The solvers on hand-built chains with known values, and a 10^5-state chain.
#include <gtest/gtest.h>

#include <cmath>

#include "chains.hpp"
#include "pdbt/prob/solve.hpp"

namespace pdbt::prob::test {
namespace {

TEST(ReachProbability, GeometricLoopIsSolvedExactly) {
  // 0 hits with 1/3, ends with 1/3, loops with 1/3: P = 1/2.
  const Chain c = chain_of({{{hit(1.0 / 3), end(1.0 / 3), to(0, 1.0 / 3)}}});
  const Answer a = reach_probability(c, kGoal);
  EXPECT_NEAR(a.max, 0.5, 1e-12);
  EXPECT_EQ(a.min, a.max);
  EXPECT_EQ(a.method, "sparse LU");
  EXPECT_LE(a.error_bound, 1e-15);
}

TEST(ReachProbability, ASelfLoopOnlyStateGivesZeroByTheGraphAlone) {
  const Chain c = chain_of({{{to(1, 0.25), hit(0.75)}}, {{to(1, 1)}}});
  const Answer a = reach_probability(c, kGoal);
  EXPECT_NEAR(a.max, 0.75, 1e-12);
  const Chain stuck = chain_of({{{to(0, 1)}}});
  const Answer b = reach_probability(stuck, kGoal);
  EXPECT_EQ(b.max, 0);
  EXPECT_EQ(b.method, "graph");
}

TEST(ReachProbability, BiCGSTABAgreesWithSparseLU) {
  const Chain c = chain_of({{{hit(0.2), to(1, 0.8)}}, {{to(0, 0.5), end(0.3), hit(0.2)}}});
  SolveOptions iterative;
  iterative.direct_limit = 0;
  const Answer lu = reach_probability(c, kGoal), it = reach_probability(c, kGoal, iterative);
  EXPECT_EQ(it.method, "BiCGSTAB");
  EXPECT_NEAR(lu.max, it.max, 1e-10);
  // x0 = .2 + .8 x1, x1 = .5 x0 + .2  =>  x0 = .36 / .6
  EXPECT_NEAR(lu.max, 0.6, 1e-12);
}

TEST(BoundedReach, CountsOnlyTheFirstKTicks) {
  const Chain c = chain_of({{{hit(0.5), to(0, 0.5)}}});
  EXPECT_NEAR(bounded_reach_probability(c, kGoal, 1).max, 0.5, 1e-15);
  EXPECT_NEAR(bounded_reach_probability(c, kGoal, 3).max, 0.875, 1e-15);
  EXPECT_EQ(bounded_reach_probability(c, kGoal, 0).max, 0);
}

TEST(BoundedReach, ItsPointsAreTheAnswersForEveryKOnTheWay) {
  // 0 loops with 1/2, hits with 1/4, ends with 1/4: P(within k) = (1 - 2^-k) / 2.
  const Chain c = chain_of({{{to(0, 0.5), hit(0.25), end(0.25)}}});
  ReachPoints points;
  bounded_reach_probability(c, kGoal, 6, &points);
  ASSERT_EQ(points.max.size(), 6u);
  for (int k = 1; k <= 6; ++k) {
    const Answer a = bounded_reach_probability(c, kGoal, k);
    EXPECT_EQ(points.max[k - 1], a.max) << k;
    EXPECT_EQ(points.min[k - 1], a.min) << k;
    EXPECT_NEAR(a.max, 0.5 * (1 - std::pow(0.5, k)), 1e-15) << k;
  }
}

TEST(BoundedReach, AnMdpsPointsAreTheWorstAndTheBestScheduler) {
  // Tick 1 only moves to state 1; from there the best hits at once, the worst never does.
  const Chain c = chain_of({{{to(1, 1)}}, {{hit(1)}, {to(1, 0.5), end(0.5)}}});
  ReachPoints points;
  bounded_reach_probability(c, kGoal, 4, &points);
  EXPECT_EQ(points.max, (std::vector<double>{0, 1, 1, 1}));
  EXPECT_EQ(points.min, (std::vector<double>{0, 0, 0, 0}));
}

TEST(IntervalIteration, MaxEscapesAnEndComponentByDeflation) {
  // States 0 and 1 can bounce between each other for ever (an end component); 0 may also
  // take a risky exit (hit 0.4, end 0.6), 1 a better one (hit 0.7, end 0.3). Pmax = 0.7,
  // Pmin = 0 (bouncing for ever). Without deflation the upper bound would stay at 1.
  const Chain c =
      chain_of({{{to(1, 1)}, {hit(0.4), end(0.6)}}, {{to(0, 1)}, {hit(0.7), end(0.3)}}});
  const Answer a = reach_probability(c, kGoal);
  EXPECT_NEAR(a.max, 0.7, 1e-10);
  EXPECT_EQ(a.min, 0);
  EXPECT_TRUE(a.converged);
  EXPECT_LE(a.error_bound, 1e-11);
}

TEST(IntervalIteration, MinOfTwoRiskyChoices) {
  // 0: a -> hit 1/2, back to 0 1/4, end 1/4 (P = 2/3); b -> hit 1/4, end 3/4 (P = 1/4).
  const Chain c = chain_of({{{hit(0.5), to(0, 0.25), end(0.25)}, {hit(0.25), end(0.75)}}});
  const Answer a = reach_probability(c, kGoal);
  EXPECT_NEAR(a.min, 0.25, 1e-10);
  EXPECT_NEAR(a.max, 2.0 / 3, 1e-10);
}

TEST(ExpectedTicks, IsTheMeanOfAGeometricFirstHit) {
  const Chain c = chain_of({{{hit(0.25), to(0, 0.75)}}});
  EXPECT_NEAR(expected_ticks(c, kGoal).max, 4.0, 1e-12);
}

TEST(ExpectedTicks, IsInfiniteWhenTheTargetMayBeMissed) {
  const Chain c = chain_of({{{hit(0.5), end(0.5)}}});
  EXPECT_TRUE(std::isinf(expected_ticks(c, kGoal).max));
}

TEST(ExpectedTicks, MdpMinAndMax) {
  // 0: a -> hit surely (1 tick); b -> 1, which hits with 1/2 per tick (1 + 2 ticks).
  const Chain c = chain_of({{{hit(1)}, {to(1, 1)}}, {{hit(0.5), to(1, 0.5)}}});
  const Answer a = expected_ticks(c, kGoal);
  EXPECT_NEAR(a.min, 1, 1e-9);
  EXPECT_NEAR(a.max, 3, 1e-9);
}

TEST(ExpectedTicks, MdpErrorBoundCoversTheExactValueWhenHitsAreRare) {
  // One state, two choices: hit with 1e-3 or with 1e-4 per tick, else stay (1000 and 10000
  // ticks). Value iteration creeps towards these; the printed bound must still hold them.
  const Chain c = chain_of({{{hit(1e-3), to(0, 1 - 1e-3)}, {hit(1e-4), to(0, 1 - 1e-4)}}});
  const Answer a = expected_ticks(c, kGoal);
  // The chain's own values: 1 / (1 - p_stay), with p_stay as the double it is.
  const double min = 1 / (1 - (1 - 1e-3)), max = 1 / (1 - (1 - 1e-4));
  EXPECT_LE(std::abs(a.min - min), a.error_bound + 1e-15 * min);
  EXPECT_LE(std::abs(a.max - max), a.error_bound + 1e-15 * max);
  EXPECT_LE(a.error_bound, 1e-6);
}

TEST(ReachProbability, SolvesAHundredThousandStates) {
  // A line 0 -> 1 -> ... -> n-1: each state hits with 1/n, ends with 1/n, else moves on (the
  // last one loops). Checked against the same recurrence solved backwards.
  const int n = 100'000;
  std::vector<std::vector<Choice>> states(n);
  const double q = 1.0 / n;
  for (int s = 0; s < n; ++s) states[s] = {{hit(q), end(q), to(s + 1 < n ? s + 1 : s, 1 - 2 * q)}};
  const Chain c = chain_of(states);
  long double x = q / (2 * q);  // the last state: x = q + (1 - 2q) x
  for (int s = n - 2; s >= 0; --s) x = q + (1 - 2 * q) * x;
  const Answer a = reach_probability(c, kGoal);
  EXPECT_NEAR(a.max, static_cast<double>(x), 1e-9);
}

}  // namespace
}  // namespace pdbt::prob::test
