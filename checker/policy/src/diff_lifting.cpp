// Three-valued justification of policy conditions (see diff_lifting.hpp).
#include "diff_lifting.hpp"

#include <algorithm>

namespace pdbt::policy {
namespace {

using logic::Expr;
using logic::Op;

// A child is cheap to justify when it is an atom already chosen.
bool already_chosen(const Expr& e, const std::vector<bool>& chosen) {
  const Expr* x = &e;
  while (x->op() == Op::Not) x = &x->children()[0];
  return x->op() == Op::Atom && chosen[static_cast<std::size_t>(x->atom_index())];
}

void force(const Expr& e, const std::vector<bool>& values, std::vector<bool>& chosen) {
  const auto& kids = e.children();
  switch (e.op()) {
    case Op::True:
    case Op::False:
      return;
    case Op::Atom:
      chosen[static_cast<std::size_t>(e.atom_index())] = true;
      return;
    case Op::Not:
      return force(kids[0], values, chosen);
    case Op::And:
    case Op::Or: {
      // The value that decides the connective alone: false for And, true for Or.
      bool deciding = e.op() == Op::Or;
      if (e.evaluate(values) != deciding) {
        for (const Expr& k : kids) force(k, values, chosen);
        return;
      }
      const Expr* pick = nullptr;
      for (const Expr& k : kids) {
        if (k.evaluate(values) != deciding) continue;
        if (!pick || already_chosen(k, chosen)) pick = &k;
        if (already_chosen(k, chosen)) break;
      }
      return force(*pick, values, chosen);
    }
    case Op::Implies:  // !a | b
      if (!kids[0].evaluate(values)) return force(kids[0], values, chosen);
      if (kids[1].evaluate(values)) return force(kids[1], values, chosen);
      force(kids[0], values, chosen);
      return force(kids[1], values, chosen);
    case Op::Iff:
      force(kids[0], values, chosen);
      return force(kids[1], values, chosen);
  }
}

}  // namespace

void force_conditions(const logic::PolicySet& set, const std::vector<int>& policies,
                      const std::vector<bool>& values, std::vector<bool>& chosen) {
  for (int p : policies) force(set.policies[static_cast<std::size_t>(p)].condition, values, chosen);
}

void ImplicationGraph::add(const logic::PolicySet& set, const std::vector<int>& vocabulary) {
  auto edge = [&](const Expr& f) {
    if (f.op() != Op::Implies) return;
    const Expr& a = f.children()[0];
    const Expr& b = f.children()[1];
    if (a.op() != Op::Atom || b.op() != Op::Atom) return;
    auto from = static_cast<std::size_t>(vocabulary[static_cast<std::size_t>(a.atom_index())]);
    auto to = static_cast<std::size_t>(vocabulary[static_cast<std::size_t>(b.atom_index())]);
    std::size_t n = std::max(from, to) + 1;
    if (implies.size() < n) implies.resize(n), implied_by.resize(n);
    implies[from].push_back(static_cast<int>(to));
    implied_by[to].push_back(static_cast<int>(from));
  };
  for (const auto& a : set.axioms) edge(a.formula);
  for (const auto& c : set.constraints) edge(c.formula);
}

void ImplicationGraph::drop_implied(std::vector<signed char>& literals) const {
  std::vector<int> seen(literals.size(), -1);
  for (std::size_t x = 0; x < literals.size() && x < implies.size(); ++x) {
    if (literals[x] < 0) continue;
    // x=false follows from a false atom x implies; x=true from a true atom implying x.
    const auto& next = literals[x] == 0 ? implies : implied_by;
    std::vector<int> stack{static_cast<int>(x)};
    seen[x] = static_cast<int>(x);
    bool found = false;
    while (!stack.empty() && !found) {
      auto node = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      if (node >= next.size()) continue;
      for (int y : next[node]) {
        auto u = static_cast<std::size_t>(y);
        if (u >= literals.size() || seen[u] == static_cast<int>(x)) continue;
        seen[u] = static_cast<int>(x);
        if (literals[u] == literals[x]) {
          found = true;
          break;
        }
        stack.push_back(y);
      }
    }
    if (found) literals[x] = -1;
  }
}

std::set<int> exclusive_component(const logic::PolicySet& set, int action) {
  std::set<int> component{action};
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& group : set.exclusives) {
      if (std::none_of(group.actions.begin(), group.actions.end(),
                       [&](int a) { return component.count(a) > 0; })) {
        continue;
      }
      for (int a : group.actions) grew |= component.insert(a).second;
    }
  }
  return component;
}

std::vector<int> status_policies(const logic::PolicySet& set, int action) {
  std::vector<int> out;
  if (action < 0) return out;
  std::set<int> component = exclusive_component(set, action);
  for (std::size_t p = 0; p < set.policies.size(); ++p) {
    const auto& head = set.policies[p].head;
    if (std::any_of(head.begin(), head.end(), [&](const logic::DeonticLiteral& l) {
          return component.count(l.action) > 0;
        })) {
      out.push_back(static_cast<int>(p));
    }
  }
  return out;
}

}  // namespace pdbt::policy
