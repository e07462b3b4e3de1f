#pragma once
// The curve of a bounded reachability property for the mission report: P(the run reaches F at
// a tick <= k) for k = 1..K. prob::check_probabilistic computes the points along with the
// answer (the K matrix-vector products of the bounded solver pass through every k), so the
// report needs no model of its own. Nothing here prints.
#include <string>
#include <vector>

#include "pdbt/prob/check.hpp"

namespace pdbt::mission {

/// min[k - 1], max[k - 1]: the probability within k ticks, over the schedulers of an MDP
/// (equal for a DTMC).
struct ReachCurve {
  std::string name;  // the property's
  int within = 0;    // K
  std::vector<double> min, max;
};

/// The curve of every bounded reach property (`"probability": F, "reach": true, "within": K`)
/// of a checked mission, in the order of Mission::probabilistic_properties.
std::vector<ReachCurve> reach_curves(const prob::ProbReport& report);

}  // namespace pdbt::mission
