#pragma once
// Private to the checker: policies that mean the same up to the order and repetition of the
// operands of & and | and of their head literals. Two such policies at one level are
// interchangeable in every question the findings ask: both are vacuous or neither, both shadowed
// or neither, and each is redundant while the other is present.
#include <string>
#include <vector>

#include "pdbt/logic/policy_set.hpp"

namespace pdbt::policy::detail {

/// A text equal for two policies exactly when they are equal up to that reordering.
std::string policy_key(const logic::Policy& policy);
/// For each policy, the first policy (by index) with the same key: itself when it is the first.
std::vector<int> first_of_kind(const logic::PolicySet& set);

}  // namespace pdbt::policy::detail
