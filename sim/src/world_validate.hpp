#pragma once
// Cross-field checks of a loaded world: names, references and geometry.
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/sim/world_def.hpp"

namespace pdbt::sim::detail {

/// Appends an error (or warning) for every inconsistency of `world`.
void validate_world(const WorldDef& world, std::vector<logic::Diagnostic>& out);

}  // namespace pdbt::sim::detail
