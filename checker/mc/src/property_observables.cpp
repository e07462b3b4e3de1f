// What the properties see of a valuation (property_observables.hpp).
#include "pdbt/mc/property_observables.hpp"

namespace pdbt::mc {

std::vector<int> atom_only_roots(const bt::Formula& f) {
  using Op = bt::FormulaOp;
  const std::size_t n = f.nodes.size();
  // Children precede parents in Formula::nodes, so one forward pass decides each node.
  std::vector<char> pure(n, 0), has_atom(n, 0), under_pure(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const bt::FormulaNode& node = f.nodes[i];
    const auto l = static_cast<std::size_t>(node.lhs), r = static_cast<std::size_t>(node.rhs);
    switch (node.op) {
      case Op::Atom:
        pure[i] = has_atom[i] = 1;
        break;
      case Op::True:
      case Op::False:
        pure[i] = 1;
        break;
      case Op::Not:
        pure[i] = pure[l];
        has_atom[i] = has_atom[l];
        break;
      case Op::And:
      case Op::Or:
      case Op::Implies:
      case Op::Iff:
        pure[i] = pure[l] && pure[r];
        has_atom[i] = has_atom[l] || has_atom[r];
        break;
      default:
        break;
    }
    if (pure[i]) {
      for (int child : {node.lhs, node.rhs}) {
        if (child >= 0) under_pure[static_cast<std::size_t>(child)] = 1;
      }
    }
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < n; ++i) {
    if (pure[i] && has_atom[i] && !under_pure[i]) roots.push_back(static_cast<int>(i));
  }
  return roots;
}

void PropertyObservables::add(const bt::Formula& formula) {
  for (int root : atom_only_roots(formula)) roots_.emplace_back(&formula, root);
}

std::uint64_t PropertyObservables::values(const std::vector<bool>& facts) const {
  bt::TickView view;  // atom-only sub-formulas read nothing but the facts
  view.facts = &facts;
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < roots_.size(); ++i) {
    const auto& [formula, node] = roots_[i];
    if (bt::evaluate_node(*formula, node, view)) bits |= std::uint64_t{1} << i;
  }
  return bits;
}

}  // namespace pdbt::mc
