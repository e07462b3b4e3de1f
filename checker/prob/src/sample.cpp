// Monte Carlo runs through the bt/ executor (sample.hpp).
#include "pdbt/prob/sample.hpp"

#include <cmath>
#include <random>

#include "pdbt/bt/property_monitor.hpp"
#include "pdbt/prob/diagnostic_codes.hpp"
#include "valuation_sampler.hpp"

namespace pdbt::prob {
namespace {

class RandomOracle final : public bt::Oracle {
 public:
  RandomOracle(const ProbSpec& spec, std::mt19937_64& random) : spec_(spec), random_(random) {}
  void new_tick() { answered_.clear(); }
  bt::Status leaf_outcome(int node, bt::StatusMask allowed) override {
    const auto& w = spec_.leaves[static_cast<std::size_t>(node)];
    static constexpr bt::Status kOrder[] = {bt::Status::Running, bt::Status::Success,
                                            bt::Status::Failure};
    if (w) {
      double u = std::uniform_real_distribution<double>(0, 1)(random_), sum = 0;
      bt::Status last = bt::Status::Failure;
      for (bt::Status s : kOrder) {
        if (!(allowed & bt::mask_of(s))) continue;
        last = s;
        sum += w->of(s);
        if (u < sum) return s;
      }
      return last;
    }
    return static_cast<bt::Status>(remembered(2 * node, [&] {
      std::vector<bt::Status> options;
      for (bt::Status s : kOrder) {
        if (allowed & bt::mask_of(s)) options.push_back(s);
      }
      return static_cast<int>(
          options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(random_)]);
    }));
  }
  bool gate_open(int node) override {
    return remembered(2 * node + 1, [&] { return static_cast<int>(random_() & 1); }) != 0;
  }

 private:
  // The scheduler's answer is one per tick, however often the question is asked.
  template <class Draw>
  int remembered(int question, Draw draw) {
    for (const auto& [q, a] : answered_) {
      if (q == question) return a;
    }
    answered_.emplace_back(question, draw());
    return answered_.back().second;
  }
  const ProbSpec& spec_;
  std::mt19937_64& random_;
  std::vector<std::pair<int, int>> answered_;
};

}  // namespace

logic::Result<Samples> sample_runs(const mc::McModel& model, const ProbSpec& spec,
                                   const std::vector<Target>& targets,
                                   const SampleOptions& options) {
  logic::Result<Samples> result;
  if (auto refused = mc::held_number_refusal(model.spec(), "the probabilistic model")) {
    result.diagnostics.push_back(std::move(*refused));
    return result;
  }
  Samples samples;
  samples.targets.resize(targets.size());
  const mc::McSpec& ms = model.spec();
  std::mt19937_64 random(options.seed);
  RandomOracle oracle(spec, random);
  detail::ValuationSampler valuations(model, spec);
  bt::TickResult tick_result;
  bt::MonitorResult outcomes;
  std::vector<bool> executing;
  for (std::uint64_t run = 0; run < options.runs; ++run) {
    if (options.deadline.passed()) break;  // between runs: the finished ones stay unbiased
    bt::TreeState ts = bt::initial_state(*ms.tree);
    bt::MonitorState monitor = bt::initial_monitor_state(*ms.properties);
    std::uint64_t persistent = 0;
    std::vector<char> hit(targets.size(), 0);
    std::size_t open_targets = targets.size();
    for (auto& t : samples.targets) t.first_hit.push_back(0);
    for (int tick = 1; tick <= options.max_ticks && open_targets > 0; ++tick) {
      const auto env = model.environment(tick == 1, persistent);
      const auto v = valuations.draw(env, random);
      if (!v) {
        result.diagnostics.push_back(
            {logic::Severity::Error,
             {},
             "at tick " + std::to_string(tick) + " of a sampled run, no valuation is valid",
             {},
             codes::kModel});
        return result;
      }
      const mc::Situation& sit = model.situation(*v);
      const std::vector<bool> facts = model.facts_of(*v);
      oracle.new_tick();
      bt::TickInput in{&facts, &sit.statuses, &oracle};
      model.executor().tick(ts, in, tick_result);
      executing.assign(ms.policies->actions.size(), false);
      for (std::size_t x = 0; x < executing.size() && x < tick_result.executing.size(); ++x)
        executing[x] = tick_result.executing[x] != 0;
      const bt::TickView view = model.tick_view(
          std::min(tick, model.layout().tick_cap), facts, sit.statuses, sit.any_conflict, executing,
          tick_result.returned.data(), ts.words.data(), tick_result.ok());
      const bool last = model.ends_run(tick_result.ok(), tick_result.root);
      bt::monitor_tick(*ms.properties, view, last, monitor, outcomes);
      for (std::size_t i = 0; i < targets.size(); ++i) {
        if (hit[i] ||
            outcomes.outcomes[static_cast<std::size_t>(targets[i].property)] != targets[i].outcome)
          continue;
        hit[i] = 1;
        --open_targets;
        samples.targets[i].first_hit.back() = tick;
      }
      if (last) break;
      persistent = 0;
      for (std::size_t a = 0; a < tick_result.next_facts.size(); ++a) {
        if (tick_result.next_facts[a]) persistent |= std::uint64_t{1} << a;
      }
      persistent &= model.persistent_mask();
    }
    ++samples.runs;
  }
  result.value = std::move(samples);
  return result;
}

std::uint64_t TargetSamples::hits_within(int k) const {
  std::uint64_t hits = 0;
  for (int t : first_hit) hits += t > 0 && (k < 0 || t <= k);
  return hits;
}

Interval wilson_99(std::uint64_t hits, std::uint64_t runs) {
  if (runs == 0) return {0, 1};
  constexpr double z = 2.5758293035489004;  // the 99.5 % quantile of the standard normal
  const double n = static_cast<double>(runs), p = static_cast<double>(hits) / n;
  const double denominator = 1 + z * z / n;
  const double centre = (p + z * z / (2 * n)) / denominator;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denominator;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace pdbt::prob
