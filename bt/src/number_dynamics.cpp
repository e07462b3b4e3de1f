#include "pdbt/bt/number_dynamics.hpp"

#include <algorithm>
#include <tuple>

#include "number_resolve.hpp"
#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::bt {

std::vector<std::int64_t> int_drops(const logic::NumberVar& var, const NumberDynamics& dynamics,
                                    std::int64_t value) {
  const std::int64_t low = var.min ? var.min->ceil() : value - dynamics.drop_max.floor();
  std::vector<std::int64_t> out;
  for (std::int64_t d = dynamics.drop_min.ceil(); d <= dynamics.drop_max.floor(); ++d) {
    const std::int64_t next = std::max(low, value - d);
    if (out.empty() || out.back() != next) out.push_back(next);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace pdbt::bt

namespace pdbt::bt::detail {
namespace {
using logic::Rational;

struct Checker {
  const logic::NumberVar& var;
  std::vector<logic::Diagnostic>& diags;

  void error(const logic::SourceLocation& at, std::string message) {
    diags.push_back({logic::Severity::Error, at, std::move(message), {}, codes::kMissionBinding});
  }

  NumberDynamics resolve(const NumberDynamicsSpec& spec) {
    NumberDynamics d;
    d.free = false;
    d.location = spec.location;
    const bool integer = var.kind == logic::NumberKind::Int;
    if (spec.decreasing) {
      std::tie(d.drop_min, d.drop_max) = *spec.decreasing;
      if (integer && !(d.drop_min.is_integer() && d.drop_max.is_integer()))
        error(spec.decreasing_location,
              "'" + var.name + "' is an int: it drops by whole numbers per tick");
      if (Rational(0) < d.drop_max && !var.min)
        error(spec.decreasing_location,
              "'" + var.name + "' decreases but its range has no lower end to stop at: declare " +
                  "its range in the policy file");
    }
    if (spec.initial) {
      std::tie(d.initial_min, d.initial_max) = *spec.initial;
      if (!var.admits(d.initial_min) || !var.admits(d.initial_max))
        error(spec.initial_location, "the initial interval of '" + var.name +
                                         "' must lie in its declared range" +
                                         (integer ? " and end at integers" : ""));
    } else if (var.min && var.max) {
      d.initial_min = *var.min;
      d.initial_max = *var.max;
    } else {
      error(spec.location, "'" + var.name + "' has no declared range to start anywhere in: " +
                               "give it \"initial\": [lo, hi]");
    }
    return d;
  }
};
}  // namespace

const NumberDynamicsSpec* find_number_dynamics(const Mission& mission, const std::string& number) {
  for (const auto& spec : mission.number_dynamics) {
    if (spec.number == number) return &spec;
  }
  return nullptr;
}

std::vector<NumberDynamics> resolve_number_dynamics(const Mission& mission,
                                                    const logic::PolicySet& policies,
                                                    std::vector<logic::Diagnostic>& diagnostics) {
  std::vector<NumberDynamics> out(policies.numbers.size());
  for (const NumberDynamicsSpec& spec : mission.number_dynamics) {
    auto n = policies.find_number(spec.number);
    if (!n) {
      std::vector<std::string> names;
      for (const auto& v : policies.numbers) names.push_back(v.name);
      const std::string what = policies.find_atom(spec.number)
                                   ? "'" + spec.number + "' is an atom: its dynamics is one of " +
                                         "free/sticky/fixed/operator/never"
                                   : "unknown number '" + spec.number + "'";
      diagnostics.push_back({logic::Severity::Error, spec.location, what,
                             logic::closest_name(spec.number, names), codes::kMissionUnknownName});
      continue;
    }
    const auto& var = policies.numbers[static_cast<std::size_t>(*n)];
    out[static_cast<std::size_t>(*n)] = Checker{var, diagnostics}.resolve(spec);
  }
  return out;
}

}  // namespace pdbt::bt::detail
