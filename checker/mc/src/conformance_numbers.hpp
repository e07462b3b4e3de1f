#pragma once
// The numbers of one recorded tick against the model (conformance.hpp, step 1): a run that
// measured its numbers (a simulation's `extra.numbers`) gives the comparison atoms their truth,
// and the model must allow that valuation: each value lies in its declared range (an int an
// integer), the atoms the trace lists agree with the values, and the comparison atoms of each
// number take the values of one of its regions (number_regions.hpp). A tick without values (a
// model's counterexample, a scripted run) is checked on the atoms it lists. Pure: no output.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::mc::detail {

/// One way a tick's numbers are not the model's (a ConformanceDeviation without its tick).
struct NumberFinding {
  std::string field;  // "numbers" (a value) or "regions" (the comparison atoms)
  std::string expected, actual, message;
};

/// Per policy number, the tick's value as the model reads it; none where the run gave none.
using NumberReadings = std::vector<std::optional<logic::Rational>>;

class NumberConformance {
 public:
  /// `set` must outlive this object.
  explicit NumberConformance(const logic::PolicySet& set);

  /// Sets the comparison atoms of `facts` from the values under `extra["numbers"]` (the
  /// comparison of a number without a readable value keeps the listed truth) and returns what
  /// the model does not allow. Never throws on a malformed or extreme value: it is a finding.
  /// `readings` (if given) receives the values read.
  std::vector<NumberFinding> check(const nlohmann::json& extra, logic::Valuation& facts,
                                   NumberReadings* readings = nullptr) const;

 private:
  /// The tick's value of each number, as the model reads it; findings for the unreadable ones.
  NumberReadings values(const nlohmann::json& extra, std::vector<NumberFinding>& out) const;
  void set_atoms(const NumberReadings& values, logic::Valuation& facts,
                 std::vector<NumberFinding>& out) const;
  void check_regions(const logic::Valuation& facts, std::vector<NumberFinding>& out) const;

  const logic::PolicySet* set_;
  logic::PolicySet regions_;  // a copy with the model's region constraints
  // Per region constraint: its index in regions_.constraints and the number it cuts.
  std::vector<std::pair<std::size_t, std::size_t>> region_constraints_;
};

}  // namespace pdbt::mc::detail
