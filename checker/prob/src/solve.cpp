// The solvers' entry points (solve.hpp): graph pre-computation, then DTMC or MDP.
#include "pdbt/prob/solve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solvers.hpp"

namespace pdbt::prob {

Answer reach_probability(const Chain& chain, std::uint32_t target, const SolveOptions& options) {
  Answer answer;
  if (!chain.deterministic()) {
    const auto [min_lo, min_hi] = detail::interval_iteration(chain, target, false, options, answer);
    const auto [max_lo, max_hi] = detail::interval_iteration(chain, target, true, options, answer);
    answer.min = (min_lo + min_hi) / 2;
    answer.max = (max_lo + max_hi) / 2;
    answer.error_bound = std::max(min_hi - min_lo, max_hi - max_lo) / 2;
    if (answer.method.empty()) answer.method = "graph";
    return answer;
  }
  const StateSet zero = prob0_max(chain, target), one = prob1_min(chain, target);
  const auto s0 = static_cast<std::size_t>(chain.initial);
  answer.method = "graph";
  if (zero[s0] || one[s0]) {
    answer.min = answer.max = one[s0] ? 1.0 : 0.0;
    return answer;
  }
  const detail::Undecided u = detail::undecided(zero, one);
  const std::vector<double> x = detail::solve_dtmc_reach(chain, target, one, u, options, answer);
  answer.min = answer.max = x[static_cast<std::size_t>(u.index[s0])];
  if (answer.converged) return answer;
  // The solve could not be certified: interval iteration's bounds are sound at every step,
  // within a work budget (its iterations can be many on an ill-conditioned chain).
  constexpr std::size_t kFallbackEdgeVisits = 4'000'000'000;
  SolveOptions capped = options;
  capped.max_iterations = std::min(
      options.max_iterations, kFallbackEdgeVisits / std::max<std::size_t>(1, chain.edges.size()));
  Answer fallback;
  const auto [lo, hi] = detail::interval_iteration(chain, target, false, capped, fallback);
  fallback.min = fallback.max = (lo + hi) / 2;
  fallback.error_bound = std::nextafter(std::max(hi - fallback.min, fallback.min - lo), kInfinity);
  return fallback;
}

namespace {

// The rounding of k products: each new value is a sum of at most d rounded products of
// numbers in [0, 1] (d the most edges of a choice), off by at most gamma_d = d u / (1 - d u)
// times rho, the largest probability mass of a choice as stored; the errors carried from the
// previous product are scaled by at most rho (min and max do not enlarge them). After k
// products: gamma_d rho (1 + rho + ... + rho^(k - 1)).
double products_rounding_bound(const Chain& chain, int k) {
  std::size_t d = 1;
  long double rho = 0;
  for (std::size_t c = 0; c < chain.choices(); ++c) {
    d = std::max<std::size_t>(d, static_cast<std::size_t>(chain.end(c) - chain.begin(c)));
    long double mass = 0;
    for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) mass += e->p;
    rho = std::max(rho, mass);
  }
  constexpr long double u = std::numeric_limits<double>::epsilon() / 2;
  const long double gamma = static_cast<long double>(d) * u / (1 - static_cast<long double>(d) * u);
  long double carried = 0;
  for (int j = 0; j < k; ++j) carried = carried * rho + gamma * rho;
  const auto bound = static_cast<double>(carried * (1 + 4 * u));
  return k > 0 ? std::nextafter(bound, kInfinity) : 0.0;
}

}  // namespace

Answer bounded_reach_probability(const Chain& chain, std::uint32_t target, int k,
                                 ReachPoints* points) {
  // x_j(s): the probability (min / max) of hitting the target within j ticks from s.
  Answer answer;
  answer.method = "K products";
  std::vector<double> lo(chain.states(), 0.0), hi(chain.states(), 0.0), next_lo(lo), next_hi(hi);
  for (int j = 0; j < k; ++j) {
    for (std::size_t s = 0; s < chain.states(); ++s) {
      double best_lo = 1, best_hi = 0;
      for (std::size_t c = chain.first_choice(s); c < chain.end_choice(s); ++c) {
        double vlo = 0, vhi = 0;
        for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
          if (e->labels & target) {
            vlo += e->p;
            vhi += e->p;
          } else if (e->target != kEnd) {
            vlo += e->p * lo[static_cast<std::size_t>(e->target)];
            vhi += e->p * hi[static_cast<std::size_t>(e->target)];
          }
        }
        best_lo = std::min(best_lo, vlo);
        best_hi = std::max(best_hi, vhi);
      }
      next_lo[s] = best_lo;
      next_hi[s] = best_hi;
    }
    lo.swap(next_lo);
    hi.swap(next_hi);
    if (points) {
      points->min.push_back(lo[static_cast<std::size_t>(chain.initial)]);
      points->max.push_back(hi[static_cast<std::size_t>(chain.initial)]);
    }
  }
  answer.iterations = static_cast<std::size_t>(std::max(k, 0));
  answer.error_bound = products_rounding_bound(chain, k);
  answer.min = lo[static_cast<std::size_t>(chain.initial)];
  answer.max = hi[static_cast<std::size_t>(chain.initial)];
  return answer;
}

Answer expected_ticks(const Chain& chain, std::uint32_t target, const SolveOptions& options) {
  Answer answer;
  const auto s0 = static_cast<std::size_t>(chain.initial);
  if (chain.deterministic()) {
    const StateSet one = prob1_min(chain, target);
    answer.method = "graph";
    if (!one[s0]) {
      answer.min = answer.max = kInfinity;
      return answer;
    }
    // Number the states that hit the target almost surely: "undecided" = neither excluded
    // (none is) nor outside `one`.
    StateSet outside = one;
    for (char& m : outside) m = !m;
    const detail::Undecided u = detail::undecided(StateSet(one.size(), 0), outside);
    const std::vector<double> x = detail::solve_dtmc_ticks(chain, target, u, answer);
    answer.min = answer.max = x[static_cast<std::size_t>(u.index[s0])];
    return answer;
  }
  // Max: infinite unless every scheduler hits the target almost surely; min: unless some does.
  const StateSet all = prob1_min(chain, target), some = prob1_max(chain, target);
  Answer max_answer, min_answer;
  auto [max_lo, max_hi] =
      all[s0] ? detail::policy_iteration_ticks(chain, target, true, all, options, max_answer)
              : std::pair{kInfinity, kInfinity};
  auto [min_lo, min_hi] =
      some[s0] ? detail::policy_iteration_ticks(chain, target, false, some, options, min_answer)
               : std::pair{kInfinity, kInfinity};
  auto middle = [](double lo, double hi) { return std::isinf(hi) ? hi : (lo + hi) / 2; };
  auto half = [](double lo, double hi) { return std::isinf(lo) ? 0.0 : (hi - lo) / 2; };
  answer.max = middle(max_lo, max_hi);
  answer.min = middle(min_lo, min_hi);
  answer.method = "policy iteration";
  answer.iterations = std::max(max_answer.iterations, min_answer.iterations);
  answer.error_bound = std::max(half(max_lo, max_hi), half(min_lo, min_hi));
  answer.converged = max_answer.converged && min_answer.converged;
  return answer;
}

}  // namespace pdbt::prob
