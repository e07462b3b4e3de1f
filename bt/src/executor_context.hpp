#pragma once
// The tick machine of the executor (executor.cpp, controls.cpp, decorators.cpp, leaves.cpp,
// successors.cpp): BT.CPP's recursive executeTick written with an explicit stack of frames, so
// that a tick can stop at an oracle question and be resumed with the answer. With an undo trail
// (undo_trail.hpp) its writes after a question can be undone; for_each_successor explores the
// answers that way instead of replaying the tick's prefix once per answer sequence.
//
// Each kind's tick() is a function (Context&, Frame&) -> Step. It returns Done with its status,
// or Call a child (the frame's pc says where to resume; the child's status is then in
// Context::child_status), or Ask the oracle (the answer is then in Context::answer_*). Halting
// never asks the oracle and stays recursive.
#include <cstdint>
#include <vector>

#include "builder.hpp"
#include "pdbt/bt/executor.hpp"
#include "undo_trail.hpp"

namespace pdbt::bt::detail {

struct PendingVar {
  int slot;
  std::int32_t value;
};

/// One node being ticked. `pc` 0 is the start of its tick(); resume points are kind-specific.
struct Frame {
  int node;
  std::uint8_t pc = kEnter;
  Status prev = Status::Idle;    // the node's stored status when the tick reached it
  Status before = Status::Idle;  // the stored status of the child being called
  bool flag = false;             // kind-specific (ReactiveSequence: all children skipped)
  std::int32_t i = 0;            // kind-specific loop index
  std::int32_t skipped = 0;      // kind-specific count of skipped children

  static constexpr std::uint8_t kEnter = 255;  // before the pre-conditions
};

struct Step {
  enum class Kind : std::uint8_t { Done, Call, Ask };
  Kind kind;
  Status status;  // Done: the node's return
  int child;      // Call: the child to tick
};
inline Step done(Status s) {
  return {Step::Kind::Done, s, -1};
}

/// A pending oracle question.
struct Question {
  int node = -1;
  bool gate = false;
  StatusMask allowed = 0;  // leaf questions
};

class Context {
 public:
  /// `frames`: the machine's stack (kept outside so that a caller can reuse its buffer).
  Context(const Tree& t, TreeState& state, const TickInput& input, TickResult& result,
          std::vector<Frame>& frames)
      : tree(&t), w(state.words.data()), in(&input), out(&result), stack_(&frames) {}

  /// Points the machine at (a copy of) its state, result, pending effects and stack.
  void rebind(TreeState& state, TickResult& result, std::vector<PendingVar>* pending_vars,
              std::vector<Frame>& frames) {
    w = state.words.data();
    out = &result;
    pending = pending_vars;
    stack_ = &frames;
  }

  // --- The machine.
  /// Starts a tick of `root`; `asks`: questions stop the machine (else leaves that need the
  /// oracle fail and gates are open, as without an oracle).
  void start(int root, bool asks);
  /// Runs until the tick ends or a question is pending. In tick mode once the tick ends only
  /// when the root's executeTick did not return RUNNING with the wake-up signal pending.
  void advance();
  bool asking() const { return asking_; }
  const Question& question() const { return question_; }
  /// Answers the pending question (advance() continues the tick).
  void answer_leaf(Status s) {
    answer_status = s;
    asking_ = false;
  }
  void answer_gate(bool open) {
    answer_open = open;
    asking_ = false;
  }
  /// The root's return, once the tick ended.
  Status root_status() const { return child_status; }
  /// Node returns so far this tick (checked against Executor::kMaxReturnsPerTick).
  int returns() const { return returns_; }
  /// Whether some node returned more than once so far this tick (a retry, a re-ticked
  /// subtree): where different answer sequences commonly reach the same state of a tick.
  bool repeated_returns() const { return out->events.size() > first_returns_; }
  /// Appends every scalar of the machine that its continuation reads, except returns(), so
  /// that two machines with equal words (and equal state, result and stack) tick alike up to
  /// the returns limit.
  void append_scalars(std::vector<std::int32_t>& words) const {
    words.insert(words.end(),
                 {inner_ticks_, nested_, question_.node, question_.gate, question_.allowed, asking_,
                  asks_, aborted_, static_cast<std::int32_t>(child_status),
                  static_cast<std::int32_t>(answer_status), answer_open});
  }

  // --- Used by the kinds' tick() functions.
  Step call(Frame& f, int child, std::uint8_t resume) {
    f.pc = resume;
    return {Step::Kind::Call, Status::Idle, child};
  }
  Step ask_leaf(Frame& f, StatusMask allowed, std::uint8_t resume);
  Step ask_gate(Frame& f, std::uint8_t resume);
  bool can_ask() const { return asks_; }

  /// TreeNode::haltNode: halt() of the kind, then the _onHalted script.
  void halt_node(int n);
  /// Ticks node `n` to its return from inside a halt (TryCatch's catch_on_halt), asking the
  /// input's oracle directly: a halt runs within a kind's tick() and cannot stop at a question.
  Status tick_while_halting(int n);
  /// ControlNode::haltChild / DecoratorNode::resetChild: halt if RUNNING, then IDLE.
  void reset(int n) {
    if (status(n) == Status::Running) halt_node(n);
    set_status(n, Status::Idle);
  }
  void reset_children(int n) {
    for (int c : tree->children(n)) reset(c);
  }
  void reset_children_from(int n, int first) {
    auto cs = tree->children(n);
    for (std::size_t i = static_cast<std::size_t>(first); i < cs.size(); ++i) reset(cs[i]);
  }

  Status status(int n) const { return static_cast<Status>(w[n]); }
  void set_status(int n, Status s) {
    if (trail) trail->save(static_cast<std::size_t>(n), w, static_cast<std::size_t>(n), 1);
    w[n] = static_cast<std::int32_t>(s);
  }
  /// Node n's memory block, which the caller may write (saved in the trail first).
  std::int32_t* mem(int n) {
    const std::size_t i = static_cast<std::size_t>(n);
    const int at = tree->nodes[i].memory;
    if (trail) {
      const int end = i + 1 < tree->nodes.size() ? tree->nodes[i + 1].memory
                                                 : tree->status_words + tree->memory_words;
      trail->save(tree->nodes.size() + i, w, static_cast<std::size_t>(at),
                  static_cast<std::size_t>(end - at));
    }
    return w + at;
  }
  /// The blackboard, type and sequence words and the wake-up word, which the caller may write
  /// (saved in the trail first).
  std::int32_t* blackboard() {
    const std::size_t at = static_cast<std::size_t>(tree->status_words + tree->memory_words);
    if (trail) trail->save(2 * tree->nodes.size(), w, at, tree->state_words() - at);
    return w + at;
  }
  /// The number of regions the trail keeps stamps for (undo_trail.hpp).
  static std::size_t trail_regions(const Tree& t) { return 2 * t.nodes.size() + 1; }
  const Node& node(int n) const { return tree->nodes[static_cast<std::size_t>(n)]; }
  int child(int n, int i) const {
    return tree->child_ids[static_cast<std::size_t>(node(n).first_child + i)];
  }
  bool yields() const { return tree->format >= 4; }  // v4 wake-up: loops yield between iterations
  /// TreeNode::emitWakeUpSignal: the signal stays pending until tickOnce looks at it (kept
  /// in the state only in tick mode once, the only mode that reads it).
  void wake_up() {
    if (!tree->wake_words) return;
    blackboard();  // saves the word in the trail before it is written
    w[tree->state_words() - 1] = 1;
  }
  /// An inner executeTick of tickOnce: no time passed since the first, timers do not advance.
  bool reticking() const { return inner_ticks_ > 0; }
  /// Runs a condition script (ScriptCondition, Precondition, _skipIf, ...): 1 when its value
  /// is true (BT.CPP's cast<bool>). A script that throws is a tick error of its node: 0.
  std::int32_t run(int script);
  /// Runs a script for its effects (Script, _onSuccess, ...); a throw is a tick error.
  void exec(int script);
  /// SetBlackboard's tick() on node n.
  Status set_blackboard(int n);
  Status fail(int n, const char* message);
  bool aborted() const { return aborted_; }
  /// The typed blackboard of this state, as scripts see it.
  ScriptBlackboard script_blackboard();

  const Tree* tree;
  std::int32_t* w;
  const TickInput* in;
  TickResult* out;
  std::vector<PendingVar>* pending = nullptr;
  UndoTrail* trail = nullptr;  // set while for_each_successor may undo this machine's writes
  Status child_status = Status::Idle;  // the return of the child that was called last
  Status answer_status = Status::Idle;
  bool answer_open = false;

 private:
  Step tick_kind(Frame& f);
  void run_frames();  // the frames of one executeTick of the root, until done or a question
  void enter(Frame& f);
  void finish(Status s);
  std::optional<Status> check_pre(int n, Status prev);
  void check_post(int n, Status s);
  ScriptOutcome evaluate(int script);  // a throw becomes the tick's error
  void script_error(int script, const std::string& reason);
  bool tick_again();  // Tree::tickRoot's inner loop: consumes the signal, restarts the root
  std::vector<Frame>* stack_;
  int inner_ticks_ = 0;
  bool nested_ = false;  // inside tick_while_halting: its stack is not the root's
  Question question_;
  bool asking_ = false;
  bool asks_ = false;
  int returns_ = 0;
  std::size_t first_returns_ = 0;  // nodes that returned this tick
  bool aborted_ = false;
};

/// Resets `out` for a tick (Executor::tick and for_each_successor).
void begin_tick(const Tree& t, int action_count, const TickInput& input, TickResult& out);
/// After the machine finished: the root's status and the mission variables' effects.
void end_tick(Context& c);

// One function per family; each implements BT.CPP's tick() of its kinds.
Step tick_control(Context& c, Frame& f);
Step tick_decorator(Context& c, Frame& f);
Step tick_leaf(Context& c, Frame& f);
/// LoopInt, LoopDouble, LoopString, LoopBool (loop_queue.cpp).
Step tick_queue_loop(Context& c, Frame& f);
/// getInput<int> / getInput<bool> of a port that names blackboard slot `slot`, as BT.CPP converts
/// the entry's value (port_values.cpp); false when the entry is missing or does not convert.
bool blackboard_int(Context& c, int slot, std::int32_t& out);
bool blackboard_bool(Context& c, int slot, bool& out);
/// SkipUnlessUpdated and WaitValueUpdate (entry_updated.cpp): `if_not_updated` is their return
/// when the entry was not written since the node last looked.
Step tick_entry_updated(Context& c, Frame& f, Status if_not_updated);
/// WasEntryUpdated's test, which also records the sequence number it saw.
bool entry_was_updated(Context& c, int n);
/// Kind-specific memory reset of halt() (children are reset by the caller).
void halt_memory(Context& c, int n);
/// TryCatch::halt with catch_on_halt: halts the try children and ticks the catch child once
/// (halting it if it is RUNNING), when the node was in its try children. No-op otherwise.
void catch_while_halting(Context& c, int n);

}  // namespace pdbt::bt::detail
