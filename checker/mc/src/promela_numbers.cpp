// Held numbers in the Promela export (promela_numbers.hpp).
#include "promela_numbers.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>

#include "pdbt/mc/diagnostic_codes.hpp"
#include "promela_writer.hpp"

namespace pdbt::mc::promela {

namespace {

std::string num(long long v) {
  return std::to_string(v);
}

// c * x op b as integers: p * s * x op r * q with c = p / q and b = r / s (q, s > 0). False when
// p * s * x or r * q may leave int32 (Promela's int) for |x| <= `magnitude`.
bool integer_form(const logic::LinearComparison& c, long long magnitude, long long& factor,
                  long long& bound) {
  const logic::Rational& k = c.terms.front().coefficient;
  constexpr long long kMax = std::numeric_limits<std::int32_t>::max();
  if (std::llabs(k.num()) > kMax || c.bound.den() > kMax || std::llabs(c.bound.num()) > kMax ||
      k.den() > kMax)
    return false;
  factor = static_cast<long long>(k.num()) * c.bound.den();
  bound = static_cast<long long>(c.bound.num()) * k.den();
  const long long most = magnitude == 0 ? kMax : kMax / magnitude;
  return std::llabs(factor) <= most && std::llabs(bound) <= kMax;
}

long long magnitude_of(const logic::Rational& r) {
  return std::max(std::llabs(r.floor()), std::llabs(r.ceil()));
}

}  // namespace

HeldNumberCode::HeldNumberCode(const McSpec& spec)
    : spec_(&spec),
      held_(spec.policies->numbers.size(), false),
      computed_(spec.policies->atoms.size(), false) {
  magnitude_.assign(held_.size(), 0);
  for (std::size_t n = 0; n < spec.numbers.size() && n < held_.size(); ++n) {
    held_[n] = !spec.numbers[n].free;
    // A held value starts in `initial` or at a set value and only drops, clamped at `min`.
    const logic::NumberVar& var = spec.policies->numbers[n];
    long long& m = magnitude_[n];
    for (const logic::Rational& r : {spec.numbers[n].initial_min, spec.numbers[n].initial_max})
      m = std::max(m, magnitude_of(r));
    if (var.min) m = std::max(m, magnitude_of(*var.min));
  }
  for (const bt::Node& node : spec.tree->nodes) {
    for (const bt::NumberSet& set : node.leaf.sets) {
      auto& m = magnitude_[static_cast<std::size_t>(set.number)];
      m = std::max(m, magnitude_of(set.value));
    }
  }
  for (const logic::NumericAtom& c : spec.policies->comparisons) {
    const auto& terms = c.comparison.terms;
    if (terms.size() == 1 && held_[static_cast<std::size_t>(terms.front().variable)])
      computed_[static_cast<std::size_t>(c.atom)] = true;
  }
}

std::optional<logic::Diagnostic> HeldNumberCode::refusal() const {
  for (std::size_t n = 0; n < held_.size(); ++n) {
    if (!held_[n]) continue;
    const logic::NumberVar& var = spec_->policies->numbers[n];
    std::string why;
    if (var.kind != logic::NumberKind::Int) {
      why = "is a real: its values are not finitely many";
    } else if (magnitude_[n] > std::numeric_limits<std::int32_t>::max()) {
      why = "takes values beyond Promela's 32-bit int";
    } else {
      continue;
    }
    return logic::Diagnostic{logic::Severity::Error,
                             spec_->numbers[n].location,
                             "promela export: held number '" + var.name + "' " + why,
                             {},
                             codes::kPromelaUnsupported};
  }
  for (const logic::NumericAtom& c : spec_->policies->comparisons) {
    const auto n = static_cast<std::size_t>(c.comparison.terms.front().variable);
    long long factor = 0, bound = 0;
    if (!computed_[static_cast<std::size_t>(c.atom)] ||
        integer_form(c.comparison, magnitude_[n], factor, bound))
      continue;
    const logic::NumberVar& var = spec_->policies->numbers[n];
    return logic::Diagnostic{logic::Severity::Error,
                             spec_->numbers[n].location,
                             "promela export: the comparison '" +
                                 spec_->policies->atoms[static_cast<std::size_t>(c.atom)].name +
                                 "' of held number '" + var.name +
                                 "' does not fit Promela's 32-bit int",
                             {},
                             codes::kPromelaUnsupported};
  }
  return std::nullopt;
}

std::string HeldNumberCode::declarations() const {
  std::string out;
  for (std::size_t n = 0; n < held_.size(); ++n) {
    if (!held_[n]) continue;
    out += "int n_" + num(static_cast<long long>(n)) + ";  /* " +
           comment_text(spec_->policies->numbers[n].name) + " */\nbit ns_" +
           num(static_cast<long long>(n)) + ";\n";
  }
  if (!out.empty()) out += "hidden int nd;\n";
  return out;
}

std::string HeldNumberCode::environment() const {
  Code c;
  for (std::size_t n = 0; n < held_.size(); ++n) {
    if (!held_[n]) continue;
    const bt::NumberDynamics& d = spec_->numbers[n];
    const logic::NumberVar& var = spec_->policies->numbers[n];
    const std::string v = "n_" + num(static_cast<long long>(n)),
                      set = "ns_" + num(static_cast<long long>(n));
    const long long lo = var.min ? var.min->ceil() : 0;
    const std::string drop = "select(nd : " + num(d.drop_min.ceil()) + " .. " +
                             num(d.drop_max.floor()) + "); " + v + " = (" + v + " - nd < " +
                             num(lo) + " -> " + num(lo) + " : " + v + " - nd)";
    c.line("if :: tk == 0 -> select(" + v + " : " + num(d.initial_min.ceil()) + " .. " +
           num(d.initial_max.floor()) + ") :: tk != 0 && " + set + " -> skip :: else -> " +
           (d.drop_max.floor() > 0 ? drop : "skip") + " fi;  /* " + comment_text(var.name) + " */");
    c.line(set + " = 0;");
  }
  for (const logic::NumericAtom& a : spec_->policies->comparisons) {
    if (!computed_[static_cast<std::size_t>(a.atom)]) continue;
    long long factor = 0, bound = 0;
    const auto n = static_cast<std::size_t>(a.comparison.terms.front().variable);
    integer_form(a.comparison, magnitude_[n], factor, bound);
    const std::string x = num(factor) + " * n_" + num(static_cast<long long>(n));
    // The policy language's comparison operators are Promela's.
    const std::string test = x + " " + logic::to_string(a.comparison.op) + " " + num(bound);
    c.line("v_" + num(a.atom) + " = (" + test + " -> 1 : 0);  /* " +
           comment_text(spec_->policies->atoms[static_cast<std::size_t>(a.atom)].name) + " */");
  }
  return c.text();
}

}  // namespace pdbt::mc::promela
