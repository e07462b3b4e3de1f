#pragma once
// The concrete policy evaluator (no solver): which policies fire in a situation, which of their
// literals are defeated, and every action's effective status. Used at run time by the
// behavior-tree executor and the simulation, and to re-check every solver witness.
#include <cstdint>
#include <vector>

#include "pdbt/logic/policy_set.hpp"

namespace pdbt::logic {

/// An assignment of every atom of a policy set, indexed like PolicySet::atoms.
using Valuation = std::vector<bool>;
/// Values of the declared numbers, indexed like PolicySet::numbers. Exact rationals, so that
/// `x < 1.5` at x = 1.5 is false as written (a double would make 0.1 + 0.2 > 0.3).
using NumberValues = std::vector<Rational>;

enum class ActionStatus : std::uint8_t { Unregulated, Permitted, Obliged, Forbidden, Conflict };
const char* to_string(ActionStatus status);  // "unregulated", "permitted", ...

struct Evaluation {
  std::vector<bool> fired;                  // per policy: its condition holds
  std::vector<std::vector<bool>> defeated;  // per policy, per head literal (false when not fired)
  std::vector<ActionStatus> status;         // per action
  /// Unresolved conflicts in this situation: pairs (p, q), p <= q (p == q when one policy's head
  /// clashes with itself), of fired policies with clashing undefeated literals at the same level.
  std::vector<std::pair<int, int>> unresolved;
};

class Evaluator {
 public:
  explicit Evaluator(const PolicySet& set);

  /// True when `values` satisfies every axiom and every constraint (it is a situation).
  bool is_situation(const Valuation& values) const;
  /// The semantics of docs/policy-language.md, applied to one valuation (situation or not).
  /// Comparison atoms count as given; with numbers, set them first with with_numbers().
  Evaluation evaluate(const Valuation& values) const;

  /// `values` with every comparison atom set to its comparison under `numbers` (one value per
  /// declared number). The other atoms keep their values.
  Valuation with_numbers(Valuation values, const NumberValues& numbers) const;
  /// Every number is in its declared range, and an integer when declared int.
  bool in_range(const NumberValues& numbers) const;
  /// in_range(numbers) and is_situation(with_numbers(values, numbers)).
  bool is_situation(const Valuation& values, const NumberValues& numbers) const;

 private:
  const PolicySet* set_;
};

}  // namespace pdbt::logic
