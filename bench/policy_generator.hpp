#pragma once
// Generated policy sets for the checker benchmark (bench/README.md, "Policy checker").
//
// Shape: `atoms` atoms, 50 actions, 4 levels. A chain of nested zones (Zone_k -> Zone_{k-1}, an
// ontology chain) splits situations into K exclusive zones; every regular policy fires in one
// zone (Zone_k & !Zone_{k+1}, plus one or two random literals over the other atoms), and all
// regular policies of one (action, zone) cell give the same literal, so regular policies never
// clash although almost every pair of opposite-polarity policies of an action is a syntactic
// candidate. Planted policies (0.5% of the set) give a clashing literal inside a cell: each
// clashes with the ~2-3 other policies of its cell (unresolved at equal levels, else an override),
// so about 1% of the policies take part in a clash. 0.1% are vacuous (their zone literal
// contradicts the chain). The rest of the atoms form a small ontology forest (10%) and free
// sensor atoms, with a few mutual-exclusion constraints between sensors.
//
// With `numeric` > 0, that fraction of the random literals are comparisons of one of 100
// numbers (ints in [0, 100] and reals in [0, 50]) with a threshold, `meter7 < 30`, instead of a
// sensor atom; the zone literals stay Boolean, so the clash structure is the same.
#include <map>
#include <optional>
#include <random>
#include <string>

#include "pdbt/logic/policy_set.hpp"

namespace pdbt::bench {

struct PolicyBenchShape {
  int policies = 10000;
  int atoms = 1000;
  int actions = 50;
  int levels = 4;
  unsigned seed = 1;
  double numeric = 0;  // fraction of the random literals that are numeric comparisons
};

inline logic::PolicySet generate_policy_set(const PolicyBenchShape& shape) {
  using logic::Expr;
  std::mt19937 rng(shape.seed);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto coin = [&](double p) { return std::bernoulli_distribution(p)(rng); };
  logic::PolicySet set;
  set.file = "generated.policy";
  int line = 1;
  auto at = [&] { return logic::SourceLocation{set.file, line++, 1}; };

  // Class atoms are declared as ontology classes too (Sub -> Super axioms as subclasses), so
  // that write_policy_text's output parses back to the same set.
  auto add_class = [&](const std::string& name, std::optional<int> parent_atom) {
    const int atom = static_cast<int>(set.atoms.size());
    set.atoms.push_back({name, logic::AtomKind::Class, at()});
    logic::OntologyClass c;
    c.name = name;
    c.atom = atom;
    if (parent_atom) {
      for (std::size_t k = 0; k < set.classes.size(); ++k) {
        if (set.classes[k].atom != *parent_atom) continue;
        set.classes[k].subclasses.push_back(static_cast<int>(set.classes.size()));
        c.parent = static_cast<int>(k);
      }
      set.axioms.push_back({Expr::implication(Expr::atom(atom), Expr::atom(*parent_atom)),
                            name + " -> " + set.atoms[static_cast<std::size_t>(*parent_atom)].name,
                            at()});
    }
    set.classes.push_back(std::move(c));
  };
  const int zones = std::max(2, std::min(shape.atoms / 4, shape.policies / (shape.actions * 3)));
  for (int k = 0; k < zones; ++k) {
    add_class("Zone" + std::to_string(k), k > 0 ? std::optional<int>(k - 1) : std::nullopt);
  }
  const int others = shape.atoms - zones;
  const int classes = others / 10;
  for (int i = 0; i < others; ++i) {
    bool is_class = i < classes;
    std::string name = (is_class ? "Thing" : "sensor") + std::to_string(i);
    if (is_class) {
      std::optional<int> parent;
      if (i > 0 && coin(0.7)) parent = zones + uniform(0, i - 1);
      add_class(name, parent);
    } else {
      set.atoms.push_back({name, logic::AtomKind::Free, at()});
    }
  }
  for (int c = 0; c < others / 200; ++c) {
    int a = zones + uniform(classes, others - 1), b = zones + uniform(classes, others - 1);
    if (a == b) continue;
    Expr f = Expr::negation(Expr::conjunction({Expr::atom(a), Expr::atom(b)}));
    set.constraints.push_back({f, f.to_string(set.atom_names()), at()});
  }
  for (int x = 0; x < shape.actions; ++x) set.actions.push_back({"act" + std::to_string(x), at()});
  // Five exclusive pairs; the second action of a pair is never obliged by regular policies.
  for (int g = 0; g + 1 < shape.actions && g < 10; g += 2)
    set.exclusives.push_back({{g, g + 1}, at()});
  auto second_of_pair = [&](int x) { return x < 10 && x % 2 == 1; };
  for (int l = 0; l < shape.levels; ++l) set.levels.push_back({"L" + std::to_string(l), at()});

  // The regular literal of each (action, zone) cell.
  auto cell_literal = [&](int x, int k) {
    std::seed_seq seq{shape.seed, static_cast<unsigned>(x), static_cast<unsigned>(k)};
    std::mt19937 cell(seq);
    int kind = std::uniform_int_distribution<int>(second_of_pair(x) ? 1 : 0, 2)(cell);
    logic::DeonticLiteral lit;
    lit.action = x;
    lit.modality = kind == 2 ? logic::Modality::Permission : logic::Modality::Obligation;
    lit.positive = kind != 1;  // 0: O x, 1: F x, 2: P x
    return lit;
  };
  auto zone = [&](int k) {
    Expr in = Expr::atom(k);
    return k + 1 < zones ? Expr::conjunction({in, Expr::negation(Expr::atom(k + 1))}) : in;
  };
  const int numbers = shape.numeric > 0 ? 100 : 0;
  for (int i = 0; i < numbers; ++i) {
    bool integer = i % 2 == 0;
    set.numbers.push_back({"meter" + std::to_string(i),
                           integer ? logic::NumberKind::Int : logic::NumberKind::Real,
                           logic::Rational(0), logic::Rational(integer ? 100 : 50), "", at()});
  }
  // Comparison atoms are named as the parser names them, so the written set parses back.
  std::map<std::string, int> comparison_atoms;
  auto comparison = [&] {
    int i = uniform(0, numbers - 1);
    static const char* kOps[] = {"<", "<=", ">", ">="};
    int op = uniform(0, 3);
    int threshold = 5 * uniform(1, i % 2 == 0 ? 19 : 9);
    std::string name = set.numbers[static_cast<std::size_t>(i)].name + " " + kOps[op] + " " +
                       std::to_string(threshold);
    auto [it, fresh] = comparison_atoms.try_emplace(name, static_cast<int>(set.atoms.size()));
    if (fresh) {
      set.atoms.push_back({name, logic::AtomKind::Comparison, at()});
      set.comparisons.push_back(
          {it->second,
           {{{i, logic::Rational(1)}}, static_cast<logic::CmpOp>(op), logic::Rational(threshold)}});
    }
    return Expr::atom(it->second);
  };
  auto random_literal = [&] {
    Expr a = numbers > 0 && coin(shape.numeric) ? comparison()
                                                : Expr::atom(zones + uniform(0, others - 1));
    return coin(0.4) ? Expr::negation(a) : a;
  };
  auto add_policy = [&](Expr condition, std::vector<logic::DeonticLiteral> head) {
    logic::Policy p;
    p.name = "pol" + std::to_string(set.policies.size());
    p.level = uniform(0, shape.levels - 1);
    p.condition = std::move(condition);
    p.head = std::move(head);
    p.location = at();
    set.policies.push_back(std::move(p));
  };

  for (int n = 0; n < shape.policies; ++n) {
    int k = uniform(0, zones - 1);
    int x = uniform(0, shape.actions - 1);
    if (n % 1000 == 999) {  // vacuous: inside zone k+1 but outside zone k
      add_policy(Expr::conjunction(
                     {Expr::atom(std::min(k + 1, zones - 1)), Expr::negation(Expr::atom(k))}),
                 {cell_literal(x, k)});
      continue;
    }
    logic::ExprList parts{zone(k), random_literal()};
    if (coin(0.5)) parts.push_back(random_literal());
    if (n % 200 == 199) {  // planted: a literal clashing with the cell's regular one
      logic::DeonticLiteral lit = cell_literal(x, k);
      if (lit.modality == logic::Modality::Permission) {
        lit = {logic::Modality::Obligation, x, false};  // F x against P x
      } else if (lit.positive && x < 10 && x % 2 == 0 && coin(0.5)) {
        lit.action = x + 1;  // O y against O x, exclusive
      } else {
        lit.positive = !lit.positive;  // F x against O x, O x against F x
      }
      add_policy(Expr::conjunction({zone(k), random_literal()}), {lit});
      continue;
    }
    std::vector<logic::DeonticLiteral> head{cell_literal(x, k)};
    if (coin(0.1)) {
      int y = uniform(0, shape.actions - 1);
      if (y != x) head.push_back(cell_literal(y, k));
    }
    add_policy(Expr::conjunction(std::move(parts)), std::move(head));
  }
  return set;
}

}  // namespace pdbt::bench
