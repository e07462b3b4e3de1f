#include "linear.hpp"

#include <map>
#include <stdexcept>

#include "pdbt/logic/diagnostic_codes.hpp"

namespace pdbt::logic::detail {

namespace {

// Thrown inside the linearisation only, after the located error is recorded.
struct TermError {};

// coefficients * variables + constant; `unit` is absent while only bare constants were seen
// (a bare constant takes the unit of whatever it meets).
struct Linear {
  std::map<int, Rational> coefficients;
  Rational constant;
  std::optional<std::string> unit;
  bool is_constant() const { return coefficients.empty(); }
};

std::string unit_words(const std::string& unit) {
  return unit.empty() ? "a number without a unit" : "a quantity in " + unit;
}

class Lineariser {
 public:
  Lineariser(const NumberScope& scope, std::vector<Diagnostic>& diagnostics)
      : scope_(scope), diagnostics_(diagnostics) {}

  Linear term(const RawTerm& t) {
    switch (t.kind) {
      case RawTerm::Kind::Number:
        return number(t);
      case RawTerm::Kind::Name:
        return variable(t);
      case RawTerm::Kind::Group:
        return term(t.children.front());
      case RawTerm::Kind::Negate:
        return scaled(term(t.children.front()), Rational(-1));
      case RawTerm::Kind::Sum:
        return sum(t);
      case RawTerm::Kind::Product:
        return product(t);
    }
    throw std::logic_error("unknown term kind");
  }

  // lhs - rhs, whose units must agree (a side of bare constants takes the other's unit).
  Linear difference(const Linear& lhs, const Linear& rhs, const SourceLocation& at) {
    return add(lhs, scaled(rhs, Rational(-1)), at);
  }

  [[noreturn]] void fail(const char* code, const SourceLocation& at, std::string message,
                         std::string suggestion = {}) {
    diagnostics_.push_back({Severity::Error, at, std::move(message), std::move(suggestion), code});
    throw TermError{};
  }

 private:
  Linear number(const RawTerm& t) {
    auto value = Rational::parse_decimal(t.text);
    if (!value) fail(codes::kPolicyNumberRange, t.location, "number '" + t.text + "' is too large");
    Linear out;
    out.constant = *value;
    out.unit = t.unit;
    return out;
  }

  Linear variable(const RawTerm& t) {
    auto index = scope_.find(t.text);
    if (!index) {
      if (scope_.is_atom(t.text)) {
        fail(codes::kPolicyUnknownName, t.location,
             "'" + t.text + "' is an atom, not a number; declare numbers in 'numbers { ... }'");
      }
      fail(codes::kPolicyUnknownName, t.location, "unknown number '" + t.text + "'",
           scope_.suggest(t.text));
    }
    Linear out;
    out.coefficients[*index] = Rational(1);
    out.unit = scope_.numbers[static_cast<std::size_t>(*index)].unit;
    return out;
  }

  static Linear scaled(Linear l, const Rational& factor) {
    for (auto& [v, c] : l.coefficients) c = c * factor;
    l.constant = l.constant * factor;
    return l;
  }

  Linear add(Linear a, const Linear& b, const SourceLocation& at) {
    if (a.unit && b.unit && *a.unit != *b.unit) {
      fail(codes::kPolicyUnitMismatch, at,
           "unit mismatch: " + unit_words(*a.unit) + " and " + unit_words(*b.unit));
    }
    if (!a.unit) a.unit = b.unit;
    for (const auto& [v, c] : b.coefficients) {
      Rational sum = a.coefficients[v] + c;
      if (sum == Rational(0)) {
        a.coefficients.erase(v);
      } else {
        a.coefficients[v] = sum;
      }
    }
    a.constant = a.constant + b.constant;
    return a;
  }

  Linear sum(const RawTerm& t) {
    Linear out = term(t.children.front());
    for (std::size_t i = 1; i < t.children.size(); ++i) {
      Linear next = term(t.children[i]);
      out = add(out, t.minus[i] ? scaled(next, Rational(-1)) : next, t.children[i].location);
    }
    return out;
  }

  // At most one factor may hold variables; the others are scalars: bare constants.
  Linear product(const RawTerm& t) {
    Linear out = term(t.children.front());
    for (std::size_t i = 1; i < t.children.size(); ++i) {
      Linear next = term(t.children[i]);
      const SourceLocation& at = t.children[i].location;
      if (!out.is_constant() && !next.is_constant()) {
        fail(codes::kPolicyNonLinear, at,
             "non-linear term: a product may multiply a variable only by a constant");
      }
      if (out.unit && next.unit) {
        fail(codes::kPolicyUnitMismatch, at,
             "unit mismatch: a product of two quantities with units (" + unit_words(*out.unit) +
                 ", " + unit_words(*next.unit) + ")");
      }
      Linear& scalar = out.is_constant() ? out : next;
      Linear& other = out.is_constant() ? next : out;
      Linear result = scaled(other, scalar.constant);
      if (!result.unit) result.unit = scalar.unit;
      out = result;
    }
    return out;
  }

  const NumberScope& scope_;
  std::vector<Diagnostic>& diagnostics_;
};

}  // namespace

std::optional<Linearised> linearise(const RawComparison& raw, const NumberScope& scope,
                                    std::vector<Diagnostic>& diagnostics) {
  Lineariser lin(scope, diagnostics);
  try {
    Linear both;
    try {
      both = lin.difference(lin.term(raw.lhs), lin.term(raw.rhs), raw.location);
    } catch (const std::overflow_error&) {
      lin.fail(codes::kPolicyNumberRange, raw.location,
               "the comparison's numbers are too large to compute with exactly");
    }
    if (both.is_constant()) return Linearised(compare(both.constant, raw.op, Rational(0)));
    LinearComparison out;
    out.op = raw.op;
    out.bound = -both.constant;
    for (const auto& [v, c] : both.coefficients) out.terms.push_back({v, c});
    return Linearised(std::move(out));
  } catch (const TermError&) {
    return std::nullopt;
  }
}

std::optional<Rational> bound_value(const RawTerm& bound) {
  bool negative = bound.kind == RawTerm::Kind::Negate;
  const RawTerm& digits = negative ? bound.children.front() : bound;
  auto value = Rational::parse_decimal(digits.text);
  if (!value) return std::nullopt;
  return negative ? -*value : *value;
}

}  // namespace pdbt::logic::detail
