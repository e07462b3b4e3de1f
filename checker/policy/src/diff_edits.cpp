// Edited policies of an action's component (diff_edits.hpp).
#include "diff_edits.hpp"

#include <algorithm>
#include <set>
#include <string>

#include "diff_lifting.hpp"

namespace pdbt::policy {
namespace {

std::set<std::string> component_names(const logic::PolicySet& set, const std::set<int>& component) {
  std::set<std::string> out;
  for (int a : component) out.insert(set.actions[static_cast<std::size_t>(a)].name);
  return out;
}

}  // namespace

std::set<std::string> component_groups(const logic::PolicySet& set,
                                       const std::set<int>& component) {
  std::set<std::string> out;
  for (const auto& group : set.exclusives) {
    if (!component.count(group.actions.front())) continue;
    std::vector<std::string> names;
    for (int a : group.actions) names.push_back(set.actions[static_cast<std::size_t>(a)].name);
    std::sort(names.begin(), names.end());
    std::string text;
    for (const auto& n : names) text += n + ",";
    out.insert(text);
  }
  return out;
}

std::vector<std::string> component_descriptions(const logic::PolicySet& set,
                                                const std::set<int>& component) {
  const std::vector<std::string> atoms = set.atom_names();
  std::vector<std::string> out;
  for (const auto& policy : set.policies) {
    std::string literals;
    for (const auto& l : policy.head) {
      if (!component.count(l.action)) continue;
      literals += (l.modality == logic::Modality::Obligation ? " O" : " P");
      literals += (l.positive ? "+" : "-") + set.actions[static_cast<std::size_t>(l.action)].name;
    }
    out.push_back(literals.empty() ? std::string()
                                   : std::to_string(policy.level) + "|" +
                                         policy.condition.to_string(atoms) + "|" + literals);
  }
  return out;
}

namespace {

std::vector<int> lacking(const std::vector<std::string>& mine,
                         const std::vector<std::string>& theirs) {
  std::set<std::string> other(theirs.begin(), theirs.end());
  std::vector<int> out;
  for (std::size_t p = 0; p < mine.size(); ++p) {
    if (!mine[p].empty() && !other.count(mine[p])) out.push_back(static_cast<int>(p));
  }
  return out;
}

}  // namespace

std::optional<EditedPolicies> edited_policies(const logic::PolicySet& old_set, int old_action,
                                              const logic::PolicySet& new_set, int new_action) {
  if (old_action < 0 || new_action < 0) return std::nullopt;
  std::set<int> old_component = exclusive_component(old_set, old_action);
  std::set<int> new_component = exclusive_component(new_set, new_action);
  if (component_names(old_set, old_component) != component_names(new_set, new_component) ||
      component_groups(old_set, old_component) != component_groups(new_set, new_component)) {
    return std::nullopt;
  }
  auto old_lines = component_descriptions(old_set, old_component);
  auto new_lines = component_descriptions(new_set, new_component);
  return EditedPolicies{lacking(old_lines, new_lines), lacking(new_lines, old_lines)};
}

}  // namespace pdbt::policy
