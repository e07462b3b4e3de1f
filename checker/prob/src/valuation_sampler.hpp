#pragma once
// The environment's draw at one tick for the Monte Carlo runs (sample.hpp): every open atom by
// its probability (an unquantified one with probability 1/2), conditioned on the axioms and
// constraints. The valid valuations of an environment and their cumulative weights are listed
// once; a draw is a binary search, so a valid set of tiny mass costs no more than a large one.
#include <cstdint>
#include <optional>
#include <random>
#include <unordered_map>
#include <utility>
#include <vector>

#include "pdbt/mc/model.hpp"
#include "pdbt/prob/spec.hpp"

#include "environment_key.hpp"

namespace pdbt::prob::detail {

class ValuationSampler {
 public:
  ValuationSampler(const mc::McModel& model, const ProbSpec& spec) : model_(model), spec_(spec) {}
  /// A valuation of `env` by the conditioned distribution; nullopt when none is valid.
  std::optional<std::uint64_t> draw(const mc::McModel::Environment& env, std::mt19937_64& random);

 private:
  struct Distribution {
    std::vector<std::uint64_t> valuations;  // the valid ones
    std::vector<double> cumulative;         // cumulative[i]: total weight of valuations 0..i
  };
  const Distribution& of(const mc::McModel::Environment& env);
  Distribution compute(const mc::McModel::Environment& env) const;
  const mc::McModel& model_;
  const ProbSpec& spec_;
  std::unordered_map<EnvironmentKey, Distribution, EnvironmentKeyHash> cache_;
};

}  // namespace pdbt::prob::detail
