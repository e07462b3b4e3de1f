#include "pdbt/logic/evaluator.hpp"

#include <cstdint>
#include <unordered_set>

namespace pdbt::logic {

const char* to_string(ActionStatus status) {
  switch (status) {
    case ActionStatus::Unregulated:
      return "unregulated";
    case ActionStatus::Permitted:
      return "permitted";
    case ActionStatus::Obliged:
      return "obliged";
    case ActionStatus::Forbidden:
      return "forbidden";
    case ActionStatus::Conflict:
      return "conflict";
  }
  return "?";
}

Evaluator::Evaluator(const PolicySet& set) : set_(&set) {}

bool Evaluator::is_situation(const Valuation& values) const {
  for (const auto& axiom : set_->axioms) {
    if (!axiom.formula.evaluate(values)) return false;
  }
  for (const auto& constraint : set_->constraints) {
    if (!constraint.formula.evaluate(values)) return false;
  }
  return true;
}

Valuation Evaluator::with_numbers(Valuation values, const NumberValues& numbers) const {
  for (const NumericAtom& c : set_->comparisons) {
    values.at(static_cast<std::size_t>(c.atom)) = c.comparison.holds(numbers);
  }
  return values;
}

bool Evaluator::in_range(const NumberValues& numbers) const {
  if (numbers.size() != set_->numbers.size()) return false;
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    if (!set_->numbers[i].admits(numbers[i])) return false;
  }
  return true;
}

bool Evaluator::is_situation(const Valuation& values, const NumberValues& numbers) const {
  return in_range(numbers) && is_situation(with_numbers(values, numbers));
}

namespace {
struct FiredLiteral {
  int policy;
  int index;  // position in the policy's head
  int level;
  DeonticLiteral literal;
};

std::vector<FiredLiteral> fired_literals(const PolicySet& set, const std::vector<bool>& fired) {
  std::vector<FiredLiteral> out;
  for (std::size_t p = 0; p < set.policies.size(); ++p) {
    if (!fired[p]) continue;
    const Policy& policy = set.policies[p];
    for (std::size_t i = 0; i < policy.head.size(); ++i) {
      out.push_back({static_cast<int>(p), static_cast<int>(i), policy.level, policy.head[i]});
    }
  }
  return out;
}

ActionStatus status_of(const PolicySet& set, int action, const std::vector<FiredLiteral>& live) {
  bool obliged = false, forbidden = false, permitted = false;
  for (const auto& a : live) {
    if (a.literal.action != action) continue;
    for (const auto& b : live) {
      if (clashes(set, a.literal, b.literal)) return ActionStatus::Conflict;
    }
    if (a.literal.modality == Modality::Obligation) {
      (a.literal.positive ? obliged : forbidden) = true;
    } else if (a.literal.positive) {
      permitted = true;
    }
  }
  if (obliged) return ActionStatus::Obliged;
  if (forbidden) return ActionStatus::Forbidden;
  if (permitted) return ActionStatus::Permitted;
  return ActionStatus::Unregulated;
}
}  // namespace

Evaluation Evaluator::evaluate(const Valuation& values) const {
  const PolicySet& set = *set_;
  Evaluation result;
  result.fired.resize(set.policies.size());
  result.defeated.resize(set.policies.size());
  for (std::size_t p = 0; p < set.policies.size(); ++p) {
    result.fired[p] = set.policies[p].condition.evaluate(values);
    result.defeated[p].assign(set.policies[p].head.size(), false);
  }
  std::vector<FiredLiteral> all = fired_literals(set, result.fired);
  std::vector<FiredLiteral> live;
  for (const auto& a : all) {
    bool defeated = false;
    for (const auto& b : all) {
      if (b.level > a.level && clashes(set, a.literal, b.literal)) defeated = true;
    }
    if (defeated) {
      result.defeated[static_cast<std::size_t>(a.policy)][static_cast<std::size_t>(a.index)] = true;
    } else {
      live.push_back(a);
    }
  }
  result.status.resize(set.actions.size());
  for (std::size_t x = 0; x < set.actions.size(); ++x) {
    result.status[x] = status_of(set, static_cast<int>(x), live);
  }
  // A pair of policies may clash on several literals; it is listed once, in first-seen order.
  // A hash set, not a scan of the list: with n clashing policies the list has n^2/2 pairs.
  std::unordered_set<std::uint64_t> listed;
  for (const auto& a : live) {
    for (const auto& b : live) {
      if (a.policy > b.policy || a.level != b.level) continue;
      if (!clashes(set, a.literal, b.literal)) continue;
      const std::uint64_t key =
          (std::uint64_t(std::uint32_t(a.policy)) << 32) | std::uint32_t(b.policy);
      if (listed.insert(key).second) result.unresolved.emplace_back(a.policy, b.policy);
    }
  }
  return result;
}

}  // namespace pdbt::logic
