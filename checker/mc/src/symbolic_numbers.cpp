// The held numbers in the Z3 encoding (symbolic_numbers.hpp), and the symbolic engines' refusals.
#include "symbolic_numbers.hpp"

#include <algorithm>
#include <limits>

#include "held_numbers.hpp"
#include "pdbt/mc/diagnostic_codes.hpp"

namespace pdbt::mc::symbolic {

NumberTerms::NumberTerms(const McModel& model) {
  const McSpec& spec = model.spec();
  numbers_ = spec.policies->numbers.size();
  begin_ = model.layout().number_begin;
  for (int number : model.held_numbers().numbers()) {
    Held h;
    h.number = number;
    h.var = &spec.policies->numbers[static_cast<std::size_t>(number)];
    h.dynamics = spec.numbers[static_cast<std::size_t>(number)];
    const detail::HeldRange range = detail::held_int_range(*h.var, h.dynamics, *spec.tree, number);
    h.low = range.low;
    h.high = range.high;
    const bool drops = logic::Rational(0) < h.dynamics.drop_max;
    if (drops && !h.var->min) {  // bt::load_mission refuses it; a spec built by hand may not
      refuse(h, "drops without a lower end to stop at");
    } else if (!range.fits_int32()) {
      refuse(h, "is held with values beyond 32-bit integers; the model checker keeps a held " +
                    std::string("int in a 32-bit word: narrow its range"));
    }
    if (!refusal_.empty()) h.low = h.high = 0;
    h.width = bits_for(h.high - h.low);
    for (const auto& c : spec.policies->comparisons) {
      if (c.comparison.terms.size() == 1 && c.comparison.terms.front().variable == number)
        h.comparisons.push_back(&c);
    }
    held_.push_back(std::move(h));
  }
}

void NumberTerms::refuse(const Held& h, const std::string& why) {
  if (!refusal_.empty()) return;
  refusal_ = logic::format(logic::Diagnostic{logic::Severity::Error,
                                             h.dynamics.location,
                                             "'" + h.var->name + "' " + why,
                                             {},
                                             codes::kModelInexactNumbers});
}

std::vector<unsigned> NumberTerms::widths() const {
  std::vector<unsigned> out;
  for (const Held& h : held_) {
    out.push_back(h.width);
    out.push_back(1);
  }
  return out;
}

Expr NumberTerms::holds(const Terms& t, const Held& h, const logic::NumericAtom& c,
                        const Expr& x) const {
  // On the integers the comparison keeps its truth on (-inf, f - 1], [f], [g], [g + 1, inf)
  // for f, g the floor and ceiling of its cut: the runs of those inside [low, high] where it
  // holds, each evaluated by the explicit engine's own LinearComparison::holds.
  const logic::Rational cut = c.comparison.bound / c.comparison.terms.front().coefficient;
  std::vector<std::int64_t> starts{h.low};
  for (std::int64_t s : {cut.floor(), cut.ceil(), cut.ceil() + 1}) {
    if (s > starts.back() && s <= h.high) starts.push_back(s);
  }
  std::vector<logic::Rational> values(numbers_);
  auto at = [&](std::int64_t v) { return t.bv(v - h.low, h.width); };
  Expr out = t.truth(false);
  for (std::size_t i = 0; i < starts.size();) {
    values[static_cast<std::size_t>(h.number)] = logic::Rational(starts[i]);
    if (!c.comparison.holds(values)) {
      ++i;
      continue;
    }
    std::size_t end = i + 1;  // the run of segments where it holds: [starts[i], starts[end])
    for (; end < starts.size(); ++end) {
      values[static_cast<std::size_t>(h.number)] = logic::Rational(starts[end]);
      if (!c.comparison.holds(values)) break;
    }
    // Open-ended at both ends of [low, high], so that a word beyond high - low (no state the
    // engines reach) still gives a function of the value.
    Expr run = i == 0 ? t.truth(true) : Expr(z3::uge(x, at(starts[i])));
    if (end < starts.size()) run = t.conj(run, z3::ule(x, at(starts[end] - 1)));
    out = t.disj(out, run);
    i = end;
  }
  return out;
}

std::vector<Expr> NumberTerms::choose(const Terms& t, const std::vector<Expr>& s, const Expr& first,
                                      const std::string& prefix, std::vector<Expr>& facts,
                                      std::vector<Expr>& constraints) const {
  std::vector<Expr> values;
  for (std::size_t k = 0; k < held_.size(); ++k) {
    const Held& h = held_[k];
    const bt::NumberDynamics& d = h.dynamics;
    auto at = [&](std::int64_t v) { return t.bv(v, h.width); };
    const Expr& stored = s[static_cast<std::size_t>(begin_) + 2 * k];
    const Expr& was_set = s[static_cast<std::size_t>(begin_) + 2 * k + 1];
    Expr x = t.ctx().bv_const((prefix + "num" + std::to_string(k)).c_str(), h.width);
    Expr initial = t.conj(z3::ule(at(d.initial_min.ceil() - h.low), x),
                          z3::ule(x, at(d.initial_max.floor() - h.low)));
    // stored - by, clamped at low (0 here); a drop beyond the word's values clamps alike.
    const std::int64_t widest = (std::int64_t{1} << h.width) - 1;
    auto dropped_by = [&](std::int64_t by) {
      const Expr amount = at(std::clamp<std::int64_t>(by, 0, widest));
      return t.ite(t.fold(z3::uge(stored, amount)), t.fold(stored - amount), at(0));
    };
    Expr dropped = t.conj(z3::ule(dropped_by(d.drop_max.floor()), x),
                          z3::ule(x, dropped_by(d.drop_min.ceil())));
    Expr later = t.ite(t.eq(was_set, t.bv(1, 1)), t.eq(x, stored), dropped);
    constraints.push_back(t.ite(first, initial, later));
    for (const logic::NumericAtom* c : h.comparisons)
      facts[static_cast<std::size_t>(c->atom)] = holds(t, h, *c, x);
    values.push_back(x);
  }
  return values;
}

void NumberTerms::next(const Terms& t, const std::vector<Expr>& values, const TickOutputs& out,
                       std::vector<Expr>& next) const {
  for (std::size_t k = 0; k < held_.size(); ++k) {
    const Held& h = held_[k];
    const auto number = static_cast<std::size_t>(h.number);
    if (number >= out.number_set.size()) {  // no leaf sets it
      next.push_back(values[k]);
      next.push_back(t.bv(0, 1));
      continue;
    }
    const Expr& set = out.number_set[number];
    Expr given = t.narrow(t.fold(out.number_value[number] - t.bv(h.low, 32)), h.width);
    next.push_back(t.ite(set, given, values[k]));
    next.push_back(t.ite(set, t.bv(1, 1), t.bv(0, 1)));
  }
}

void NumberTerms::candidates(const Terms& t, const std::vector<Expr>& s,
                             std::vector<Expr>& out) const {
  for (std::size_t k = 0; k < held_.size(); ++k) {
    const Held& h = held_[k];
    if (h.high - h.low + 1 < (std::int64_t{1} << h.width))
      out.push_back(
          z3::ule(s[static_cast<std::size_t>(begin_) + 2 * k], t.bv(h.high - h.low, h.width)));
  }
}

std::int32_t NumberTerms::decode(int word, std::uint64_t bits, bool first) const {
  if (first) return 0;
  const auto k = static_cast<std::size_t>((word - begin_) / 2);
  if ((word - begin_) % 2 == 1) return static_cast<std::int32_t>(bits);
  return static_cast<std::int32_t>(held_[k].low + static_cast<std::int64_t>(bits));
}

std::vector<std::string> NumberTerms::names() const {
  std::vector<std::string> out;
  for (const Held& h : held_) {
    std::string value = h.var->name;
    if (h.low > 0) value += " - " + std::to_string(h.low);
    if (h.low < 0) value += " + " + std::to_string(-h.low);
    out.push_back(value);
    out.push_back("set(" + h.var->name + ")");
  }
  return out;
}

std::string refusal(const McModel& model, const TickEncoder& encoder) {
  if (!encoder.unsupported().empty()) return encoder.unsupported();
  return NumberTerms(model).refusal();
}

}  // namespace pdbt::mc::symbolic
