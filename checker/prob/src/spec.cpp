// The quantities of a loaded mission (spec.hpp).
#include "pdbt/prob/spec.hpp"

namespace pdbt::prob {

ProbSpec spec_of(const bt::LoadedMission& mission) {
  ProbSpec spec;
  spec.atoms = mission.atom_probabilities;
  spec.atoms.resize(mission.policies.atoms.size());
  spec.leaves.resize(mission.tree.nodes.size());
  for (std::size_t n = 0; n < mission.tree.nodes.size(); ++n) {
    const bt::Node& node = mission.tree.nodes[n];
    if (!node.is_leaf() || !node.leaf.bound) continue;
    const bt::BindingSpec* binding = mission.mission.find_binding(node.id);
    if (binding && binding->weights) spec.leaves[n] = *binding->weights;
  }
  return spec;
}

}  // namespace pdbt::prob
