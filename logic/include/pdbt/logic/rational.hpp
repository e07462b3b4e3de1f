#pragma once
// Exact rational numbers for the numeric part of the policy language: constants, range bounds,
// coefficients and the values the concrete evaluator compares. Decimal constants such as 1.5 are
// exact here (3/2), where a double would round 0.1; int64 numerator and denominator suffice for
// the thresholds policies use, and every operation checks for overflow instead of wrapping.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace pdbt::logic {

/// num/den in lowest terms, den > 0. Arithmetic throws std::overflow_error when a result does
/// not fit in int64 (the parser turns that into a located error).
class Rational {
 public:
  constexpr Rational() = default;
  Rational(std::int64_t value);  // NOLINT(google-explicit-constructor): 2 is a Rational
  Rational(std::int64_t num, std::int64_t den);

  /// "20", "1.5", "0.25" (no sign, no exponent); nothing when malformed or too large.
  static std::optional<Rational> parse_decimal(std::string_view text);

  std::int64_t num() const { return num_; }
  std::int64_t den() const { return den_; }
  bool is_integer() const { return den_ == 1; }
  /// The largest integer <= this / the smallest integer >= this.
  std::int64_t floor() const;
  std::int64_t ceil() const;
  double to_double() const;
  /// "19", "-3/2" — exact, for JSON and messages.
  std::string to_string() const;
  /// "1.5" when the value has a short decimal form, else "3/7"; integers as "19".
  std::string to_decimal() const;

  friend Rational operator+(const Rational& a, const Rational& b);
  friend Rational operator-(const Rational& a, const Rational& b);
  friend Rational operator*(const Rational& a, const Rational& b);
  friend Rational operator/(const Rational& a, const Rational& b);  // b != 0
  Rational operator-() const;
  friend bool operator==(const Rational&, const Rational&) = default;
  friend bool operator<(const Rational& a, const Rational& b);
  friend bool operator<=(const Rational& a, const Rational& b) { return !(b < a); }
  friend bool operator>(const Rational& a, const Rational& b) { return b < a; }
  friend bool operator>=(const Rational& a, const Rational& b) { return !(a < b); }

 private:
  std::int64_t num_ = 0;
  std::int64_t den_ = 1;
};

}  // namespace pdbt::logic
