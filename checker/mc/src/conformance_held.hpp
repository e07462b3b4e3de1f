#pragma once
// The held numbers of a recorded run against their dynamics (conformance.hpp, step 1;
// bt/number_dynamics.hpp): a held int's value at the first tick lies in its `initial` interval;
// at a later tick it is the value a leaf's SUCCESS set in the model's previous tick, or one of
// the drops from its previous value. A tick that gives a held number no value is not checked,
// and the next tick's value is then not checked against it either. Pure: no output.
#include <cstdint>
#include <vector>

#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/mission.hpp"

#include "conformance_numbers.hpp"
#include "held_numbers.hpp"

namespace pdbt::mc::detail {

class HeldConformance {
 public:
  /// `mission` must outlive this object.
  explicit HeldConformance(const bt::LoadedMission& mission);

  /// Checks one tick's values, then takes them as the held numbers' values.
  std::vector<NumberFinding> check(const NumberReadings& readings);
  /// After the model's tick: the values its leaves' SUCCESS set for the next tick.
  void after_tick(const std::vector<bt::TickEvent>& events);

 private:
  const logic::PolicySet* set_;
  HeldNumbers held_;
  std::vector<std::int32_t> words_;  // HeldNumbers' state words: value, "a leaf set it"
  std::vector<bool> known_;          // per held number: words_ hold its previous value
  bool first_ = true;
};

}  // namespace pdbt::mc::detail
