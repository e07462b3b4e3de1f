#pragma once
// What the properties see of a valuation. A tick formula reads atoms only through its maximal
// sub-formulas built from atoms and constants alone (`Boobytrap | Fire` in
// `!((Boobytrap | Fire) & executing(move))`); the rest of it reads the tick's result. Two
// valuations on which every such sub-formula has the same value are indistinguishable to the
// formula given the same tick result, so the model checker may keep one of them: with 16 free
// hazards read as one disjunction that is 2 classes instead of 2^16 valuations.
#include <cstdint>
#include <utility>
#include <vector>

#include "pdbt/bt/property.hpp"

namespace pdbt::mc {

class PropertyObservables {
 public:
  /// Collects the atom-only sub-formulas of `formula`; formulas must outlive this object.
  void add(const bt::Formula& formula);
  /// At most 64 sub-formulas (else callers must observe the atoms themselves).
  bool usable() const { return roots_.size() <= 64; }
  /// Bit i: the value on `facts` of the i-th sub-formula. Requires usable().
  std::uint64_t values(const std::vector<bool>& facts) const;
  std::size_t size() const { return roots_.size(); }

 private:
  std::vector<std::pair<const bt::Formula*, int>> roots_;
};

/// The roots of the maximal sub-formulas of `f` whose leaves are all atoms or constants and
/// that contain at least one atom.
std::vector<int> atom_only_roots(const bt::Formula& f);

}  // namespace pdbt::mc
