#pragma once
// What is quantified in a mission's probabilistic model (docs/verification.md, "Probabilistic
// model checking"): the probability of each environment atom and the outcome weights of each
// leaf. Whatever has none is left to the scheduler (the model is then an MDP).
#include <optional>
#include <vector>

#include "pdbt/bt/mission.hpp"

namespace pdbt::prob {

struct ProbSpec {
  /// Per policy atom: the probability that it holds when the environment draws it (free and
  /// operator atoms every tick, sticky atoms at ticks where they are false, fixed atoms at tick
  /// 1); none: the scheduler chooses it.
  std::vector<std::optional<double>> atoms;
  /// Per tree node: the outcome weights of a leaf the environment answers; none: the
  /// scheduler chooses its outcome (one per tick, however often the leaf is asked).
  std::vector<std::optional<bt::OutcomeWeights>> leaves;
};

/// The quantities of a loaded mission: atom probabilities and the weights of bound leaves.
ProbSpec spec_of(const bt::LoadedMission& mission);

}  // namespace pdbt::prob
