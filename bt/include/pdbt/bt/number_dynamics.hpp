#pragma once
// How a declared number of the policies (`numbers { battery: int [0, 100]; }`) changes from tick
// to tick in a mission (docs/mission-format.md, "Numbers"). A number is `free` (any value of its
// range at each tick) unless the mission's "environment" gives it an object: then it is *held*:
// it starts anywhere in `initial`, and between two ticks it either takes the value a leaf's
// `sets` gave it on SUCCESS, or drops by some d in `decreasing` (default [0, 0]: it keeps its
// value), clamped at its range's lower end. The one meaning every engine implements.
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/numbers.hpp"
#include "pdbt/logic/rational.hpp"

namespace pdbt::bt {

struct NumberDynamics {
  bool free = true;
  logic::Rational drop_min, drop_max;        // per tick, 0 <= drop_min <= drop_max
  logic::Rational initial_min, initial_max;  // inside the declared range
  logic::SourceLocation location;            // the "environment" entry (empty when free)
};

/// The values a held int number may take at the next tick after taking `value` when no leaf
/// set it: value - d for every integer d in [drop_min, drop_max], clamped at the range's lower
/// end, ascending, without repeats. Precondition: the number is an int with a lower end.
std::vector<std::int64_t> int_drops(const logic::NumberVar& var, const NumberDynamics& dynamics,
                                    std::int64_t value);

}  // namespace pdbt::bt
