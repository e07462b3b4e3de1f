#pragma once
// A compact hashed store of model states for the explicit engine. Every state is packed into
// a bit vector: word i of the state takes widths[i] bits (zig-zag encoded, so small negative
// blackboard values stay small). Widths start at 0 bits (a word that is 0 in every state costs
// nothing) and grow the first time a value does not fit, re-packing the states stored so far (this
// happens a handful of times, early), so the store never needs to know the executor's memory
// layout. States are kept in insertion order (= BFS order) with the index of their parent, which
// gives shortest counterexamples without a separate queue. Open addressing with 32-bit slots; load
// factor <= 1/2.
#include <cstdint>
#include <vector>

namespace pdbt::mc {

class StateStore {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  /// `initial_widths` (optional, one per word): bits to reserve from the start for words known
  /// to become non-zero (a node's stored status); saves re-packing the store each time such a
  /// word first changes. Values that do not fit still widen the layout.
  explicit StateStore(int words, const std::vector<int>& initial_widths = {});

  /// Inserts `state` (with its parent's index, kNone for initial states) unless present.
  /// Returns {index, inserted}.
  std::pair<std::uint32_t, bool> insert(const std::vector<std::int32_t>& state,
                                        std::uint32_t parent);
  /// Unpacks state `index` into `out`.
  void get(std::uint32_t index, std::vector<std::int32_t>& out) const;
  std::uint32_t parent(std::uint32_t index) const { return parents_[index]; }
  std::uint32_t size() const { return static_cast<std::uint32_t>(parents_.size()); }
  /// Bits one state occupies now (sum of widths), and bytes of the whole store.
  int bits_per_state() const { return total_bits_; }
  std::size_t bytes() const;
  /// How often the layout widened (for stats).
  int repacks() const { return repacks_; }

 private:
  /// Packs `state` with the current widths; false when some word does not fit (then `out`
  /// is not a valid packing).
  bool pack(const std::vector<std::int32_t>& state, std::uint64_t* out) const;
  std::uint64_t hash(const std::uint64_t* packed) const;
  bool widen_for(const std::vector<std::int32_t>& state);
  void relayout(const std::vector<int>& widths);
  void grow_table();
  std::uint32_t find_slot(const std::uint64_t* packed, std::uint64_t h) const;

  int words_;
  std::vector<int> widths_;
  std::vector<int> offsets_;  // bit offset of each word
  int total_bits_ = 0;
  int stride_ = 1;  // 64-bit words per packed state
  std::vector<std::uint64_t> arena_;
  std::vector<std::uint32_t> parents_;
  std::vector<std::uint32_t> table_;
  std::uint64_t mask_ = 0;
  int repacks_ = 0;
  mutable std::vector<std::uint64_t> scratch_;
};

}  // namespace pdbt::mc
