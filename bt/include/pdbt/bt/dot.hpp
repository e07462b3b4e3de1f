#pragma once
// Graphviz DOT of an executable tree: controls as boxes labelled with their symbol (→ Sequence,
// ? Fallback, ⇉ Parallel, ...), decorators as hexagons, conditions as ellipses, actions as
// rounded boxes, SubTrees as folder tabs; action nodes that perform a policy action show it,
// gated ones filled, ungated ones dashed and red. Deterministic output (node ids in pre-order).
#include <string>

#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::bt {

/// `policies` names the performed actions (nullptr: "action #i").
std::string to_dot(const Tree& tree, const logic::PolicySet* policies = nullptr);

}  // namespace pdbt::bt
