#pragma once
// The held numbers of a model (bt/number_dynamics.hpp) as the explicit engine keeps them: an
// int number's value is stored in the state, so the abstraction is exact for it. Per held
// number the state holds two words: its value, and 1 when a leaf's `sets` gave that value (the
// next tick takes it as it is) or 0 (the next tick drops from it). Before tick 1 both words are
// unused: the tick takes any value of the initial interval. A held number's comparison atoms
// are no choice of the environment: its value fixes them.
#include <cstdint>
#include <vector>

#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/number_dynamics.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::mc::detail {

/// The least and largest value held int `number` takes in any run of a mission with this tree:
/// a drop stops at the range's lower end (a number that drops has one); nothing else goes below
/// the least value of `initial` or of a leaf's `sets`, or above the largest.
struct HeldRange {
  std::int64_t low = 0, high = 0;
  bool fits_int32() const;
};
HeldRange held_int_range(const logic::NumberVar& var, const bt::NumberDynamics& dynamics,
                         const bt::Tree& tree, int number);

class HeldNumbers {
 public:
  /// `dynamics`: per policy number. Only held int numbers are kept (the spec refuses the rest).
  HeldNumbers(const logic::PolicySet& policies, const std::vector<bt::NumberDynamics>& dynamics,
              const bt::Tree& tree);

  bool empty() const { return held_.empty(); }
  int words() const { return 2 * static_cast<int>(held_.size()); }
  /// The comparison atoms of the held numbers.
  std::uint64_t atoms() const { return atoms_; }

  /// The values held number `slot` (an index into numbers()) may take at this tick, ascending:
  /// its initial interval when `first`, else the value a leaf set when the state's flag says
  /// so, else the drops from its value (`words` as for candidates).
  std::vector<std::int64_t> values_of(std::size_t slot, const std::int32_t* words,
                                      bool first) const;
  /// The values (one per held number) the tick may give them, from the state's number words
  /// (`words`, words() of them; unused when `first`). Cleared first.
  void candidates(const std::int32_t* words, bool first,
                  std::vector<std::vector<std::int64_t>>& out) const;
  /// The held numbers' comparison atoms that hold under `values` (bit i = atom i).
  std::uint64_t true_atoms(const std::vector<std::int64_t>& values) const;
  /// Per held number, the value the tick's last SUCCESS of a leaf that sets it gives, if any.
  std::vector<std::optional<std::int64_t>> sets_of(const std::vector<bt::TickEvent>& events) const;
  /// The next state's number words after a tick with `values` and leaf `sets`.
  void next_words(const std::vector<std::int64_t>& values,
                  const std::vector<std::optional<std::int64_t>>& sets, std::int32_t* out) const;
  /// The held numbers' values of a tick, by policy number (for traces).
  const std::vector<int>& numbers() const { return numbers_; }

 private:
  struct Held {
    int number = 0;
    const logic::NumberVar* var = nullptr;
    bt::NumberDynamics dynamics;
    std::vector<const logic::NumericAtom*> comparisons;
  };
  std::vector<Held> held_;
  std::vector<int> numbers_;
  std::vector<int> slot_of_;  // per policy number: index into held_, -1 when not held
  std::uint64_t atoms_ = 0;
  const bt::Tree* tree_ = nullptr;
};

}  // namespace pdbt::mc::detail
