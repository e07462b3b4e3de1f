#pragma once
// The numerical solvers, on one target of a Chain, for the initial state (docs/verification.md,
// "Probabilistic model checking"). States whose value is 0 or 1 come from the graph
// pre-computation (graph.hpp); the solvers see only the others.
//   DTMC, unbounded:  (I - P) x = b over the undecided states, by Eigen's SparseLU; BiCGSTAB
//                     when there are more than SolveOptions::direct_limit of them or LU fails.
//                     The solution is refined (long double residuals) and certified: a box
//                     [x - eps w, x + eps w] checked, with rounding margins, to be mapped into
//                     itself by v -> b + P v, so the exact value lies in it. error_bound: the
//                     box's half-width at the initial state; when no box certifies, interval
//                     iteration answers instead.
//   bounded (within K): K products x <- g + P x (exact up to rounding; per-choice min / max for
//                     an MDP). error_bound: a bound on the products' accumulated rounding
//                     (K gamma_d for rows that sum to at most 1, d the most edges of a choice).
//   MDP, unbounded:   interval iteration (Haddad & Monmege 2014; Baier et al. 2017): a lower
//                     sequence from 0 and an upper one from 1, the upper one deflated on the
//                     maximal end components for Pmax, until upper - lower <= 2 * epsilon at
//                     every undecided state. Both are sound bounds at every step; the answer is
//                     their midpoint and error_bound their half-distance at the initial state.
//   expected ticks:   infinite when the target is hit with probability < 1 (for max: under
//                     some scheduler); else a SparseLU solve of (I - P) x = 1 (DTMC;
//                     certified as above, error_bound infinite when it does not), or for
//                     an MDP policy iteration: each round solves one scheduler's DTMC exactly,
//                     and with δ the largest one-step improvement left the optimum lies in
//                     [V, V / (1 - δ)] (max) or [V / (1 + δ), V] (min), V that scheduler's
//                     value (widened by that solve's certified bound). The answer is the interval's
//                     midpoint and error_bound its half-width: a sound bound.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "pdbt/prob/chain.hpp"

namespace pdbt::prob {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct SolveOptions {
  double epsilon = 1e-12;
  std::size_t max_iterations = 10'000'000;
  std::size_t direct_limit = 2'000'000;  // undecided states solved by SparseLU at most
};

struct Answer {
  double min = 0, max = 0;  // equal for a DTMC; kInfinity for an infinite expectation
  double error_bound = 0;
  std::string method;  // "graph", "sparse LU", "BiCGSTAB", "K products", "interval iteration", ...
  std::size_t iterations = 0;
  bool converged = true;  // false: max_iterations reached (the bounds are still sound)
};

/// P(a transition with `target` in its labels happens) from the initial state.
Answer reach_probability(const Chain& chain, std::uint32_t target,
                         const SolveOptions& options = {});
/// P(hit within j ticks) from the initial state for j = 1..k: min[j - 1], max[j - 1] (equal
/// for a DTMC). The K products of the bounded solver give every point on the way.
struct ReachPoints {
  std::vector<double> min, max;
};

/// The same, within the first `k` ticks; `points`, when given, receives every j <= k.
Answer bounded_reach_probability(const Chain& chain, std::uint32_t target, int k,
                                 ReachPoints* points = nullptr);
/// The expected number of the first tick that hits `target` (ticks from 1).
Answer expected_ticks(const Chain& chain, std::uint32_t target, const SolveOptions& options = {});

}  // namespace pdbt::prob
