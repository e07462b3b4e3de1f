// A recorded tick's numbers against the model's regions (conformance_numbers.hpp).
#include "conformance_numbers.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "pdbt/mc/number_regions.hpp"

namespace pdbt::mc::detail {

namespace {
using logic::Rational;

// Far beyond any threshold a policy writes, and exact in int64 rationals at 1/1000.
constexpr double kLargest = 1e12;

std::string range_text(const logic::NumberVar& var) {
  auto end = [](const std::optional<Rational>& r, const char* none) {
    return r ? r->to_decimal() : std::string(none);
  };
  return std::string(logic::to_string(var.kind)) + " [" + end(var.min, "-inf") + ", " +
         end(var.max, "inf") + "]";
}

// The value as the model reads it: an int exactly, a real to the nearest 1/1000 (the
// simulation's own rounding, so its values come back exact); nothing when it has no such form.
std::optional<Rational> exact(const logic::NumberVar& var, double v) {
  if (!std::isfinite(v) || std::fabs(v) > kLargest) return std::nullopt;
  if (var.kind == logic::NumberKind::Int) {
    if (v != std::floor(v)) return std::nullopt;
    return Rational(static_cast<std::int64_t>(v));
  }
  return Rational(std::llround(v * 1000.0), 1000);
}

bool all_known(const logic::LinearComparison& c,
               const std::vector<std::optional<Rational>>& values) {
  for (const auto& t : c.terms) {
    if (!values[static_cast<std::size_t>(t.variable)]) return false;
  }
  return true;
}
}  // namespace

NumberConformance::NumberConformance(const logic::PolicySet& set) : set_(&set), regions_(set) {
  const std::size_t before = regions_.constraints.size();
  // A comparison of several numbers leaves the copy without regions (the model checker refuses
  // such a mission); the values are still checked.
  if (set.comparisons.empty() || !add_region_constraints(regions_).empty()) return;
  // add_region_constraints appends one per number that a comparison of it alone mentions, in
  // the numbers' order.
  std::size_t next = before;
  for (std::size_t n = 0; n < set.numbers.size(); ++n) {
    for (const logic::NumericAtom& c : set.comparisons) {
      const auto& terms = c.comparison.terms;
      if (terms.size() != 1 || static_cast<std::size_t>(terms.front().variable) != n) continue;
      region_constraints_.push_back({next++, n});
      break;
    }
  }
}

NumberReadings NumberConformance::values(const nlohmann::json& extra,
                                         std::vector<NumberFinding>& out) const {
  NumberReadings values(set_->numbers.size());
  if (!extra.is_object() || !extra.contains("numbers")) return values;
  const nlohmann::json& numbers = extra["numbers"];
  if (!numbers.is_object()) {
    out.push_back({"numbers", "an object of the numbers' values", numbers.dump(),
                   "extra.numbers is not an object of values"});
    return values;
  }
  for (std::size_t n = 0; n < set_->numbers.size(); ++n) {
    const logic::NumberVar& var = set_->numbers[n];
    auto it = numbers.find(var.name);
    if (it == numbers.end()) {
      out.push_back({"numbers", "a value of " + var.name, "none",
                     "the tick measures numbers but gives '" + var.name + "' no value"});
      continue;
    }
    std::optional<Rational> v = it->is_number() ? exact(var, it->get<double>()) : std::nullopt;
    if (!v) {
      out.push_back({"numbers", "a value of " + range_text(var), it->dump(),
                     "'" + var.name + "' = " + it->dump() + " is not a value the model can take (" +
                         range_text(var) + ")"});
      continue;
    }
    if (!var.admits(*v)) {
      out.push_back(
          {"numbers", var.name + " in " + range_text(var), var.name + " = " + v->to_decimal(),
           "'" + var.name + "' = " + v->to_decimal() + " lies outside its declared range " +
               range_text(var) + ": the model never takes it"});
    }
    values[n] = v;
  }
  return values;
}

void NumberConformance::set_atoms(const NumberReadings& values, logic::Valuation& facts,
                                  std::vector<NumberFinding>& out) const {
  std::vector<Rational> known(values.size());
  for (std::size_t n = 0; n < values.size(); ++n) known[n] = values[n].value_or(Rational(0));
  for (const logic::NumericAtom& c : set_->comparisons) {
    if (!all_known(c.comparison, values)) continue;
    bool truth = false;
    try {
      truth = c.comparison.holds(known);
    } catch (const std::overflow_error&) {
      continue;  // beyond exact arithmetic: the listed truth stands
    }
    const auto a = static_cast<std::size_t>(c.atom);
    const std::string& name = set_->atoms[a].name;
    if (facts[a] != truth) {
      out.push_back({"numbers", name + (truth ? " true" : " false"),
                     name + (facts[a] ? " true" : " false"),
                     "'" + name + "' is listed " + (facts[a] ? "true" : "false") +
                         " but the tick's values make it " + (truth ? "true" : "false")});
    }
    facts[a] = truth;
  }
}

void NumberConformance::check_regions(const logic::Valuation& facts,
                                      std::vector<NumberFinding>& out) const {
  for (const auto& [index, number] : region_constraints_) {
    const logic::Constraint& c = regions_.constraints[index];
    if (c.formula.evaluate(facts)) continue;
    std::string held;
    for (const logic::NumericAtom& a : set_->comparisons) {
      const auto& terms = a.comparison.terms;
      if (terms.size() != 1 || static_cast<std::size_t>(terms.front().variable) != number ||
          !facts[static_cast<std::size_t>(a.atom)]) {
        continue;
      }
      held += (held.empty() ? "" : ", ") + set_->atoms[static_cast<std::size_t>(a.atom)].name;
    }
    const std::string& name = set_->numbers[number].name;
    out.push_back({"regions", "the comparisons of one value of " + name, "[" + held + "]",
                   "no value of '" + name + "' makes exactly [" + held +
                       "] hold among its comparisons: the model never chooses them"});
  }
}

std::vector<NumberFinding> NumberConformance::check(const nlohmann::json& extra,
                                                    logic::Valuation& facts,
                                                    NumberReadings* readings) const {
  std::vector<NumberFinding> out;
  if (set_->numbers.empty()) return out;
  NumberReadings read = values(extra, out);
  set_atoms(read, facts, out);
  if (readings) *readings = std::move(read);
  check_regions(facts, out);
  return out;
}

}  // namespace pdbt::mc::detail
