#pragma once
// Propositional formulas over the atoms of a policy set: an immutable, shareable value.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pdbt::logic {

enum class Op : std::uint8_t {
  True,     // the constant true
  False,    // the constant false
  Atom,     // a proposition, by index into PolicySet::atoms
  Not,      // one child
  And,      // two or more children
  Or,       // two or more children
  Implies,  // two children: lhs -> rhs
  Iff,      // two children: lhs <-> rhs
};

class Expr;
using ExprList = std::vector<Expr>;

/// A formula. Copying shares the node; nodes never change after construction.
class Expr {
 public:
  Expr();  // the constant true

  static Expr constant(bool value);
  static Expr atom(int index);
  static Expr negation(Expr child);
  static Expr conjunction(ExprList children);  // () -> true, (a) -> a
  static Expr disjunction(ExprList children);  // () -> false, (a) -> a
  static Expr implication(Expr lhs, Expr rhs);
  static Expr equivalence(Expr lhs, Expr rhs);

  Op op() const;
  int atom_index() const;  // only for Op::Atom
  const ExprList& children() const;

  /// Evaluates under `values[atom]`; every atom index must be in range.
  bool evaluate(const std::vector<bool>& values) const;
  /// Appends the atom indices occurring in the formula (with repetitions).
  void collect_atoms(std::vector<int>& out) const;
  /// Writes the formula in the policy language's ASCII syntax, with the given atom names.
  std::string to_string(const std::vector<std::string>& atom_names) const;

 private:
  struct Node;
  explicit Expr(std::shared_ptr<const Node> node);
  std::shared_ptr<const Node> node_;
};

}  // namespace pdbt::logic
