// Conflicts in words, shared by every rendering.
#include "pdbt/policy/numeric_witness.hpp"
#include "pdbt/policy/report.hpp"

namespace pdbt::policy {

namespace {
std::string atom_phrase(const logic::AtomInfo& atom, bool value) {
  switch (atom.kind) {
    case logic::AtomKind::Class:
      return (value ? "a " : "no ") + atom.name + " is present";
    case logic::AtomKind::Attribute:
      return atom.name + (value ? " holds" : " does not hold");
    case logic::AtomKind::Comparison:
      return atom.name + (value ? " holds" : " does not hold");
    case logic::AtomKind::Free:
      break;
  }
  return atom.name + (value ? " is true" : " is false");
}

const logic::Policy& policy(const logic::PolicySet& set, int p) {
  return set.policies[static_cast<std::size_t>(p)];
}

std::string verb(const logic::PolicySet& set, const logic::DeonticLiteral& l, bool pronoun) {
  std::string action = pronoun ? "it" : set.actions[static_cast<std::size_t>(l.action)].name;
  if (l.modality == logic::Modality::Obligation)
    return (l.positive ? "obliges " : "forbids ") + action;
  return (l.positive ? "permits " : "permits not doing ") + action;
}

std::string who(const logic::PolicySet& set, int p) {
  const auto& pol = policy(set, p);
  std::string out = pol.name + " (line " + std::to_string(pol.location.line);
  if (set.levels.size() > 1)
    out += ", level " + set.levels[static_cast<std::size_t>(pol.level)].name;
  return out + ")";
}
}  // namespace

std::string describe_witness(const logic::PolicySet& set,
                             const std::vector<WitnessLiteral>& witness) {
  if (witness.empty()) return "in every situation";
  WitnessView view = view_witness(set, witness);
  std::vector<std::string> phrases;
  for (const auto& w : view.literals) {
    phrases.push_back(atom_phrase(set.atoms[static_cast<std::size_t>(w.atom)], w.value));
  }
  for (const auto& n : view.numbers) {
    phrases.push_back(set.numbers[static_cast<std::size_t>(n.number)].name + " is in " +
                      interval_text(n));
  }
  std::string out = "when ";
  for (std::size_t i = 0; i < phrases.size(); ++i) {
    if (i > 0) out += i + 1 == phrases.size() ? " and " : ", ";
    out += phrases[i];
  }
  return out;
}

std::string describe_clash(const logic::PolicySet& set, const Conflict& c) {
  int a = c.first_policy, b = c.second_policy;
  int la = c.first_literal, lb = c.second_literal;
  if (c.overridden && c.winner != a) {
    std::swap(a, b);
    std::swap(la, lb);
  }
  const auto& lit_a = policy(set, a).head[static_cast<std::size_t>(la)];
  const auto& lit_b = policy(set, b).head[static_cast<std::size_t>(lb)];
  bool same_action = lit_a.action == lit_b.action;
  std::string out = who(set, a) + " " + verb(set, lit_a, false);
  if (c.overridden) {
    out += " and overrides " + who(set, b) + ", which " + verb(set, lit_b, same_action);
  } else if (a == b) {
    out += " and also " + verb(set, lit_b, same_action);
  } else {
    out += " and " + who(set, b) + " " + verb(set, lit_b, same_action);
  }
  if (!same_action) {
    out += ", but " + set.actions[static_cast<std::size_t>(lit_a.action)].name + " and " +
           set.actions[static_cast<std::size_t>(lit_b.action)].name + " are exclusive";
  }
  return out;
}

}  // namespace pdbt::policy
