#include "pdbt/logic/rational.hpp"

#include <numeric>
#include <stdexcept>

namespace pdbt::logic {

namespace {
std::int64_t checked_mul(std::int64_t a, std::int64_t b) {
  std::int64_t out = 0;
  if (__builtin_mul_overflow(a, b, &out)) throw std::overflow_error("number too large");
  return out;
}
std::int64_t checked_add(std::int64_t a, std::int64_t b) {
  std::int64_t out = 0;
  if (__builtin_add_overflow(a, b, &out)) throw std::overflow_error("number too large");
  return out;
}
// Division and floor below negate; INT64_MIN has no negation, so it is out of range.
std::int64_t checked_neg(std::int64_t a) {
  return checked_mul(a, -1);
}
}  // namespace

Rational::Rational(std::int64_t value) : num_(value) {}

Rational::Rational(std::int64_t num, std::int64_t den) {
  if (den == 0) throw std::domain_error("rational with denominator 0");
  if (den < 0) {
    num = checked_neg(num);
    den = checked_neg(den);
  }
  std::int64_t g = std::gcd(num, den);
  num_ = num / g;
  den_ = den / g;
}

std::optional<Rational> Rational::parse_decimal(std::string_view text) {
  std::int64_t num = 0, den = 1;
  bool digits = false, point = false;
  try {
    for (char c : text) {
      if (c == '.' && !point) {
        point = true;
        continue;
      }
      if (c < '0' || c > '9') return std::nullopt;
      num = checked_add(checked_mul(num, 10), c - '0');
      if (point) den = checked_mul(den, 10);
      digits = true;
    }
  } catch (const std::overflow_error&) {
    return std::nullopt;
  }
  if (!digits) return std::nullopt;
  return Rational(num, den);
}

std::int64_t Rational::floor() const {
  std::int64_t q = num_ / den_;
  return (num_ % den_ != 0 && num_ < 0) ? q - 1 : q;
}
std::int64_t Rational::ceil() const {
  std::int64_t q = num_ / den_;
  return (num_ % den_ != 0 && num_ > 0) ? q + 1 : q;
}
double Rational::to_double() const {
  return static_cast<double>(num_) / static_cast<double>(den_);
}

std::string Rational::to_string() const {
  if (den_ == 1) return std::to_string(num_);
  return std::to_string(num_) + "/" + std::to_string(den_);
}

std::string Rational::to_decimal() const {
  if (den_ == 1) return std::to_string(num_);
  // A denominator of only 2s and 5s has a finite decimal expansion.
  std::int64_t d = den_, scale = 1;
  int places = 0;
  while (d % 10 == 0 || d % 2 == 0 || d % 5 == 0) {
    if (d % 10 == 0)
      d /= 10;
    else if (d % 2 == 0)
      d /= 2;
    else
      d /= 5;
    if (places > 12) return to_string();
    scale *= 10;
    ++places;
  }
  if (d != 1 || scale % den_ != 0) return to_string();
  std::int64_t magnitude = num_ < 0 ? -num_ : num_;
  std::int64_t scaled = 0;
  if (__builtin_mul_overflow(magnitude, scale / den_, &scaled)) return to_string();
  std::string frac = std::to_string(scaled % scale);
  frac.insert(0, static_cast<std::size_t>(places) - frac.size(), '0');
  while (!frac.empty() && frac.back() == '0') frac.pop_back();
  return (num_ < 0 ? "-" : "") + std::to_string(scaled / scale) + "." + frac;
}

Rational operator+(const Rational& a, const Rational& b) {
  std::int64_t g = std::gcd(a.den_, b.den_);
  std::int64_t den = checked_mul(a.den_ / g, b.den_);
  return Rational(checked_add(checked_mul(a.num_, b.den_ / g), checked_mul(b.num_, a.den_ / g)),
                  den);
}
Rational operator-(const Rational& a, const Rational& b) {
  return a + (-b);
}
Rational operator*(const Rational& a, const Rational& b) {
  // Cross-cancel first so that products of reduced fractions overflow only when they must.
  std::int64_t g1 = std::gcd(a.num_, b.den_), g2 = std::gcd(b.num_, a.den_);
  if (g1 == 0) g1 = 1;
  if (g2 == 0) g2 = 1;
  return Rational(checked_mul(a.num_ / g1, b.num_ / g2), checked_mul(a.den_ / g2, b.den_ / g1));
}
Rational operator/(const Rational& a, const Rational& b) {
  if (b.num_ == 0) throw std::domain_error("division by zero");
  return a * Rational(b.den_, b.num_);
}
Rational Rational::operator-() const {
  Rational out;
  out.num_ = checked_neg(num_);
  out.den_ = den_;
  return out;
}
bool operator<(const Rational& a, const Rational& b) {
  // a/b < c/d with b, d > 0 is a*d < c*b; 128-bit products cannot overflow.
  __extension__ using Wide = __int128;
  return static_cast<Wide>(a.num_) * b.den_ < static_cast<Wide>(b.num_) * a.den_;
}

}  // namespace pdbt::logic
