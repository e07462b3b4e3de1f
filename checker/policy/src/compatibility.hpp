#pragma once
// Private to the checker: which policies can fire together, decided syntactically and soundly.
// A policy's *top-level literals* are the atoms and negated atoms its condition conjoins; every
// situation in which the policy fires satisfies them and whatever unit propagation over the
// background's binary clauses (Sub -> Super, C.a -> C, !(a & b), a | b, a <-> b) derives from
// them. When that closure for a set of policies contradicts a top-level literal of q, q fires in
// no situation in which they all fire, so a query that assumes they fire may leave q out. "May
// fire" is an over-approximation: it never drops a policy that can fire with the focus.
#include <cstdint>
#include <vector>

#include "pdbt/logic/policy_set.hpp"

namespace pdbt::policy::detail {

/// A literal over the set's atoms: 2 * atom + (1 when negated).
using Lit = int;
inline Lit make_lit(int atom, bool value) {
  return 2 * atom + (value ? 0 : 1);
}
inline int lit_atom(Lit l) {
  return l / 2;
}
inline bool lit_value(Lit l) {
  return (l & 1) == 0;
}
inline Lit negated(Lit l) {
  return l ^ 1;
}

class Compatibility {
 public:
  explicit Compatibility(const logic::PolicySet& set);

  /// Focuses on the situations in which every policy of `policies` fires. False when unit
  /// propagation shows there is none (then may_fire answers for an empty focus).
  bool focus(const std::vector<int>& policies);
  /// Adds `literal` and its consequences to the focus; false (and the focus unchanged) when that
  /// contradicts it. `added` receives the literals that became implied.
  bool assume(Lit literal, std::vector<Lit>* added = nullptr);
  /// Under the focus: false only when `q` provably cannot fire.
  bool may_fire(int q) const;
  /// Is `literal` implied by the focus?
  bool implied(Lit literal) const { return marks_[static_cast<std::size_t>(literal)] == epoch_; }
  /// The literals the focus implies (its policies' top-level literals and their closure).
  const std::vector<Lit>& closure() const { return closure_; }
  /// The policy's top-level literals; `never` when its condition is syntactically false.
  const std::vector<Lit>& literals(int policy) const {
    return literals_[static_cast<std::size_t>(policy)];
  }
  bool conjunctive(int policy) const { return conjunctive_[static_cast<std::size_t>(policy)]; }

 private:
  std::vector<std::vector<Lit>> literals_;  // per policy
  std::vector<bool> conjunctive_;           // per policy: condition is exactly its literals
  std::vector<bool> never_;                 // per policy: condition syntactically false
  std::vector<std::vector<Lit>> implies_;   // per literal: literals it implies (binary clauses)
  std::vector<Lit> units_;                  // literals every situation satisfies
  std::vector<std::uint32_t> marks_;        // per literal: == epoch_ when implied
  std::vector<Lit> closure_;
  std::uint32_t epoch_ = 1;
  bool empty_ = false;  // the focus is contradictory
};

}  // namespace pdbt::policy::detail
