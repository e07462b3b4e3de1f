// BT.CPP's wake-up signal: which nodes emit it, and the state word that keeps it pending.
#include <algorithm>

#include "pdbt/bt/tree.hpp"

namespace pdbt::bt {

// The callers of emitWakeUpSignal in BT.CPP 4.10.0's src/ (ThreadedAction and the test node
// aside: pdbt has no threaded leaves). A list rather than a switch: a kind is not an emitter
// unless BT.CPP's source says so.
bool emits_wake_up(NodeKind kind) {
  static constexpr NodeKind kEmitters[] = {
      NodeKind::SequenceWithMemory,    // sequence_with_memory_node.cpp: yields after a child
      NodeKind::AsyncSequence,         // sequence_node.cpp (asynch_)
      NodeKind::AsyncFallback,         // fallback_node.cpp (asynch_)
      NodeKind::Repeat,                // repeat_node.cpp: yields between cycles
      NodeKind::RetryUntilSuccessful,  // retry_node.cpp: yields between attempts
      NodeKind::Delay,                 // delay_node.cpp: the timer fired
      NodeKind::Timeout,               // timeout_node.cpp: the timer halted the child
      NodeKind::Sleep,                 // sleep_node.cpp: the timer fired
  };
  return std::find(std::begin(kEmitters), std::end(kEmitters), kind) != std::end(kEmitters);
}

// A decorator without children is an opaque leaf; BTCPP_format 3 loops within the tick.
int wake_up_emitter(const Tree& tree) {
  if (tree.format < 4) return -1;
  auto it = std::find_if(tree.nodes.begin(), tree.nodes.end(), [](const Node& n) {
    return emits_wake_up(n.kind) && (n.child_count > 0 || n.kind == NodeKind::Sleep);
  });
  return it == tree.nodes.end() ? -1 : static_cast<int>(it - tree.nodes.begin());
}

void set_tick_mode(Tree& tree, TickMode mode) {
  tree.tick_mode = mode;
  tree.wake_words = mode == TickMode::Once && wake_up_emitter(tree) >= 0 ? 1 : 0;
}

}  // namespace pdbt::bt
