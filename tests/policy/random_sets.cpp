#include "random_sets.hpp"

namespace pdbt::reference {

namespace {
using logic::Expr;

int uniform(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
bool coin(std::mt19937& rng, double p) {
  return std::bernoulli_distribution(p)(rng);
}

Expr random_formula(std::mt19937& rng, int atoms, int depth) {
  if (depth == 0 || coin(rng, 0.3)) {
    Expr a = Expr::atom(uniform(rng, 0, atoms - 1));
    return coin(rng, 0.35) ? Expr::negation(a) : a;
  }
  Expr l = random_formula(rng, atoms, depth - 1);
  Expr r = random_formula(rng, atoms, depth - 1);
  switch (uniform(rng, 0, 5)) {
    case 0:
    case 1:
      return Expr::conjunction({l, r});
    case 2:
    case 3:
      return Expr::disjunction({l, r});
    case 4:
      return Expr::implication(l, r);
    default:
      return coin(rng, 0.5) ? Expr::equivalence(l, r) : Expr::negation(l);
  }
}

logic::SourceLocation at(int line) {
  return {"random.policy", line, 1};
}
}  // namespace

logic::PolicySet random_policy_set(std::mt19937& rng, const RandomSetOptions& o) {
  logic::PolicySet set;
  set.file = "random.policy";
  int line = 1;
  const int atoms = uniform(rng, 1, o.max_atoms);
  for (int a = 0; a < atoms; ++a) {
    set.atoms.push_back({"x" + std::to_string(a), logic::AtomKind::Free, at(line++)});
  }
  // Acyclic implications x_i -> x_j (j < i), like Sub -> Super and C.a -> C.
  for (int a = 1; a < atoms; ++a) {
    if (!coin(rng, 0.3)) continue;
    int super = uniform(rng, 0, a - 1);
    set.axioms.push_back({Expr::implication(Expr::atom(a), Expr::atom(super)),
                          set.atoms[static_cast<std::size_t>(a)].name + " -> " +
                              set.atoms[static_cast<std::size_t>(super)].name,
                          at(line++)});
  }
  const int constraints = uniform(rng, 0, o.max_constraints);
  for (int c = 0; c < constraints; ++c) {
    Expr f = random_formula(rng, atoms, 2);
    set.constraints.push_back({f, f.to_string(set.atom_names()), at(line++)});
  }
  const int actions = uniform(rng, 1, o.max_actions);
  for (int x = 0; x < actions; ++x) set.actions.push_back({"act" + std::to_string(x), at(line)});
  ++line;
  if (actions >= 2) {
    const int groups = uniform(rng, 0, 2);
    for (int g = 0; g < groups; ++g) {
      logic::ExclusiveGroup group;
      group.location = at(line++);
      for (int x = 0; x < actions; ++x) {
        if (coin(rng, 0.6)) group.actions.push_back(x);
      }
      if (group.actions.size() >= 2) set.exclusives.push_back(group);
    }
  }
  const int levels = uniform(rng, 1, o.max_levels);
  for (int l = 0; l < levels; ++l) set.levels.push_back({"L" + std::to_string(l), at(line)});
  ++line;
  const int policies = uniform(rng, 1, o.max_policies);
  for (int p = 0; p < policies; ++p) {
    logic::Policy policy;
    policy.name = "P" + std::to_string(p);
    policy.level = uniform(rng, 0, levels - 1);
    policy.condition = random_formula(rng, atoms, 3);
    const int literals = coin(rng, 0.25) ? 2 : 1;
    for (int i = 0; i < literals; ++i) {
      logic::DeonticLiteral lit;
      lit.modality = coin(rng, 0.65) ? logic::Modality::Obligation : logic::Modality::Permission;
      lit.action = uniform(rng, 0, actions - 1);
      lit.positive = coin(rng, 0.5);
      policy.head.push_back(lit);
    }
    policy.location = at(line++);
    policy.source_text = policy.condition.to_string(set.atom_names());
    set.policies.push_back(policy);
  }
  return set;
}

}  // namespace pdbt::reference
