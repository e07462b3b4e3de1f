#pragma once
// The environment's draw at one tick (build.cpp): for each value the scheduler may give the
// unquantified open atoms, the distribution over the model's valuation representatives
// (mc::McModel::choices) after conditioning on the axioms and constraints.
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "pdbt/mc/model.hpp"
#include "pdbt/prob/spec.hpp"

#include "environment_key.hpp"

namespace pdbt::prob::detail {

struct RepresentativeMass {
  int representative = 0;  // index into McModel::choices(base, open)
  double p = 0;
};

struct Draws {
  /// One entry per distinct distribution the scheduler can pick; empty: no valid valuation.
  std::vector<std::vector<RepresentativeMass>> per_choice;
  std::unordered_map<std::uint64_t, int> representative_of;  // representative valuation -> index
  std::vector<char> drawn;  // per representative: some entry of per_choice gives it mass
};

/// The draws of an environment, computed once per (base, open).
class DrawCache {
 public:
  DrawCache(const mc::McModel& model, const ProbSpec& spec) : model_(model), spec_(spec) {}
  const Draws& of(const mc::McModel::Environment& env);

 private:
  Draws compute(const mc::McModel::Environment& env) const;
  const mc::McModel& model_;
  const ProbSpec& spec_;
  std::unordered_map<EnvironmentKey, Draws, EnvironmentKeyHash> cache_;
};

}  // namespace pdbt::prob::detail
