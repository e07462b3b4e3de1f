#pragma once
// Held numbers in the Promela export (bt/number_dynamics.hpp, as held_numbers.hpp keeps them in
// the explicit state): a held int number N is `int n_N` with a bit `ns_N` (a leaf's SUCCESS set
// it this tick). At the start of a tick the environment gives it any value of its initial
// interval (tick 1), keeps a set value, or drops it by any d of `decreasing`, clamped at its
// range's lower end; its comparison atoms v_A are then computed from it, not chosen.
#include <optional>
#include <string>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/mc/model.hpp"

namespace pdbt::mc::promela {

class HeldNumberCode {
 public:
  explicit HeldNumberCode(const McSpec& spec);

  /// A located error for a held number the export cannot write exactly (its values or a
  /// comparison's integer form may leave Promela's 32-bit int), if any.
  std::optional<logic::Diagnostic> refusal() const;
  /// Per policy number: held.
  const std::vector<bool>& held() const { return held_; }
  /// Per policy atom: a comparison of a held number, computed from its value.
  const std::vector<bool>& computed_atoms() const { return computed_; }
  std::string declarations() const;
  /// The start of the environment: the held numbers' values and their comparison atoms.
  std::string environment() const;

 private:
  const McSpec* spec_;
  std::vector<bool> held_;
  std::vector<bool> computed_;
  std::vector<long long> magnitude_;  // per policy number: a bound on its held values' |value|
};

}  // namespace pdbt::mc::promela
