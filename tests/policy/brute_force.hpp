#pragma once
// The checker's questions answered by enumerating every valuation with logic::Evaluator: the
// reference the Z3 checker is compared with (sets of at most ~14 atoms).
#include <functional>
#include <set>
#include <tuple>
#include <vector>

#include "pdbt/logic/evaluator.hpp"
#include "pdbt/policy/checker.hpp"

namespace pdbt::reference {

/// (policy p, literal i, policy q, literal j) with (p, i) < (q, j).
using LiteralPair = std::tuple<int, int, int, int>;

struct BruteForce {
  std::vector<logic::Valuation> situations;
  std::vector<logic::Evaluation> evaluations;  // per situation
  std::set<LiteralPair> unresolved;            // same level, both fired and undefeated somewhere
  std::set<LiteralPair> overrides;             // different levels, both fired somewhere
  std::set<std::pair<int, policy::Finding::Kind>> findings;
};

BruteForce brute_force(const logic::PolicySet& set);
/// The same over the given situations (valuations; duplicates are ignored): for numeric sets,
/// whose situations are the valuations some values of the numbers give.
BruteForce brute_force_over(const logic::PolicySet& set,
                            const std::vector<logic::Valuation>& situations);

/// The clash a conflict report claims, evaluated in one situation.
bool clash_holds(const logic::PolicySet& set, const policy::Conflict& c,
                 const logic::Evaluation& e);

/// Every situation extending the witness has the clash, and dropping any one witness literal
/// admits a situation without it. Empty when so, else what fails.
std::string witness_problem(const logic::PolicySet& set, const BruteForce& bf,
                            const policy::Conflict& c);

}  // namespace pdbt::reference
