#pragma once
// The undo trail of the tick machine (executor_context.hpp): for_each_successor
// (successors.cpp) explores the answers of an oracle question one after the other on one
// machine, and between two answers puts back what the first one wrote, instead of copying the
// whole tick state for each answer.
//
// The machine reports every write before it happens, by region: a node's stored status (one
// word), a node's memory block, the blackboard with the wake-up word (the part of the state
// after the node memory), and a node's last return in the TickResult. A region is saved once
// per checkpoint epoch (a timestamp per region), with the values it had when it was first
// written after the newest checkpoint; undoing applies the saved values newest first, so each
// word gets back the value it had at the checkpoint. The TickResult's lists that only grow
// (events, choices, ...) and its few small fields are put back by the caller.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pdbt/bt/status.hpp"

namespace pdbt::bt::detail {

class UndoTrail {
 public:
  /// Where a checkpoint begins in the trail.
  struct Mark {
    std::size_t words = 0;
    std::size_t returns = 0;
  };

  /// Forgets every entry and checkpoint; `regions` region numbers are used from now on.
  void reset(std::size_t regions) {
    stamp_.assign(regions, 0);
    epoch_ = 1;
    open_ = 0;
    words_.clear();
    returns_.clear();
  }

  /// Before words [first, first + count) of `w`, region `region`, are written. Nothing is kept
  /// while no checkpoint is open (nothing will be undone).
  void save(std::size_t region, const std::int32_t* w, std::size_t first, std::size_t count) {
    if (open_ == 0 || stamp_[region] == epoch_) return;
    stamp_[region] = epoch_;
    for (std::size_t i = first; i < first + count; ++i) words_.push_back({i, w[i]});
  }
  /// Before node `node`'s last return, now `old`, is overwritten. Unstamped: returns are
  /// rewritten only when a node returns again.
  void save_return(int node, Status old) {
    if (open_ > 0) returns_.push_back({node, old});
  }

  /// Opens a checkpoint at the machine's present state.
  Mark open() {
    ++open_;
    ++epoch_;
    return {words_.size(), returns_.size()};
  }
  /// Puts `w` and `returned` back as they were when `mark` was opened; the checkpoint stays
  /// open.
  void undo_to(const Mark& mark, std::int32_t* w, std::vector<Status>& returned) {
    for (std::size_t e = words_.size(); e > mark.words; --e)
      w[words_[e - 1].index] = words_[e - 1].old;
    for (std::size_t e = returns_.size(); e > mark.returns; --e)
      returned[static_cast<std::size_t>(returns_[e - 1].node)] = returns_[e - 1].old;
    words_.resize(mark.words);
    returns_.resize(mark.returns);
    ++epoch_;  // the stamps of the undone entries no longer count
  }
  /// Closes the newest checkpoint without undoing: its entries stay for the enclosing ones.
  void close() {
    if (--open_ > 0) return;
    words_.clear();
    returns_.clear();
  }

 private:
  struct Word {
    std::size_t index;
    std::int32_t old;
  };
  struct Return {
    int node;
    Status old;
  };
  std::vector<std::uint32_t> stamp_;  // per region: the epoch it was last saved in
  std::uint32_t epoch_ = 1;
  int open_ = 0;
  std::vector<Word> words_;
  std::vector<Return> returns_;
};

}  // namespace pdbt::bt::detail
