// The status of an action depends only on the literals on its exclusive component (the action
// and, transitively, the actions sharing an exclusive group with it): clashes and defeats never
// leave the component. Equal descriptions of that slice mean equal status functions.
#include "diff_signature.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <vector>
#include "diff_edits.hpp"
#include "diff_lifting.hpp"

namespace pdbt::policy {
namespace {

std::string signature(const logic::PolicySet& set, int action) {
  if (action < 0) return "";
  std::set<int> component = exclusive_component(set, action);
  std::string out;
  for (const auto& line : component_descriptions(set, component)) {
    if (!line.empty()) out += line + "\n";
  }
  if (out.empty()) return "";  // no literal on the component: unregulated everywhere
  for (const auto& g : component_groups(set, component)) out += "exclusive " + g + "\n";
  return out;
}

}  // namespace

bool same_status_function(const logic::PolicySet& old_set, int old_action,
                          const logic::PolicySet& new_set, int new_action) {
  return signature(old_set, old_action) == signature(new_set, new_action);
}

}  // namespace pdbt::policy
