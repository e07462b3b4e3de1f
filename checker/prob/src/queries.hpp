#pragma once
// The model's properties for the probabilistic ones (check.hpp): a `reachable` monitor per
// reach / expected-ticks formula, and each always / respond property named by a
// `probability_of`, with its own counters only.
#include <vector>

#include "pdbt/bt/mission.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/prob/build.hpp"

namespace pdbt::prob::detail {

struct Queries {
  bt::PropertySet properties;
  std::vector<Target> targets;
  std::vector<int> target_of;  // per probabilistic property: its target
};

logic::Result<Queries> compile_queries(const bt::LoadedMission& mission);

}  // namespace pdbt::prob::detail
