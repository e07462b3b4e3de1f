#pragma once
// The tick states that for_each_distinct_successor (distinct_successors.hpp) has already
// continued, keyed by what the rest of the tick reads and what the caller looks at. A branch
// that stops at a question with the key of an earlier branch has the same continuations. The
// one difference left is the count of node returns so far, which decides whether a
// continuation reaches Executor::kMaxReturnsPerTick: an entry keeps its count and the largest
// final count of its continuations, and a later branch is merged into it only when none of
// its continuations can reach the limit from the later branch's count.
//
// Entries are opened in depth-first order at each question and closed, innermost first, when
// the branch that opened them ended (close_to); only closed entries take merges (an open one is
// an ancestor of the branch asking). Keys are compared in full, not by hash alone.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pdbt::bt::detail {

class BranchTable {
 public:
  /// `max_words`: key words kept at most (beyond, new keys are not recorded: merging is an
  /// optimisation, never needed).
  explicit BranchTable(std::size_t max_words) : max_words_(max_words) {}

  /// True when a branch at `key` with `returns` node returns so far is merged into a closed
  /// entry (its continuations' final counts are then accounted as ended()). Else the key is
  /// opened (when new) and the branch continues.
  bool merge_or_open(const std::vector<std::int32_t>& key, int returns);
  /// A continuation of the open entries ended with `returns` node returns; `aborted`: it hit
  /// the limit.
  void ended(int returns, bool aborted);
  std::size_t open() const { return open_.size(); }
  /// Closes the entries opened after open() was `count`.
  void close_to(std::size_t count);

 private:
  struct Entry {
    std::uint64_t hash;
    std::size_t offset, size;  // the key in arena_
    int returns;               // at the question
    int final_returns = -1;    // the largest of its continuations, once closed
    bool aborted = false;      // a continuation hit the limit
    bool closed = false;
  };
  struct Open {
    std::size_t entry;
    int final_returns;
    bool aborted;
  };
  bool equal(const Entry& e, const std::vector<std::int32_t>& key) const;
  void grow();

  std::size_t max_words_;
  std::vector<Entry> entries_;
  std::vector<std::size_t> table_;  // open addressing: entry + 1, 0 free
  std::vector<std::int32_t> arena_;
  std::vector<Open> open_;
};

}  // namespace pdbt::bt::detail
