// The conditioned draw of a tick's valuation (valuation_sampler.hpp).
#include "valuation_sampler.hpp"

#include <algorithm>

namespace pdbt::prob::detail {

std::optional<std::uint64_t> ValuationSampler::draw(const mc::McModel::Environment& env,
                                                    std::mt19937_64& random) {
  const Distribution& d = of(env);
  if (d.valuations.empty()) return std::nullopt;
  const double u = std::uniform_real_distribution<double>(0, d.cumulative.back())(random);
  const auto at = std::upper_bound(d.cumulative.begin(), d.cumulative.end(), u);
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(at - d.cumulative.begin()),
                                       d.valuations.size() - 1);
  return d.valuations[i];
}

const ValuationSampler::Distribution& ValuationSampler::of(const mc::McModel::Environment& env) {
  const auto key = std::make_pair(env.base, env.open);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  return cache_.emplace(key, compute(env)).first->second;
}

ValuationSampler::Distribution ValuationSampler::compute(
    const mc::McModel::Environment& env) const {
  std::vector<int> bits;  // the open atoms, in increasing order (representatives' entry order)
  for (int i = 0; i < 64; ++i) {
    if ((env.open >> i) & 1) bits.push_back(i);
  }
  const std::vector<int> reps = model_.representatives(env.base, env.open);
  Distribution d;
  double total = 0;
  for (std::uint64_t m = 0; m < reps.size(); ++m) {
    if (reps[m] < 0) continue;  // violates an axiom or constraint
    std::uint64_t v = env.base;
    double w = 1;
    for (std::size_t j = 0; j < bits.size(); ++j) {
      const bool on = (m >> j) & 1;
      const auto& p = spec_.atoms[static_cast<std::size_t>(bits[j])];
      const double q = p ? *p : 0.5;
      w *= on ? q : 1 - q;
      if (on) v |= std::uint64_t{1} << bits[j];
    }
    if (w <= 0) continue;
    total += w;
    d.valuations.push_back(v);
    d.cumulative.push_back(total);
  }
  return d;
}

}  // namespace pdbt::prob::detail
