#include "pdbt/logic/policy_set.hpp"

#include <algorithm>

namespace pdbt::logic {

namespace {
template <class T>
std::optional<int> find_by_name(const std::vector<T>& items, std::string_view name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

template <class T>
std::vector<std::string> names_of(const std::vector<T>& items) {
  std::vector<std::string> out;
  out.reserve(items.size());
  for (const auto& item : items) out.push_back(item.name);
  return out;
}

bool share_exclusive_group(const PolicySet& set, int x, int y) {
  for (const auto& group : set.exclusives) {
    bool has_x = std::find(group.actions.begin(), group.actions.end(), x) != group.actions.end();
    bool has_y = std::find(group.actions.begin(), group.actions.end(), y) != group.actions.end();
    if (has_x && has_y) return true;
  }
  return false;
}
}  // namespace

std::optional<int> PolicySet::find_atom(std::string_view name) const {
  return find_by_name(atoms, name);
}
std::optional<int> PolicySet::find_action(std::string_view name) const {
  return find_by_name(actions, name);
}
std::optional<int> PolicySet::find_policy(std::string_view name) const {
  return find_by_name(policies, name);
}
std::optional<int> PolicySet::find_level(std::string_view name) const {
  return find_by_name(levels, name);
}
std::optional<int> PolicySet::find_number(std::string_view name) const {
  return find_by_name(numbers, name);
}
const NumericAtom* PolicySet::comparison_of(int atom) const {
  // Comparison atoms are made in atom order, so `comparisons` is sorted by atom.
  auto it = std::lower_bound(comparisons.begin(), comparisons.end(), atom,
                             [](const NumericAtom& c, int a) { return c.atom < a; });
  return it != comparisons.end() && it->atom == atom ? &*it : nullptr;
}
std::vector<std::string> PolicySet::atom_names() const {
  return names_of(atoms);
}
std::vector<std::string> PolicySet::action_names() const {
  return names_of(actions);
}

bool clashes(const PolicySet& set, const DeonticLiteral& a, const DeonticLiteral& b) {
  bool a_obl = a.modality == Modality::Obligation;
  bool b_obl = b.modality == Modality::Obligation;
  if (a.action == b.action) {
    // O x / O !x, O x / P !x, O !x / P x: opposite polarity with at least one obligation.
    return a.positive != b.positive && (a_obl || b_obl);
  }
  return a_obl && b_obl && a.positive && b.positive &&
         share_exclusive_group(set, a.action, b.action);
}

ClashKind clash_kind(const DeonticLiteral& a, const DeonticLiteral& b) {
  if (a.action != b.action) return ClashKind::Exclusive;
  if (a.modality == Modality::Obligation && b.modality == Modality::Obligation) {
    return ClashKind::ObligationProhibition;
  }
  return ClashKind::PermissionProhibition;
}

const char* to_string(ClashKind kind) {
  switch (kind) {
    case ClashKind::ObligationProhibition:
      return "obligation-prohibition";
    case ClashKind::PermissionProhibition:
      return "permission-prohibition";
    case ClashKind::Exclusive:
      return "exclusive";
  }
  return "?";
}

std::string to_string(const PolicySet& set, const DeonticLiteral& literal) {
  const std::string& action = set.actions.at(static_cast<std::size_t>(literal.action)).name;
  if (literal.modality == Modality::Obligation) return (literal.positive ? "O " : "F ") + action;
  return (literal.positive ? "P " : "P !") + action;
}

}  // namespace pdbt::logic
