// for_each_successor: depth-first enumeration of the oracle's answer sequences of one tick.
// The tick machine stops at each question, where a checkpoint is taken; every answer but the
// last continues the machine and is then undone back to the checkpoint (undo_trail.hpp), the
// last continues without undoing. The prefix of a tick is thus run once, not once per answer
// sequence (a tick that can stop at any of k leaves costs O(k), not O(k^2)), and an answer
// costs what it writes, not a copy of the whole tick state.
#include <algorithm>
#include <cstring>
#include <deque>
#include <utility>

#include "branch_table.hpp"
#include "executor_context.hpp"
#include "pdbt/bt/distinct_successors.hpp"

namespace pdbt::bt {
namespace {

Status nth_outcome(StatusMask allowed, int index) {
  for (Status s : {Status::Running, Status::Success, Status::Failure}) {
    if (contains(allowed, s) && index-- == 0) return s;
  }
  return Status::Failure;
}

int outcome_count(StatusMask allowed) {
  int count = 0;
  for (Status s : {Status::Running, Status::Success, Status::Failure})
    count += contains(allowed, s);
  return count;
}

/// What a checkpoint keeps besides the trail: the machine's scalars and stack, and the sizes
/// and small fields of what the tick has produced so far.
struct Checkpoint {
  detail::Context machine;
  detail::UndoTrail::Mark mark;
  std::vector<detail::Frame> frames;
  std::vector<std::uint8_t> executing;
  logic::Valuation next_facts;
  std::size_t events = 0, root_ticks = 0, halted = 0, gated = 0, executed = 0, pending = 0,
              choices = 0;
  Status root = Status::Idle;
  bool had_error = false;

  explicit Checkpoint(const detail::Context& c) : machine(c) {}
};

/// A tick in progress with everything it writes, checkpointed at questions.
struct Branch {
  TreeState state;
  TickResult result;
  std::vector<detail::PendingVar> pending;
  std::vector<OracleChoice> choices;
  std::vector<detail::Frame> frames;
  detail::UndoTrail trail;
  detail::Context machine;

  Branch(const Tree& tree, const TickInput& input) : machine(tree, state, input, result, frames) {
    trail.reset(detail::Context::trail_regions(tree));
  }

  void save(Checkpoint& at) {
    at.mark = trail.open();
    at.machine = machine;
    at.frames.assign(frames.begin(), frames.end());
    at.executing.assign(result.executing.begin(), result.executing.end());
    at.next_facts = result.next_facts;
    at.events = result.events.size();
    at.root_ticks = result.root_ticks.size();
    at.halted = result.halted.size();
    at.gated = result.gated.size();
    at.executed = result.executed.size();
    at.pending = pending.size();
    at.choices = choices.size();
    at.root = result.root;
    at.had_error = !result.error.empty();
  }
  /// Back to the state `at` was saved in (a tick error, once set, is never overwritten).
  void restore(const Checkpoint& at) {
    trail.undo_to(at.mark, state.words.data(), result.returned);
    machine = at.machine;
    frames.assign(at.frames.begin(), at.frames.end());
    std::copy(at.executing.begin(), at.executing.end(), result.executing.begin());
    result.next_facts = at.next_facts;
    result.events.resize(at.events);
    result.root_ticks.resize(at.root_ticks);
    result.halted.resize(at.halted);
    result.gated.resize(at.gated);
    result.executed.resize(at.executed);
    pending.resize(at.pending);
    choices.resize(at.choices);
    result.root = at.root;
    if (!at.had_error) {
      result.error.clear();
      result.error_node = -1;
    }
  }

  /// Everything the rest of the tick reads, and of what it returns the tree words, the root,
  /// whether the `watched` nodes returned, the last returns of the `observed` nodes, the
  /// executed actions and the effects (branch_table.hpp), as words. Not the answers, events,
  /// halted / gated / executed lists, the root's inner returns so far, the other nodes' returns
  /// or the count of returns.
  void key(const DistinctBy& by, std::vector<std::int32_t>& out) const {
    out.clear();
    append(out, state.words.data(), state.words.size() * sizeof(std::int32_t));
    out.push_back(static_cast<std::int32_t>(result.root));
    append_bits(out, by.watched.size(), [&](std::size_t i) {
      return result.returned[static_cast<std::size_t>(by.watched[i])] != Status::Idle;
    });
    for (int n : by.observed)
      out.push_back(static_cast<std::int32_t>(result.returned[static_cast<std::size_t>(n)]));
    append(out, result.executing.data(), result.executing.size());
    append_bits(out, result.next_facts.size(), [&](std::size_t a) { return result.next_facts[a]; });
    append(out, result.error.data(), result.error.size());
    out.push_back(result.error_node);
    for (const detail::PendingVar& p : pending) out.insert(out.end(), {p.slot, p.value});
    out.push_back(static_cast<std::int32_t>(pending.size()));
    for (const detail::Frame& f : frames) {
      out.insert(out.end(), {f.node, f.pc, static_cast<std::int32_t>(f.prev),
                             static_cast<std::int32_t>(f.before), f.flag, f.i, f.skipped});
    }
    out.push_back(static_cast<std::int32_t>(frames.size()));
    machine.append_scalars(out);
  }

  int options() const {
    const detail::Question& q = machine.question();
    return q.gate ? 2 : outcome_count(q.allowed);
  }

  void answer(int option) {
    const detail::Question& q = machine.question();
    OracleChoice choice{q.node, q.gate, Status::Idle, false};
    if (q.gate) {
      choice.open = option == 1;
      machine.answer_gate(choice.open);
    } else {
      choice.outcome = nth_outcome(q.allowed, option);
      machine.answer_leaf(choice.outcome);
    }
    choices.push_back(choice);
    machine.advance();
  }

 private:
  // `count` bits, 32 to a word.
  template <typename Bit>
  static void append_bits(std::vector<std::int32_t>& out, std::size_t count, Bit bit) {
    std::uint32_t word = 0;
    for (std::size_t i = 0; i < count; ++i) {
      word |= static_cast<std::uint32_t>(bit(i)) << (i & 31);
      if ((i & 31) == 31 || i + 1 == count)
        out.push_back(static_cast<std::int32_t>(std::exchange(word, 0)));
    }
  }
  // `bytes` bytes as words (the last one zero-padded), preceded by their count.
  static void append(std::vector<std::int32_t>& out, const void* data, std::size_t bytes) {
    out.push_back(static_cast<std::int32_t>(bytes));
    const std::size_t at = out.size();
    out.resize(at + (bytes + 3) / 4, 0);
    if (bytes) std::memcpy(out.data() + at, data, bytes);
  }
};

using Visit =
    std::function<bool(const TreeState&, const TickResult&, const std::vector<OracleChoice>&)>;

class Enumeration {
 public:
  /// `merged`: a table of continued branches (branch_table.hpp), or nullptr to visit every
  /// answer sequence.
  Enumeration(const Tree& tree, const TickInput& input, const Visit& visit,
              detail::BranchTable* merged, const DistinctBy* by)
      : branch_(tree, input), visit_(visit), merged_(merged), by_(by) {
    branch_.machine.trail = &branch_.trail;
  }

  Branch& branch() { return branch_; }

  /// Explores every answer sequence from the branch's present state, `depth` questions into
  /// the tick; false when `visit` asked to stop. Leaves the branch at the end of the last
  /// sequence (its caller undoes it when it has answers left).
  bool explore(std::size_t depth) {
    Branch& b = branch_;
    const std::size_t opened = merged_ ? merged_->open() : 0;
    while (b.machine.asking()) {
      if (merged_ && b.machine.repeated_returns()) {
        b.key(*by_, key_);
        if (merged_->merge_or_open(key_, b.machine.returns())) {
          merged_->close_to(opened);
          return true;
        }
      }
      const int options = b.options();
      if (options > 1) {
        Checkpoint& at = checkpoint(depth);
        b.save(at);
        for (int option = 0; option + 1 < options; ++option) {
          b.answer(option);
          if (!explore(depth + 1)) return false;
          b.restore(at);
        }
        b.trail.close();
      }
      b.answer(options - 1);
    }
    detail::end_tick(b.machine);
    ++count_;
    if (merged_) {
      merged_->ended(b.machine.returns(), b.machine.aborted());
      merged_->close_to(opened);
    }
    return visit_(b.state, b.result, b.choices);
  }

  std::size_t count() const { return count_; }

 private:
  Checkpoint& checkpoint(std::size_t depth) {
    while (checkpoints_.size() <= depth) checkpoints_.emplace_back(branch_.machine);
    return checkpoints_[depth];  // a deque: earlier checkpoints do not move
  }

  Branch branch_;
  const Visit& visit_;
  detail::BranchTable* merged_;
  const DistinctBy* by_;
  std::vector<std::int32_t> key_;
  std::deque<Checkpoint> checkpoints_;
  std::size_t count_ = 0;
};

// Answers from a recorded sequence, then the first option of each new question; next() moves
// to the following sequence in depth-first order.
class ReplayOracle : public Oracle {
 public:
  Status leaf_outcome(int node, StatusMask allowed) override {
    const int option = take(outcome_count(allowed));
    const Status s = nth_outcome(allowed, option);
    choices.push_back({node, false, s, false});
    return s;
  }
  bool gate_open(int node) override {
    const bool open = take(2) == 1;
    choices.push_back({node, true, Status::Idle, open});
    return open;
  }
  void restart() {
    position_ = 0;
    choices.clear();
  }
  /// False when every sequence was replayed.
  bool next() {
    answers_.resize(position_);
    options_.resize(position_);
    while (!answers_.empty() && answers_.back() + 1 == options_.back()) {
      answers_.pop_back();
      options_.pop_back();
    }
    if (answers_.empty()) return false;
    ++answers_.back();
    return true;
  }
  std::vector<OracleChoice> choices;

 private:
  int take(int options) {
    if (position_ == answers_.size()) {
      answers_.push_back(0);
      options_.push_back(options);
    }
    return answers_[position_++];
  }
  std::vector<int> answers_;
  std::vector<int> options_;
  std::size_t position_ = 0;
};

bool asks_while_halting(const Tree& tree) {
  return std::any_of(tree.nodes.begin(), tree.nodes.end(), [](const Node& n) {
    return n.kind == NodeKind::TryCatch && n.params[0] != 0;
  });
}

std::size_t replay_successors(const Executor& executor, const TreeState& state,
                              const TickInput& base, const Visit& visit) {
  ReplayOracle oracle;
  TickInput input = base;
  input.oracle = &oracle;
  TickResult result;
  std::size_t count = 0;
  do {
    oracle.restart();
    TreeState next = state;
    executor.tick(next, input, result);
    ++count;
    if (!visit(next, result, oracle.choices)) break;
  } while (oracle.next());
  return count;
}

std::size_t enumerate(const Executor& executor, const TreeState& state,
                      const logic::Valuation* facts,
                      const std::vector<logic::ActionStatus>* statuses, const Visit& visit,
                      detail::BranchTable* merged, const DistinctBy* by) {
  const Tree& tree = executor.tree();
  TickInput input{facts, statuses, nullptr};
  if (asks_while_halting(tree)) return replay_successors(executor, state, input, visit);
  Enumeration enumeration(tree, input, visit, merged, by);
  Branch& root = enumeration.branch();
  root.state = state;
  detail::begin_tick(tree, executor.action_count(), input, root.result);
  if (tree.nodes.empty()) {
    visit(root.state, root.result, root.choices);
    return 1;
  }
  root.machine.rebind(root.state, root.result, &root.pending, root.frames);
  root.machine.start(0, true);
  root.machine.advance();
  enumeration.explore(0);
  return enumeration.count();
}

}  // namespace

std::size_t for_each_successor(const Executor& executor, const TreeState& state,
                               const logic::Valuation* facts,
                               const std::vector<logic::ActionStatus>* statuses,
                               const Visit& visit) {
  return enumerate(executor, state, facts, statuses, visit, nullptr, nullptr);
}

std::size_t for_each_distinct_successor(const Executor& executor, const TreeState& state,
                                        const logic::Valuation* facts,
                                        const std::vector<logic::ActionStatus>* statuses,
                                        const DistinctBy& by, const Visit& visit) {
  // 2^25 key words (128 MB) at most: a tick with more distinct question states than that
  // continues the rest without merging.
  detail::BranchTable merged(std::size_t{1} << 25);
  return enumerate(executor, state, facts, statuses, visit, &merged, &by);
}

}  // namespace pdbt::bt
