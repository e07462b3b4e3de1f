#pragma once
// Private to the diff: a cheap implicant to start minimisation from. Given a situation, the
// literals that force every relevant policy condition to its value there under three-valued
// (Kleene) evaluation: a false conjunction needs one false conjunct, a true one all of them,
// dually for disjunctions. With those literals fixed, every situation extending them fires the
// same policies, so the statuses are the same: an implicant, usually far smaller than the
// situation, which makes the solver's minimisation cheaper.
#include <set>
#include <vector>

#include "pdbt/logic/policy_set.hpp"

namespace pdbt::policy {

/// Appends to `chosen` (indexed by local atom; true = fixed) the atoms that force the conditions
/// of `policies` to their values under `values`. Atoms already chosen are preferred.
void force_conditions(const logic::PolicySet& set, const std::vector<int>& policies,
                      const std::vector<bool>& values, std::vector<bool>& chosen);

/// The implications `a -> b` between two atoms among the axioms and constraints of a set (the
/// ontology's Sub -> Super and C.a -> C), by vocabulary index via `vocabulary`.
struct ImplicationGraph {
  std::vector<std::vector<int>> implies, implied_by;  // per vocabulary atom
  void add(const logic::PolicySet& set, const std::vector<int>& vocabulary);
  /// Removes from `literals` (value per atom, -1 = not fixed) each literal that the others imply
  /// through the graph: x=false when some y=false with x ->* y, x=true when some y=true with
  /// y ->* x. What remains implies what was removed modulo the background.
  void drop_implied(std::vector<signed char>& literals) const;
};

/// The action and, transitively, the actions sharing an exclusive group with it: clashes and
/// defeats never leave this component, so the action's status depends on its literals only.
std::set<int> exclusive_component(const logic::PolicySet& set, int action);

/// The policies of `set` with a literal on an action of the exclusive component of `action`
/// (the only ones its status depends on); empty for action -1.
std::vector<int> status_policies(const logic::PolicySet& set, int action);

}  // namespace pdbt::policy
