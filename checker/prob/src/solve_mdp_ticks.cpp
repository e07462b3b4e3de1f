// Expected ticks of an MDP by policy iteration with a sound bound (solvers.hpp).
#include <algorithm>
#include <cmath>
#include <deque>

#include "solvers.hpp"

namespace pdbt::prob::detail {
namespace {

// A choice the scheduler may take inside `one`: every edge hits the target or stays in `one`
// (for max, every choice of a Prob1A state is one).
bool stays(const Chain& chain, std::size_t c, std::uint32_t target, const StateSet& one) {
  return std::all_of(chain.begin(c), chain.end(c), [&](const Edge& e) {
    return (e.labels & target) || (e.target != kEnd && one[static_cast<std::size_t>(e.target)]);
  });
}

// 1 + the expected ticks after choice c under x (per state).
double choice_ticks(const Chain& chain, std::size_t c, std::uint32_t target,
                    const std::vector<double>& x) {
  double v = 1;
  for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
    if (!(e->labels & target) && e->target != kEnd)
      v += e->p * x[static_cast<std::size_t>(e->target)];
  }
  return v;
}

// A scheduler that hits the target almost surely from every state of `one`: each state takes a
// staying choice that may move closer to the target (the attractor of Prob1E).
std::vector<std::size_t> proper_scheduler(const Chain& chain, std::uint32_t target,
                                          const StateSet& one) {
  const std::vector<int> source = choice_sources(chain);
  std::vector<std::vector<std::size_t>> into(chain.states());  // per state: choices entering it
  std::vector<std::size_t> pick(chain.states(), chain.choices());
  std::deque<std::size_t> ranked;
  for (std::size_t c = 0; c < chain.choices(); ++c) {
    const auto s = static_cast<std::size_t>(source[c]);
    if (!one[s] || !stays(chain, c, target, one)) continue;
    for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
      if (e->p <= 0) continue;
      if (e->labels & target) {
        if (pick[s] == chain.choices()) ranked.push_back(s);
        pick[s] = std::min(pick[s], c);
      } else {
        into[static_cast<std::size_t>(e->target)].push_back(c);
      }
    }
  }
  while (!ranked.empty()) {
    const std::size_t t = ranked.front();
    ranked.pop_front();
    for (std::size_t c : into[t]) {
      const auto s = static_cast<std::size_t>(source[c]);
      if (pick[s] != chain.choices()) continue;
      pick[s] = c;
      ranked.push_back(s);
    }
  }
  return pick;
}

// The DTMC of scheduler `pick` over `one` (other states end at once), and its expected ticks.
std::vector<double> evaluate(const Chain& chain, std::uint32_t target, const StateSet& one,
                             const std::vector<std::size_t>& pick, const Undecided& u,
                             Answer& answer) {
  Chain induced;
  induced.initial = chain.initial;  // the solve's error bound is the one at the initial state
  for (std::size_t s = 0; s < chain.states(); ++s) {
    if (one[s])
      induced.add_choice(std::vector<Edge>(chain.begin(pick[s]), chain.end(pick[s])));
    else
      induced.add_choice({Edge{1.0, kEnd, 0}});
    induced.end_state();
  }
  const std::vector<double> y = solve_dtmc_ticks(induced, target, u, answer);
  std::vector<double> x(chain.states(), 0.0);
  for (std::size_t i = 0; i < u.states.size(); ++i) x[u.states[i]] = y[i];
  return x;
}

}  // namespace

std::pair<double, double> policy_iteration_ticks(const Chain& chain, std::uint32_t target,
                                                 bool maximise, const StateSet& one,
                                                 const SolveOptions& options, Answer& answer) {
  StateSet outside = one;
  for (char& m : outside) m = !m;
  const Undecided u = undecided(StateSet(one.size(), 0), outside);
  std::vector<std::size_t> pick = proper_scheduler(chain, target, one);
  answer.method = "policy iteration";
  answer.converged = false;
  std::vector<double> x;
  double residual = 0, delta = 0;  // v's certified bound; largest one-step improvement left
  constexpr std::size_t kMaxRounds = 10'000;
  for (std::size_t round = 0; round < std::min(kMaxRounds, options.max_iterations); ++round) {
    Answer solved;
    x = evaluate(chain, target, one, pick, u, solved);
    residual = solved.error_bound;
    answer.iterations = round + 1;
    bool switched = false;
    delta = 0;
    for (std::size_t s : u.states) {
      for (std::size_t c = chain.first_choice(s); c < chain.end_choice(s); ++c) {
        if (!maximise && !stays(chain, c, target, one)) continue;
        const double gain = maximise ? choice_ticks(chain, c, target, x) - x[s]
                                     : x[s] - choice_ticks(chain, c, target, x);
        delta = std::max(delta, gain);
        // Only a clear gain switches: rounding must not make the scheduler cycle.
        if (gain > 1e-12 * std::max(1.0, x[s]) && c != pick[s]) {
          pick[s] = c;
          switched = true;
          break;
        }
      }
    }
    if (!switched) {
      answer.converged = true;
      break;
    }
  }
  // The last scheduler's value is attained; with every one-step improvement at most delta, the
  // optimum differs by at most delta per expected tick: V* <= V / (1 - delta) for max, and
  // V* >= V / (1 + delta) for min (v is exact up to its certified bound, added on both sides).
  const double v = x[static_cast<std::size_t>(chain.initial)];
  answer.error_bound = residual;
  if (maximise) return {v - residual, delta < 1 ? v / (1 - delta) + residual : kInfinity};
  return {v / (1 + delta) - residual, v + residual};
}

}  // namespace pdbt::prob::detail
