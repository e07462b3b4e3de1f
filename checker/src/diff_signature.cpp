// The status of an action depends only on the literals on its exclusive component (the action
// and, transitively, the actions sharing an exclusive group with it): clashes and defeats never
// leave the component. Equal descriptions of that slice mean equal status functions.
#include "diff_signature.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <vector>
#include "diff_lifting.hpp"

namespace pdbt::checker {
namespace {

std::string signature(const logic::PolicySet& set, int action) {
  if (action < 0) return "";
  std::set<int> component = exclusive_component(set, action);
  const std::vector<std::string> atoms = set.atom_names();
  std::string out;
  for (const auto& policy : set.policies) {
    std::string literals;
    for (const auto& l : policy.head) {
      if (!component.count(l.action)) continue;
      literals += (l.modality == logic::Modality::Obligation ? " O" : " P");
      literals += (l.positive ? "+" : "-") + set.actions[static_cast<std::size_t>(l.action)].name;
    }
    if (literals.empty()) continue;
    out += std::to_string(policy.level) + "|" + policy.condition.to_string(atoms) + "|" + literals +
           "\n";
  }
  if (out.empty()) return "";  // no literal on the component: unregulated everywhere
  std::vector<std::string> groups;
  for (const auto& group : set.exclusives) {
    if (!component.count(group.actions.front())) continue;
    std::vector<std::string> names;
    for (int a : group.actions) names.push_back(set.actions[static_cast<std::size_t>(a)].name);
    std::sort(names.begin(), names.end());
    std::string text;
    for (const auto& n : names) text += n + ",";
    groups.push_back(text);
  }
  std::sort(groups.begin(), groups.end());
  for (const auto& g : groups) out += "exclusive " + g + "\n";
  return out;
}

}  // namespace

bool same_status_function(const logic::PolicySet& old_set, int old_action,
                          const logic::PolicySet& new_set, int new_action) {
  return signature(old_set, old_action) == signature(new_set, new_action);
}

}  // namespace pdbt::checker
