#pragma once
// The solvers behind solve.hpp, one file each: DTMC by Eigen, MDP by interval iteration, and
// the maximal end components the Pmax upper bound is deflated on.
#include <cstdint>
#include <vector>

#include "pdbt/prob/chain.hpp"
#include "pdbt/prob/graph.hpp"
#include "pdbt/prob/solve.hpp"

namespace pdbt::prob::detail {

/// The undecided states (neither zero nor one), numbered 0..n-1; -1 for the others.
struct Undecided {
  std::vector<int> index;           // per state
  std::vector<std::size_t> states;  // per undecided number
};
Undecided undecided(const StateSet& zero, const StateSet& one);

/// Solves x = b + P x over the undecided states of a DTMC, where b collects the probability of
/// hitting the target or moving to a `one` state. Returns x per undecided state (the midpoint of
/// a certified enclosure, fixpoint.hpp); answer.error_bound is its half-width at the initial
/// state, infinite with answer.converged false when no enclosure was certified.
std::vector<double> solve_dtmc_reach(const Chain& chain, std::uint32_t target, const StateSet& one,
                                     const Undecided& u, const SolveOptions& options,
                                     Answer& answer);

/// Solves x = 1 + P x over the `one` states of a DTMC (expected ticks; P without target hits),
/// certified as solve_dtmc_reach; chain.initial must be among them.
std::vector<double> solve_dtmc_ticks(const Chain& chain, std::uint32_t target, const Undecided& u,
                                     Answer& answer);

/// The maximal end components among `alive` states using only choices that never hit the
/// target nor end the run and stay among alive states: per state its component (-1: none).
std::vector<int> maximal_end_components(const Chain& chain, std::uint32_t target,
                                        const StateSet& alive, int& count);

/// Interval iteration for Pmin (maximise = false) or Pmax; returns [lower, upper] at the
/// initial state.
std::pair<double, double> interval_iteration(const Chain& chain, std::uint32_t target,
                                             bool maximise, const SolveOptions& options,
                                             Answer& answer);

/// Expected ticks over the states of `one` (Prob1A for max, Prob1E for min) by policy
/// iteration: per round the exact value V of one scheduler (SparseLU on its DTMC), then states
/// switch to a clearly better choice. Returns [lower, upper] at the initial state: V is attained
/// by a scheduler, and with δ the largest one-step improvement left, the optimum lies within
/// V / (1 - δ) (max) or V / (1 + δ) (min); both widened by V's certified error bound.
std::pair<double, double> policy_iteration_ticks(const Chain& chain, std::uint32_t target,
                                                 bool maximise, const StateSet& one,
                                                 const SolveOptions& options, Answer& answer);

}  // namespace pdbt::prob::detail
