#pragma once
// The one meaning of an environment atom's dynamics (mission.hpp's Dynamics): which values the
// environment may give the atom on a tick. The explicit engine and conformance call it, and the
// Promela export asks it which atoms it stores; the Z3 unrolling (symbolic_unroll.cpp) and the
// Promela guards (promela.cpp environment()) state the same rule in their own language.
#include <optional>

#include "pdbt/bt/mission.hpp"

namespace pdbt::bt {

/// The value an atom with dynamics `d` must have on a tick, or nullopt when the environment may
/// choose either. `first`: the mission's first tick; `previous`: the atom's value after the
/// previous tick, the leaves' effects included (ignored on the first tick).
///   free, operator: any value;  sticky: any value until it is true, then true;
///   fixed: any value on the first tick, then kept;  never: false on the first tick, then kept
///   (only an effect makes it true).
std::optional<bool> forced_value(Dynamics d, bool first, bool previous);

/// Whether the environment may give the atom the value `next` on that tick.
bool allows(Dynamics d, bool first, bool previous, bool next);

/// Whether the model must store the atom's value from tick to tick to apply `d`.
bool keeps_value(Dynamics d);

}  // namespace pdbt::bt
