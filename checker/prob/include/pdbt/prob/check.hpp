#pragma once
// `pdbt verify --probabilistic`: the mission's probabilistic properties (bt::ProbPropertySource)
// on its DTMC / MDP (docs/verification.md, "Probabilistic model checking"). The model's
// properties are only those the probabilistic ones need: a `reachable` monitor per reach or
// expected-ticks formula, and each always / respond property a `probability_of` names (its
// counters only), so the state space is the explicit engine's projected on them.
#include <optional>
#include <string>
#include <vector>

#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/trace.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/prob/build.hpp"
#include "pdbt/prob/sample.hpp"
#include "pdbt/prob/solve.hpp"

namespace pdbt::prob {

struct ProbOptions {
  BuildOptions build;
  SolveOptions solve;
  std::uint64_t samples = 0;  // Monte Carlo runs beside the exact values; 0: none
  std::uint64_t seed = 1;
  int sample_max_ticks = 10'000;
};

enum class Verdict : std::uint8_t { None, Holds, Violated, Unknown };  // None: no "at_most"
const char* to_string(Verdict verdict);  // "", "holds", "violated", "unknown"

/// A Monte Carlo estimate: of the probability (reach, violation) with its 99 % Wilson
/// interval, or of the expected ticks over the runs that hit (with a 99 % normal interval).
struct Estimate {
  std::uint64_t runs = 0, hits = 0;
  double value = 0, low = 0, high = 0;
};

/// The most likely path to the event of a violated threshold (likely_path.hpp), rebuilt as a
/// trace in verify's format (its extra names the property, "violated" and the cause).
struct LikelyCounterexample {
  double probability = 0;
  int ticks = 0;
  std::string cause;
  bt::Trace trace;
};

struct PropertyAnswer {
  const bt::ProbPropertySource* source = nullptr;
  bool mdp = false;
  Answer answer;
  Verdict verdict = Verdict::None;
  double seconds = 0;  // solve time
  std::optional<Estimate> estimate;
  /// Set when the threshold of a reach or violation property is violated.
  std::optional<LikelyCounterexample> counterexample;
  /// A bounded reach property (`within` K): P(within k) for k = 1..K, the last one the answer.
  ReachPoints curve;
};

struct ProbReport {
  bool mdp = false;
  std::size_t states = 0, choices = 0, edges = 0;
  std::uint64_t transitions = 0;  // model transitions enumerated while building
  double build_seconds = 0;
  std::vector<PropertyAnswer> properties;  // Mission::probabilistic_properties order
};

/// Builds the model once and answers every probabilistic property; a violated threshold of a
/// reach or violation property gets its most likely counterexample. Located errors: an unknown
/// or unusable `probability_of` name, a formula that does not parse, a name used twice; model
/// errors (no valid valuation, limits) name the mission file (no line: they are about all of it).
logic::Result<ProbReport> check_probabilistic(const bt::LoadedMission& mission,
                                              const ProbOptions& options = {});

}  // namespace pdbt::prob
