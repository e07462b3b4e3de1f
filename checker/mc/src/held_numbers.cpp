// Held numbers in the explicit state (held_numbers.hpp).
#include "held_numbers.hpp"

#include <algorithm>
#include <limits>

namespace pdbt::mc::detail {

bool HeldRange::fits_int32() const {
  return low >= std::numeric_limits<std::int32_t>::min() &&
         high <= std::numeric_limits<std::int32_t>::max();
}

HeldRange held_int_range(const logic::NumberVar& var, const bt::NumberDynamics& dynamics,
                         const bt::Tree& tree, int number) {
  std::int64_t least = dynamics.initial_min.ceil(), most = dynamics.initial_max.floor();
  for (const bt::Node& n : tree.nodes) {
    for (const bt::NumberSet& s : n.leaf.sets) {
      if (s.number != number) continue;
      least = std::min(least, s.value.floor());
      most = std::max(most, s.value.floor());
    }
  }
  const bool drops = logic::Rational(0) < dynamics.drop_max;
  return {drops && var.min ? var.min->ceil() : least, most};
}

HeldNumbers::HeldNumbers(const logic::PolicySet& policies,
                         const std::vector<bt::NumberDynamics>& dynamics, const bt::Tree& tree)
    : slot_of_(policies.numbers.size(), -1), tree_(&tree) {
  for (std::size_t n = 0; n < dynamics.size() && n < policies.numbers.size(); ++n) {
    const logic::NumberVar& var = policies.numbers[n];
    if (dynamics[n].free || var.kind != logic::NumberKind::Int) continue;
    slot_of_[n] = static_cast<int>(held_.size());
    Held h{static_cast<int>(n), &var, dynamics[n], {}};
    for (const auto& c : policies.comparisons) {
      if (c.comparison.terms.size() == 1 && c.comparison.terms.front().variable == h.number) {
        h.comparisons.push_back(&c);
        atoms_ |= std::uint64_t{1} << c.atom;
      }
    }
    held_.push_back(std::move(h));
    numbers_.push_back(static_cast<int>(n));
  }
}

std::vector<std::int64_t> HeldNumbers::values_of(std::size_t slot, const std::int32_t* words,
                                                 bool first) const {
  const Held& held = held_[slot];
  std::vector<std::int64_t> values;
  if (first) {
    for (std::int64_t v = held.dynamics.initial_min.ceil(); v <= held.dynamics.initial_max.floor();
         ++v)
      values.push_back(v);
  } else if (words[2 * slot + 1] != 0) {
    values.push_back(words[2 * slot]);
  } else {
    values = bt::int_drops(*held.var, held.dynamics, words[2 * slot]);
  }
  return values;
}

void HeldNumbers::candidates(const std::int32_t* words, bool first,
                             std::vector<std::vector<std::int64_t>>& out) const {
  out.assign(1, {});
  for (std::size_t h = 0; h < held_.size(); ++h) {
    const std::vector<std::int64_t> values = values_of(h, words, first);
    std::vector<std::vector<std::int64_t>> grown;
    grown.reserve(out.size() * values.size());
    for (const auto& partial : out) {
      for (std::int64_t v : values) {
        grown.push_back(partial);
        grown.back().push_back(v);
      }
    }
    out = std::move(grown);
  }
}

std::uint64_t HeldNumbers::true_atoms(const std::vector<std::int64_t>& values) const {
  std::uint64_t bits = 0;
  std::vector<logic::Rational> by_number(slot_of_.size());
  for (std::size_t h = 0; h < held_.size(); ++h)
    by_number[static_cast<std::size_t>(held_[h].number)] = logic::Rational(values[h]);
  for (const Held& held : held_) {
    for (const logic::NumericAtom* c : held.comparisons) {
      if (c->comparison.holds(by_number)) bits |= std::uint64_t{1} << c->atom;
    }
  }
  return bits;
}

std::vector<std::optional<std::int64_t>> HeldNumbers::sets_of(
    const std::vector<bt::TickEvent>& events) const {
  std::vector<std::optional<std::int64_t>> sets(held_.size());
  if (held_.empty()) return sets;  // most missions: the events need not be read
  for (const bt::TickEvent& e : events) {
    if (e.status != bt::Status::Success) continue;
    for (const bt::NumberSet& s : tree_->nodes[static_cast<std::size_t>(e.node)].leaf.sets) {
      const int slot = slot_of_[static_cast<std::size_t>(s.number)];
      if (slot >= 0) sets[static_cast<std::size_t>(slot)] = s.value.floor();
    }
  }
  return sets;
}

void HeldNumbers::next_words(const std::vector<std::int64_t>& values,
                             const std::vector<std::optional<std::int64_t>>& sets,
                             std::int32_t* out) const {
  for (std::size_t h = 0; h < held_.size(); ++h) {
    out[2 * h] = static_cast<std::int32_t>(sets[h] ? *sets[h] : values[h]);
    out[2 * h + 1] = sets[h] ? 1 : 0;
  }
}

}  // namespace pdbt::mc::detail
