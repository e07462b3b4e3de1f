#pragma once
// The per-tick working context of the executor (executor.cpp, controls.cpp, decorators.cpp,
// leaves.cpp). One context lives for one tick; it holds raw pointers into the state and result.
#include <cstdint>

#include "builder.hpp"
#include "pdbt/bt/executor.hpp"

namespace pdbt::bt::detail {

struct PendingVar {
  int slot;
  std::int32_t value;
};

class Context {
 public:
  Context(const Tree& t, TreeState& state, const TickInput& input, TickResult& result)
      : tree(t), w(state.words.data()), in(input), out(result) {}

  /// BT.CPP's TreeNode::executeTick: pre-conditions, tick(), post-conditions, status update.
  Status execute(int n);
  /// TreeNode::haltNode: halt() of the kind, then the _onHalted script.
  void halt_node(int n);
  /// ControlNode::haltChild / DecoratorNode::resetChild: halt if RUNNING, then IDLE.
  void reset(int n) {
    if (status(n) == Status::Running) halt_node(n);
    set_status(n, Status::Idle);
  }
  void reset_children(int n) {
    for (int c : tree.children(n)) reset(c);
  }
  void reset_children_from(int n, int first) {
    auto cs = tree.children(n);
    for (std::size_t i = static_cast<std::size_t>(first); i < cs.size(); ++i) reset(cs[i]);
  }

  Status status(int n) const { return static_cast<Status>(w[n]); }
  void set_status(int n, Status s) { w[n] = static_cast<std::int32_t>(s); }
  std::int32_t* mem(int n) { return w + tree.nodes[static_cast<std::size_t>(n)].memory; }
  std::int32_t* blackboard() { return w + tree.status_words + tree.memory_words; }
  const Node& node(int n) const { return tree.nodes[static_cast<std::size_t>(n)]; }
  int child(int n, int i) const {
    return tree.child_ids[static_cast<std::size_t>(node(n).first_child + i)];
  }
  bool yields() const { return tree.format >= 4; }  // v4 wake-up: loops yield between iterations
  std::int32_t run(int script);
  bool gate_open(int n);
  Status fail(int n, const char* message);
  bool aborted() const { return aborted_; }

  const Tree& tree;
  std::int32_t* w;
  const TickInput& in;
  TickResult& out;
  std::vector<PendingVar>* pending = nullptr;

 private:
  Status tick_kind(int n, Status prev, NodeCategory category);
  std::optional<Status> check_pre(int n, Status prev);
  void check_post(int n, Status s);
  void halt_kind(int n);
  int returns_ = 0;
  bool aborted_ = false;
};

// One function per family; each implements BT.CPP's tick() of its kinds.
Status tick_control(Context& c, int n, Status prev);
Status tick_decorator(Context& c, int n, Status prev);
Status tick_leaf(Context& c, int n, Status prev);
/// Kind-specific memory reset of halt() (children are reset by the caller).
void halt_memory(Context& c, int n);

}  // namespace pdbt::bt::detail
