#pragma once
// Monte Carlo cross-check of the exact solvers: random runs of the abstract model through the
// bt/ executor, independent of the model construction (build.hpp). Per tick the environment
// draws every open atom (quantified ones by their probability, the others with probability
// 1/2) conditioned on the axioms and constraints: directly from the valid valuations and their
// renormalised weights (redrawing until valid would be the same distribution, but some
// missions' valid valuations have a mass of 10^-7); a leaf with weights draws its outcome each time
// it is asked, any other leaf or gate answers uniformly, once per tick. For a DTMC the estimates
// are of the exact values; for an MDP of one randomised scheduler, inside [Pmin, Pmax].
#include <cstdint>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/mc/model.hpp"
#include "pdbt/prob/build.hpp"
#include "pdbt/prob/spec.hpp"

namespace pdbt::prob {

struct SampleOptions {
  std::uint64_t runs = 1000;
  std::uint64_t seed = 1;
  int max_ticks = 10'000;  // a run is cut after this many ticks
  mc::Deadline deadline;   // passed: no further run starts (Samples::runs says how many ran)
};

/// Per target and run: the first tick that hit the target, 0 when none did (within the cut).
struct TargetSamples {
  std::vector<int> first_hit;
  /// Runs that hit the target at a tick <= k (k < 0: at any tick).
  std::uint64_t hits_within(int k) const;
};

struct Samples {
  std::uint64_t runs = 0;
  std::vector<TargetSamples> targets;
};

/// Samples `options.runs` runs, each up to options.max_ticks ticks or until every target was
/// hit, fewer when the deadline passes first. Error: a tick where no valuation is valid.
logic::Result<Samples> sample_runs(const mc::McModel& model, const ProbSpec& spec,
                                   const std::vector<Target>& targets,
                                   const SampleOptions& options);

/// The 99 % Wilson score interval of `hits` successes in `runs` trials.
struct Interval {
  double low = 0, high = 0;
};
Interval wilson_99(std::uint64_t hits, std::uint64_t runs);

}  // namespace pdbt::prob
