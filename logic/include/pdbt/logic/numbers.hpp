#pragma once
// Declared numeric variables (`numbers { battery: int [0, 100] unit "%"; }`) and the linear
// comparisons between them that the policy language uses as atoms. A comparison is stored
// normalised, all variables on the left: sum(coefficient * variable) op bound.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/rational.hpp"

namespace pdbt::logic {

enum class NumberKind : std::uint8_t { Int, Real };
const char* to_string(NumberKind kind);  // "int", "real"

struct NumberVar {
  std::string name;
  NumberKind kind = NumberKind::Real;
  std::optional<Rational> min, max;  // the declared range, inclusive; absent = unbounded
  std::string unit;                  // "" when the declaration names none
  SourceLocation location;
  /// The value lies in the declared range (and is an integer for an int variable).
  bool admits(const Rational& value) const;
};

enum class CmpOp : std::uint8_t { Less, LessEq, Greater, GreaterEq, Equal, NotEqual };
const char* to_string(CmpOp op);  // "<", "<=", ">", ">=", "==", "!="
/// The comparison that holds exactly when `op` does not: < and >=, == and !=, ...
CmpOp negate(CmpOp op);
bool compare(const Rational& lhs, CmpOp op, const Rational& rhs);

struct LinearTerm {
  int variable = 0;  // index into PolicySet::numbers
  Rational coefficient;
  friend bool operator==(const LinearTerm&, const LinearTerm&) = default;
};

/// sum(terms) op bound; terms sorted by variable, coefficients non-zero, each variable once.
struct LinearComparison {
  std::vector<LinearTerm> terms;
  CmpOp op = CmpOp::Less;
  Rational bound;
  /// The comparison under `values[variable]` (exact; throws std::overflow_error only when the
  /// sum leaves int64 rationals).
  bool holds(const std::vector<Rational>& values) const;
};

/// A comparison atom: the atom index and what it compares.
struct NumericAtom {
  int atom = 0;
  LinearComparison comparison;
};

}  // namespace pdbt::logic
