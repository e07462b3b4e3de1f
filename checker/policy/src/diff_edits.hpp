#pragma once
// Private to the diff: the edited policies of an action's exclusive component. When both sides
// have the same exclusive groups there (by action names), a situation in which no edited policy
// fires fires the same literals (by action name and level) on both sides, so the action's status
// is the same: every difference lies where some edited policy fires. That lets the region
// search run once per edited policy, over the policies that can fire with it.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "pdbt/logic/policy_set.hpp"

namespace pdbt::policy {

struct EditedPolicies {
  std::vector<int> old_policies, new_policies;  // indices into each side's set
};

/// Per policy of `set`: its level, condition text and literals on `component` (by action name),
/// or "" when it has none there. Equal descriptions fire equal literals on the component.
std::vector<std::string> component_descriptions(const logic::PolicySet& set,
                                                const std::set<int>& component);
/// The exclusive groups on `component`, each as its sorted action names.
std::set<std::string> component_groups(const logic::PolicySet& set, const std::set<int>& component);

/// The policies on the component of the action (by index on each side) whose description
/// (level, condition text, literals on the component by name) the other side lacks; nullopt when
/// the argument above does not apply (an action one side lacks, different components or groups).
std::optional<EditedPolicies> edited_policies(const logic::PolicySet& old_set, int old_action,
                                              const logic::PolicySet& new_set, int new_action);

}  // namespace pdbt::policy
