// tick() of LoopInt, LoopDouble, LoopString and LoopBool, following BT.CPP 4.10's LoopNode
// (include/behaviortree_cpp/decorators/loop_node.h): while the child is not running, each tick
// pops the next element into `value` and ticks the child; an empty queue returns `if_empty`.
// The queue is refilled only when the node is ticked from IDLE.
#include <algorithm>

#include "executor_context.hpp"
#include "loop_queue.hpp"

namespace pdbt::bt::detail {
namespace {

// Memory: [0] elements popped, [1] the child was RUNNING, [2] the handle + 1 of the blackboard
// string the queue was read from (0: not read since the node left IDLE).
constexpr int kPopped = 0, kChildRunning = 1, kQueueString = 2;

std::int32_t handle_of(const Tree& t, std::string_view text) {
  auto it = std::find(t.strings.begin(), t.strings.end(), text);
  return Tree::kStringBase + static_cast<std::int32_t>(it - t.strings.begin());
}

// Reads the blackboard queue as BT.CPP does while its child is not running: an empty entry
// throws, a string is converted the first time after IDLE, any other value throws then.
// Returns false (after the tick error) when BT.CPP throws.
bool read_blackboard_queue(Context& c, int n, const LoopQueue& q) {
  std::int32_t* m = c.mem(n);
  const ScriptValue v = c.script_blackboard().get(q.queue_slot);
  if (v.type == ScriptType::Absent || v.type == ScriptType::Empty) {
    c.fail(n, "Any::cast failed because it is empty");
    return false;
  }
  if (m[kQueueString]) return true;
  if (v.type != ScriptType::Str) {
    c.fail(n,
           "LoopNode: port 'queue' must contain either SharedQueue<T>, std::vector<T>, or a "
           "string");
    return false;
  }
  m[kQueueString] = static_cast<std::int32_t>(v.i - Tree::kStringBase) + 1;
  return true;
}

// The element at `index` of the node's queue; false (after the tick error) when a part of a
// blackboard string does not convert.
bool element(Context& c, int n, const LoopQueue& q, std::size_t index, bool& has,
             ScriptValue& out) {
  const std::int32_t* m = c.mem(n);
  if (q.queue_slot < 0) {
    has = index < q.items.size();
    if (has) out = q.items[index];
    return true;
  }
  const std::string& text = c.tree->strings[static_cast<std::size_t>(m[kQueueString] - 1)];
  const std::vector<std::string_view> parts = split_queue(text);
  // BT.CPP converts the whole string when it reads it: any bad part throws on the first pop.
  const NodeKind kind = c.node(n).kind;
  for (std::string_view part : parts) {
    ScriptValue v;
    std::string why;
    if (kind == NodeKind::LoopString) continue;
    if (!queue_number(kind, part, v, why)) {
      c.fail(n, why.c_str());
      return false;
    }
  }
  has = index < parts.size();
  if (!has) return true;
  std::string why;
  if (kind == NodeKind::LoopString) {
    out = ScriptValue::string(handle_of(*c.tree, parts[index]));
  } else {
    queue_number(kind, parts[index], out, why);
  }
  return true;
}

// Pops the next element into `value`; false (after the tick error) when BT.CPP throws.
bool pop(Context& c, int n, bool& popped) {
  std::int32_t* m = c.mem(n);
  const LoopQueue& q = c.tree->loops[static_cast<std::size_t>(c.node(n).params[0])];
  if (q.queue_slot >= 0 && !read_blackboard_queue(c, n, q)) return false;
  ScriptValue v;
  if (!element(c, n, q, static_cast<std::size_t>(m[kPopped]), popped, v)) return false;
  if (!popped) return true;
  ++m[kPopped];
  if (q.value_slot < 0) return true;
  ScriptBlackboard entries = c.script_blackboard();
  entries.put(q.value_slot, v);
  entries.touch(q.value_slot);
  return true;
}

}  // namespace

Step tick_queue_loop(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);
  const int child = c.child(n, 0);
  if (f.pc == 1) {
    const Status s = c.child_status;
    m[kChildRunning] = s == Status::Running;
    if (is_completed(s)) c.reset(child);
    return done(s == Status::Failure ? Status::Failure : Status::Running);
  }
  if (f.prev == Status::Idle) std::fill(m, m + 3, 0);
  bool popped = false;
  if (!m[kChildRunning] && !pop(c, n, popped)) return done(Status::Failure);
  if (!popped && !m[kChildRunning]) return done(static_cast<Status>(c.node(n).params[1]));
  if (f.prev == Status::Idle) c.set_status(n, Status::Running);
  return c.call(f, child, 1);
}

}  // namespace pdbt::bt::detail
