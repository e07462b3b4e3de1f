#include "pdbt/logic/numbers.hpp"

namespace pdbt::logic {

const char* to_string(NumberKind kind) {
  return kind == NumberKind::Int ? "int" : "real";
}

bool NumberVar::admits(const Rational& value) const {
  if (kind == NumberKind::Int && !value.is_integer()) return false;
  if (min && value < *min) return false;
  return !(max && *max < value);
}

const char* to_string(CmpOp op) {
  switch (op) {
    case CmpOp::Less:
      return "<";
    case CmpOp::LessEq:
      return "<=";
    case CmpOp::Greater:
      return ">";
    case CmpOp::GreaterEq:
      return ">=";
    case CmpOp::Equal:
      return "==";
    case CmpOp::NotEqual:
      return "!=";
  }
  return "?";
}

CmpOp negate(CmpOp op) {
  switch (op) {
    case CmpOp::Less:
      return CmpOp::GreaterEq;
    case CmpOp::LessEq:
      return CmpOp::Greater;
    case CmpOp::Greater:
      return CmpOp::LessEq;
    case CmpOp::GreaterEq:
      return CmpOp::Less;
    case CmpOp::Equal:
      return CmpOp::NotEqual;
    case CmpOp::NotEqual:
      return CmpOp::Equal;
  }
  return op;
}

bool compare(const Rational& lhs, CmpOp op, const Rational& rhs) {
  switch (op) {
    case CmpOp::Less:
      return lhs < rhs;
    case CmpOp::LessEq:
      return lhs <= rhs;
    case CmpOp::Greater:
      return lhs > rhs;
    case CmpOp::GreaterEq:
      return lhs >= rhs;
    case CmpOp::Equal:
      return lhs == rhs;
    case CmpOp::NotEqual:
      return !(lhs == rhs);
  }
  return false;
}

bool LinearComparison::holds(const std::vector<Rational>& values) const {
  Rational sum;
  for (const LinearTerm& t : terms) {
    sum = sum + t.coefficient * values.at(static_cast<std::size_t>(t.variable));
  }
  return compare(sum, op, bound);
}

}  // namespace pdbt::logic
