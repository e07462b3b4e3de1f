// A recorded run's held numbers against their dynamics (conformance_held.hpp).
#include "conformance_held.hpp"

#include <algorithm>
#include <limits>
#include <string>

namespace pdbt::mc::detail {

namespace {

std::string values_text(const std::vector<std::int64_t>& values) {
  if (values.empty()) return "no value";
  if (values.size() == 1) return std::to_string(values.front());
  return std::to_string(values.front()) + ".." + std::to_string(values.back());
}

bool fits(const logic::Rational& v) {
  return v.is_integer() && v.floor() >= std::numeric_limits<std::int32_t>::min() &&
         v.floor() <= std::numeric_limits<std::int32_t>::max();
}

}  // namespace

HeldConformance::HeldConformance(const bt::LoadedMission& mission)
    : set_(&mission.policies),
      held_(mission.policies, mission.numbers, mission.tree),
      words_(static_cast<std::size_t>(held_.words()), 0),
      known_(held_.numbers().size(), false) {}

std::vector<NumberFinding> HeldConformance::check(const NumberReadings& readings) {
  std::vector<NumberFinding> out;
  for (std::size_t h = 0; h < known_.size(); ++h) {
    const auto n = static_cast<std::size_t>(held_.numbers()[h]);
    const auto& value = n < readings.size() ? readings[n] : std::nullopt;
    if (!value || !fits(*value)) {
      known_[h] = false;
      continue;
    }
    const std::int64_t v = value->floor();
    if (first_ || known_[h]) {
      const std::vector<std::int64_t> allowed = held_.values_of(h, words_.data(), first_);
      if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
        const std::string& name = set_->numbers[n].name;
        const std::string why =
            first_              ? "its initial interval gives "
            : words_[2 * h + 1] ? "a leaf's SUCCESS at the previous tick set it to "
                                : "after " + std::to_string(words_[2 * h]) + " its dynamics give ";
        out.push_back(
            {"numbers", name + " in " + values_text(allowed), name + " = " + std::to_string(v),
             "'" + name + "' is " + std::to_string(v) + ", but " + why + values_text(allowed)});
      }
    }
    words_[2 * h] = static_cast<std::int32_t>(v);  // the run's value: a wrong one is told once
    words_[2 * h + 1] = 0;
    known_[h] = true;
  }
  first_ = false;
  return out;
}

void HeldConformance::after_tick(const std::vector<bt::TickEvent>& events) {
  const auto sets = held_.sets_of(events);
  for (std::size_t h = 0; h < sets.size(); ++h) {
    if (!sets[h]) continue;
    words_[2 * h] = static_cast<std::int32_t>(*sets[h]);
    words_[2 * h + 1] = 1;
    known_[h] = true;
  }
}

}  // namespace pdbt::mc::detail
