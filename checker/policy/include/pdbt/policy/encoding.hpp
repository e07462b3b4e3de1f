#pragma once
// The Z3 encoding of the policy semantics, reusable by every solver-based question (conflicts,
// findings, semantic diff). Z3 stays behind this header (pimpl): terms are opaque handles.
//
// A `Solver` owns one Z3 context plus a shared *vocabulary*: atoms are Boolean constants
// identified by name (numbers, integer or real constants, share the atoms' index space: a
// comparison atom is tied to the numbers it compares by a background definition, so components
// follow the numbers), so several policy sets encoded into one Solver talk about the same
// propositions (`Encoding` maps each set's atom indices into the vocabulary by name). Background
// formulas (axioms, constraints) are each guarded by their own indicator; a query runs on an
// incremental Z3 solver (push/pop, assumptions) that holds just the background formulas sharing
// atoms (transitively) with the query, one such solver per set of components, cached. Components of
// the background that share no atom with a query are independent of it, so leaving them out is
// exact as long as the whole background is satisfiable, which `check_background()` establishes once
// (callers ask it first).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::policy {

/// A Boolean term held by a Solver (an index into its term table). Only meaningful for the
/// Solver that made it.
struct Term {
  std::int32_t id = -1;
};

enum class Answer { Sat, Unsat, Unknown };

/// One atom of a partial assignment, by vocabulary index.
struct AtomValue {
  int atom = 0;
  bool value = false;
  friend bool operator==(const AtomValue&, const AtomValue&) = default;
};

/// A prime implicant of a property modulo the background: every situation extending `literals`
/// satisfies the property, and no literal can be dropped. `background` lists the background
/// formulas (ids from add_background) that the final "witness implies property" proof used.
struct Implicant {
  Answer answer = Answer::Unknown;  // Unsat = proved; Unknown = a query timed out; Sat = the
                                    // start assignment did not imply the property (a bug)
  std::vector<AtomValue> literals;  // sorted by atom
  std::vector<int> background;      // sorted
};

struct SolverOptions {
  /// Total solver time budget for all queries in milliseconds; 0 means unlimited. When it runs
  /// out, every further query answers Unknown without calling Z3.
  std::int64_t budget_ms = 0;
};

class Solver {
 public:
  explicit Solver(SolverOptions options = {});
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// Forgets every atom, term, background formula and model, keeping the Z3 context (creating
  /// one costs milliseconds; many small checks should reuse it). Restarts the time budget.
  void reset(SolverOptions options = {});

  // --- vocabulary -----------------------------------------------------------------------------
  /// The vocabulary index of the atom called `name`, created on first use.
  int atom(std::string_view name);
  int atom_count() const;
  const std::string& atom_name(int atom) const;
  /// The vocabulary index of the number `name`, an integer (LIA) or real (LRA) constant made on
  /// first use (the first use fixes its sort). A number is never a literal of a witness.
  int number(std::string_view name, bool integer);
  bool is_number(int index) const;
  /// Marks a comparison atom: its value follows from the numbers, so completions of a witness
  /// keep the model's value for it instead of filling it.
  void mark_derived(int atom);
  bool is_derived(int atom) const;

  // --- terms ----------------------------------------------------------------------------------
  Term atom_term(int atom);
  Term constant(bool value);
  Term negate(Term t);
  Term all_of(const std::vector<Term>& terms);  // empty -> true
  Term any_of(const std::vector<Term>& terms);  // empty -> false
  Term implies(Term lhs, Term rhs);
  Term equivalent(Term lhs, Term rhs);
  /// The formula over vocabulary atoms `atom_map[i]` for the formula's atom i.
  Term translate(const logic::Expr& formula, const std::vector<int>& atom_map);
  /// sum(coefficient * number_map[variable]) op bound, exactly (integer arithmetic when every
  /// number is an integer, else real arithmetic).
  Term comparison(const logic::LinearComparison& comparison, const std::vector<int>& number_map);
  /// min <= number <= max for the bounds that are present.
  Term within(int number, const std::optional<logic::Rational>& min,
              const std::optional<logic::Rational>& max);
  /// The vocabulary atoms a term depends on, sorted.
  std::vector<int> support(Term t) const;

  // --- background -----------------------------------------------------------------------------
  /// Asserts `formula` for every later query (tracked for cores). Returns its background id.
  int add_background(Term formula);
  /// Is the conjunction of all background formulas satisfiable? Also fixes the assignment that
  /// model_atom() reports for atoms a later query does not touch.
  Answer check_background();

  // --- queries --------------------------------------------------------------------------------
  /// Is there a situation (background model) satisfying `goal`? After Sat, model_* read it.
  Answer check(Term goal);
  /// The value of a term / atom in the last Sat model. Atoms outside the components the query
  /// touched take their value from check_background's model, so a full read-out of the
  /// vocabulary is always a situation.
  bool model_value(Term t) const;
  bool model_atom(int atom) const;
  /// A number's value in the last model, read like model_atom; nothing when Z3's value does
  /// not fit an int64 rational.
  std::optional<logic::Rational> model_number(int number) const;
  /// The atom in check_background's model (a situation of the whole background).
  bool background_model_atom(int atom) const;
  /// The last model restricted to `atoms`.
  std::vector<AtomValue> model_assignment(const std::vector<int>& atoms) const;
  /// Shrinks `start` (an assignment under which `property` holds in every situation, e.g. a
  /// model restricted to support(property)) to a prime implicant: first by unsat cores, then by
  /// trying to drop each remaining atom. Each step asks "background & witness & !property" is
  /// unsat; the background core is that of the final such query.
  Implicant minimise(Term property, std::vector<AtomValue> start);
  /// The background formulas of an unsat core of "background & witness & !property", or nothing
  /// when that is not unsat (or the query timed out).
  std::optional<std::vector<int>> background_core(Term property,
                                                  const std::vector<AtomValue>& witness);

  // --- statistics -----------------------------------------------------------------------------
  std::uint64_t queries() const;  // calls into Z3's check
  bool ran_out_of_time() const;   // some query answered Unknown
  /// The time budget is spent (never without one). Loops that build terms or evaluate policies
  /// between queries ask it, so that the budget bounds the whole run, not only Z3's share.
  bool expired() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The kinds of deontic literal, by modality and polarity.
enum class LiteralKind : std::uint8_t { ObligedDo, ObligedNot, PermittedDo, PermittedNot };
LiteralKind kind_of(const logic::DeonticLiteral& literal);

/// The policies a term of an Encoding may mention: all but `removed` (for redundancy) and, when
/// `admits` is set, only those it admits. A caller that knows a policy cannot fire in any situation
/// its query is about (e.g. one contradicting a policy the query assumes fires) may leave it out:
/// the smaller term equals the full one in those situations. Such terms are not memoised.
struct PolicyScope {
  int removed = -1;
  std::function<bool(int)> admits;
  bool has(int policy) const { return policy != removed && (!admits || admits(policy)); }
};

/// Where a background formula of an Encoding came from.
struct BackgroundSource {
  /// Definition: a comparison atom equals its comparison; Range: a number's declared range.
  /// Both are the meaning of the declarations, not assumptions, so cores leave them out.
  enum class Kind { Axiom, Constraint, Definition, Range } kind = Kind::Axiom;
  int index = 0;  // into PolicySet::axioms, ::constraints, ::comparisons or ::numbers
};

/// One PolicySet encoded into a Solver. Terms are built lazily and memoised. The PolicySet must
/// outlive the Encoding. Several Encodings may share a Solver (e.g. OLD and NEW of a diff); their
/// atoms meet by name, their policies stay apart.
class Encoding {
 public:
  /// Maps the set's atoms into the solver's vocabulary by name. With `assert_background`, the
  /// set's axioms and constraints are added as background formulas (once).
  Encoding(Solver& solver, const logic::PolicySet& set, bool assert_background = true);

  Solver& solver() const { return *solver_; }
  const logic::PolicySet& set() const { return *set_; }
  /// Vocabulary index of the set's atom `local`, and back (-1 when the set lacks it).
  int vocabulary_atom(int local) const;
  int local_atom(int vocabulary) const;
  /// Vocabulary index of the set's number `local`.
  int vocabulary_number(int local) const;

  /// The conjunction of the set's axioms and constraints (for questions over two sets).
  Term situation();
  /// Background ids -> which axiom or constraint (only with assert_background).
  const std::vector<std::pair<int, BackgroundSource>>& background() const { return background_; }
  const BackgroundSource* background_source(int background_id) const;

  /// The policy's condition holds.
  Term fires(int policy);
  /// Some literal clashing with the literal fires at a strictly higher level (the literal's own
  /// policy need not fire; defeated(p, i) of the semantics is fires(p) & defeater(p, i)).
  Term defeater(int policy, int literal, const PolicyScope& scope = {});
  Term defeated(int policy, int literal);
  /// The literal is fired and not defeated.
  Term undefeated(int policy, int literal, const PolicyScope& scope = {});
  /// The action's effective status is `status`. With `removed_policy` >= 0, the status in the
  /// same situation for the set without that policy (for redundancy).
  Term status_is(int action, logic::ActionStatus status, int removed_policy = -1);
  Term status_is(int action, logic::ActionStatus status, const PolicyScope& scope);
  /// Some literal of `kind` on `action` at `level` fires (and, for the second, is undefeated).
  Term fired_group(int action, LiteralKind kind, int level, int removed_policy = -1);
  Term undefeated_group(int action, LiteralKind kind, int level, int removed_policy = -1);
  Term fired_group(int action, LiteralKind kind, int level, const PolicyScope& scope);
  Term undefeated_group(int action, LiteralKind kind, int level, const PolicyScope& scope);

  /// The same semantics evaluated concretely from which policies fire (`fired(policy)`), without
  /// the solver: the status status_is describes. Reads only the policies with literals on the
  /// action and its exclusive partners; `removed_policy` as for status_is.
  template <class Fired>
  logic::ActionStatus status_in(int action, const Fired& fired, int removed_policy = -1) const;
  /// Concretely: some literal clashing with the policy's literal fires at a higher level.
  template <class Fired>
  bool defeater_in(int policy, int literal, const Fired& fired) const;

  /// Actions sharing an exclusive group with `action` (sorted, without `action`).
  const std::vector<int>& exclusive_partners(int action) const;
  /// Policies with a literal of `kind` on `action` at `level`.
  const std::vector<int>& group(int action, LiteralKind kind, int level) const;
  /// Literal positions (policy, literal) whose firing would defeat a literal of `kind` on
  /// `action` at `level`: the clashing literals at strictly higher levels.
  std::vector<std::pair<int, int>> potential_defeaters(int action, LiteralKind kind,
                                                       int level) const;

 private:
  void add_numbers(std::vector<Term>& parts, bool assert_background);
  std::size_t group_index(int action, LiteralKind kind, int level) const;
  Term defeater_group(int action, LiteralKind kind, int level, const PolicyScope& scope);
  Term active(int action, LiteralKind kind, const PolicyScope& scope);
  std::vector<std::pair<int, LiteralKind>> clashing_kinds(int action, LiteralKind kind) const;
  template <class Fired>
  bool any_fired(int action, LiteralKind kind, int level, const Fired& fired, int removed) const;
  template <class Fired>
  bool defeated_in(int action, LiteralKind kind, int level, const Fired& fired, int removed) const;
  template <class Fired>
  bool active_in(int action, LiteralKind kind, const Fired& fired, int removed) const;

  Solver* solver_;
  const logic::PolicySet* set_;
  std::vector<int> atom_map_;             // local -> vocabulary
  std::vector<int> number_map_;           // local number -> vocabulary
  std::vector<int> reverse_map_;          // vocabulary -> local (grown on demand)
  std::vector<Term> fires_;               // memo, id -1 = not built
  std::vector<std::vector<int>> groups_;  // (action, kind, level) -> policies
  std::vector<Term> fired_memo_, defeater_memo_, undefeated_memo_;
  std::vector<Term> active_memo_;           // (action, kind)
  std::vector<std::vector<int>> partners_;  // per action
  std::vector<std::pair<int, BackgroundSource>> background_;
  Term situation_{};
  int levels_ = 1;
};

template <class Fired>
bool Encoding::any_fired(int action, LiteralKind kind, int level, const Fired& fired,
                         int removed) const {
  for (int p : group(action, kind, level)) {
    if (p != removed && fired(p)) return true;
  }
  return false;
}

template <class Fired>
bool Encoding::defeated_in(int action, LiteralKind kind, int level, const Fired& fired,
                           int removed) const {
  for (auto [x, k] : clashing_kinds(action, kind)) {
    for (int higher = level + 1; higher < levels_; ++higher) {
      if (any_fired(x, k, higher, fired, removed)) return true;
    }
  }
  return false;
}

template <class Fired>
bool Encoding::active_in(int action, LiteralKind kind, const Fired& fired, int removed) const {
  for (int level = 0; level < levels_; ++level) {
    if (any_fired(action, kind, level, fired, removed) &&
        !defeated_in(action, kind, level, fired, removed)) {
      return true;
    }
  }
  return false;
}

template <class Fired>
bool Encoding::defeater_in(int policy, int literal, const Fired& fired) const {
  const auto& p = set_->policies.at(static_cast<std::size_t>(policy));
  const auto& l = p.head.at(static_cast<std::size_t>(literal));
  return defeated_in(l.action, kind_of(l), p.level, fired, -1);
}

template <class Fired>
logic::ActionStatus Encoding::status_in(int action, const Fired& fired, int removed) const {
  using K = LiteralKind;
  bool o_do = active_in(action, K::ObligedDo, fired, removed);
  bool o_not = active_in(action, K::ObligedNot, fired, removed);
  bool p_do = active_in(action, K::PermittedDo, fired, removed);
  bool p_not = active_in(action, K::PermittedNot, fired, removed);
  bool partner = false;
  for (int y : exclusive_partners(action))
    partner = partner || active_in(y, K::ObligedDo, fired, removed);
  if ((o_do && (o_not || p_not || partner)) || (o_not && p_do))
    return logic::ActionStatus::Conflict;
  if (o_do) return logic::ActionStatus::Obliged;
  if (o_not) return logic::ActionStatus::Forbidden;
  if (p_do) return logic::ActionStatus::Permitted;
  return logic::ActionStatus::Unregulated;
}

}  // namespace pdbt::policy
