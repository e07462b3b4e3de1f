// tick() of the control nodes, following BT.CPP v4 (src/controls/*.cpp) and Nav2
// (nav2_behavior_tree/plugins/control/*.cpp) line by line; docs/bt-semantics.md has the tables.
#include <algorithm>

#include "executor_context.hpp"
#include "pdbt/bt/parallel_threshold.hpp"

namespace pdbt::bt::detail {
namespace {

int count(const Context& c, int n) {
  return c.node(n).child_count;
}

// SequenceNode (asynch_ = false), SequenceWithMemory and FallbackNode: they tick children
// in order from the current one; `proceed` (SUCCESS for sequences, FAILURE for the fallback)
// moves to the next child, the other completed status ends the node.
Status ordered(Context& c, int n, Status prev, Status proceed, bool memory) {
  std::int32_t* m = c.mem(n);  // [0] current child, [1] skipped children
  const int size = c.node(n).child_count;
  const Status stop = proceed == Status::Success ? Status::Failure : Status::Success;
  if (!is_active(prev)) m[1] = 0;
  c.set_status(n, Status::Running);
  while (m[0] < size) {
    int child = c.child(n, m[0]);
    Status before = c.status(child);
    Status s = c.execute(child);
    if (s == Status::Running) return Status::Running;
    if (s == stop) {
      if (memory) {
        c.reset_children_from(n, m[0]);  // keeps the index: resume at the failed child
      } else {
        c.reset_children(n);
        m[0] = 0;
      }
      return stop;
    }
    if (s == Status::Idle) return c.fail(child, "a child returned IDLE");
    ++m[0];
    if (s == Status::Skipped) {
      ++m[1];
    } else if (memory && c.yields() && before == Status::Idle && m[0] < size) {
      // v4 SequenceWithMemory yields after a child that completed within this tick.
      return Status::Running;
    }
    if (c.aborted()) return Status::Failure;
  }
  const bool all_skipped = m[1] == size;
  if (m[0] == size) {
    c.reset_children(n);
    m[0] = 0;
    m[1] = 0;
  }
  return all_skipped ? Status::Skipped : proceed;
}

// ReactiveSequence (sequence = true) and ReactiveFallback.
Status reactive(Context& c, int n, bool sequence) {
  const int size = count(c, n);
  const Status stop = sequence ? Status::Failure : Status::Success;
  bool all_skipped = true;
  c.set_status(n, Status::Running);
  for (int i = 0; i < size; ++i) {
    int child = c.child(n, i);
    Status s = c.execute(child);
    all_skipped = all_skipped && s == Status::Skipped;
    if (s == Status::Running) {
      for (int j = 0; j < size; ++j) {
        if (j != i) c.reset(c.child(n, j));
      }
      return Status::Running;
    }
    if (s == stop) {
      c.reset_children(n);
      return stop;
    }
    if (s == Status::Skipped) c.reset(child);
    if (s == Status::Idle) return c.fail(child, "a child returned IDLE");
  }
  c.reset_children(n);
  return all_skipped ? Status::Skipped : (sequence ? Status::Success : Status::Failure);
}

Status parallel(Context& c, int n) {
  const Node& nd = c.node(n);
  std::int32_t* m = c.mem(n);  // [0] successes, [1] failures, [2..] completed flags
  const int size = nd.child_count;
  const int need = parallel_threshold(nd.params[0], size);
  const int max_fail = parallel_threshold(nd.params[1], size);
  if (size < need)
    return c.fail(n, "Parallel: fewer children than success_count, can never succeed");
  if (size < max_fail)
    return c.fail(n, "Parallel: fewer children than failure_count, can never fail");
  c.set_status(n, Status::Running);
  int skipped = 0;
  auto clear = [&] { std::fill(m, m + 2 + size, 0); };
  for (int i = 0; i < size; ++i) {
    if (!m[2 + i]) {
      int child = c.child(n, i);
      switch (c.execute(child)) {
        case Status::Skipped:
          ++skipped;
          break;
        case Status::Success:
          m[2 + i] = 1;
          ++m[0];
          break;
        case Status::Failure:
          m[2 + i] = 1;
          ++m[1];
          break;
        case Status::Running:
          break;
        case Status::Idle:
          return c.fail(child, "a child returned IDLE");
      }
    }
    if (m[0] >= need || (nd.params[0] < 0 && m[0] + skipped >= need)) {
      clear();
      c.reset_children(n);
      return Status::Success;
    }
    if (size - m[1] < need || m[1] == max_fail) {
      clear();
      c.reset_children(n);
      return Status::Failure;
    }
  }
  return skipped == size ? Status::Skipped : Status::Running;
}

Status parallel_all(Context& c, int n) {
  const Node& nd = c.node(n);
  std::int32_t* m = c.mem(n);  // [0] failures, [1..] completed flags
  const int size = nd.child_count;
  const int max_fail = parallel_threshold(nd.params[0], size);
  if (size < max_fail)
    return c.fail(n, "ParallelAll: fewer children than max_failures, can never fail");
  c.set_status(n, Status::Running);
  int skipped = 0;
  for (int i = 0; i < size; ++i) {
    if (m[1 + i]) continue;
    int child = c.child(n, i);
    switch (c.execute(child)) {
      case Status::Success:
        m[1 + i] = 1;
        break;
      case Status::Failure:
        m[1 + i] = 1;
        ++m[0];
        break;
      case Status::Running:
        break;
      case Status::Skipped:
        ++skipped;
        break;
      case Status::Idle:
        return c.fail(child, "a child returned IDLE");
    }
  }
  if (skipped == size) return Status::Skipped;
  int completed =
      static_cast<int>(std::count_if(m + 1, m + 1 + size, [](std::int32_t v) { return v != 0; }));
  if (skipped + completed >= size) {
    c.reset_children(n);
    std::fill(m + 1, m + 1 + size, 0);
    Status s = m[0] >= max_fail ? Status::Failure : Status::Success;
    m[0] = 0;
    return s;
  }
  return Status::Running;
}

Status if_then_else(Context& c, int n) {
  std::int32_t* m = c.mem(n);  // [0] branch: 0 condition, 1 then, 2 else
  const int size = count(c, n);
  c.set_status(n, Status::Running);
  if (m[0] == 0) {
    Status cond = c.execute(c.child(n, 0));
    if (cond == Status::Running) return Status::Running;
    if (cond == Status::Success) {
      m[0] = 1;
    } else if (cond == Status::Failure) {
      if (size != 3) return Status::Failure;
      m[0] = 2;
    }
  }
  if (m[0] > 0) {
    Status s = c.execute(c.child(n, m[0]));
    if (s == Status::Running) return Status::Running;
    c.reset_children(n);
    m[0] = 0;
    return s;
  }
  return c.fail(n, "IfThenElse: the condition was skipped (BT.CPP throws)");
}

Status while_do_else(Context& c, int n) {
  const int size = count(c, n);
  c.set_status(n, Status::Running);
  Status cond = c.execute(c.child(n, 0));
  if (cond == Status::Running) return Status::Running;
  Status s = Status::Idle;
  if (cond == Status::Success) {
    if (size == 3) c.reset(c.child(n, 2));
    s = c.execute(c.child(n, 1));
  } else if (cond == Status::Failure) {
    if (size == 3) {
      c.reset(c.child(n, 1));
      s = c.execute(c.child(n, 2));
    } else {
      s = Status::Failure;
    }
  }
  if (s == Status::Running) return Status::Running;
  c.reset_children(n);
  return s;  // IDLE when the condition was skipped: BT.CPP's parent throws
}

Status pipeline_sequence(Context& c, int n) {
  std::int32_t* m = c.mem(n);  // [0] last child ticked
  const int size = count(c, n);
  c.set_status(n, Status::Running);
  for (int i = 0; i < size; ++i) {
    int child = c.child(n, i);
    Status s = c.execute(child);
    if (s == Status::Failure) {
      c.reset_children(n);
      m[0] = 0;
      return Status::Failure;
    }
    if (s == Status::Running && i >= m[0]) {
      m[0] = i;
      return Status::Running;
    }
    if (s == Status::Idle) return c.fail(child, "a child returned IDLE");
  }
  c.reset_children(n);
  m[0] = 0;
  return Status::Success;
}

Status recovery(Context& c, int n) {
  std::int32_t* m = c.mem(n);  // [0] current child, [1] retries done
  const int retries = c.node(n).params[0];
  c.set_status(n, Status::Running);
  Status s = c.execute(c.child(n, m[0]));
  auto finish = [&](Status result) {
    c.reset_children(n);
    m[0] = 0;
    m[1] = 0;
    return result;
  };
  if (m[0] == 0) {
    switch (s) {
      case Status::Skipped:
        return finish(Status::Skipped);
      case Status::Success:
        return finish(Status::Success);
      case Status::Running:
        return Status::Running;
      case Status::Failure:
        if (m[1] < retries) {
          c.reset(c.child(n, 0));
          m[0] = 1;
          return Status::Running;
        }
        return finish(Status::Failure);
      case Status::Idle:
        break;
    }
  } else {
    switch (s) {
      case Status::Skipped:
        m[0] = 0;
        c.reset(c.child(n, 1));
        return Status::Failure;
      case Status::Running:
        return Status::Running;
      case Status::Success:
        c.reset(c.child(n, 1));
        ++m[1];
        m[0] = 0;
        return Status::Running;
      case Status::Failure:
        return finish(Status::Failure);
      case Status::Idle:
        break;
    }
  }
  return c.fail(n, "a child returned IDLE");
}

Status round_robin(Context& c, int n) {
  std::int32_t* m = c.mem(n);  // [0] current child, [1] failed children in a row
  const int size = count(c, n);
  c.set_status(n, Status::Running);
  int skipped = 0;
  while (m[1] + skipped < size) {
    int child = c.child(n, m[0]);
    Status s = c.execute(child);
    if (s != Status::Running && ++m[0] == size) m[0] = 0;
    switch (s) {
      case Status::Success:
        m[1] = 0;
        c.reset_children(n);
        return Status::Success;
      case Status::Failure:
        ++m[1];
        break;
      case Status::Skipped:
        ++skipped;
        break;
      case Status::Running:
        return Status::Running;
      case Status::Idle:
        return c.fail(child, "a child returned IDLE");
    }
    if (c.aborted()) return Status::Failure;
  }
  c.reset_children(n);
  m[0] = 0;
  m[1] = 0;
  return skipped == size ? Status::Skipped : Status::Failure;
}

}  // namespace

Status tick_control(Context& c, int n, Status prev) {
  switch (c.node(n).kind) {
    case NodeKind::Sequence:
      return ordered(c, n, prev, Status::Success, false);
    case NodeKind::SequenceWithMemory:
      return ordered(c, n, prev, Status::Success, true);
    case NodeKind::Fallback:
      return ordered(c, n, prev, Status::Failure, false);
    case NodeKind::ReactiveSequence:
      return reactive(c, n, true);
    case NodeKind::ReactiveFallback:
      return reactive(c, n, false);
    case NodeKind::Parallel:
      return parallel(c, n);
    case NodeKind::ParallelAll:
      return parallel_all(c, n);
    case NodeKind::IfThenElse:
      return if_then_else(c, n);
    case NodeKind::WhileDoElse:
      return while_do_else(c, n);
    case NodeKind::PipelineSequence:
      return pipeline_sequence(c, n);
    case NodeKind::RecoveryNode:
      return recovery(c, n);
    case NodeKind::RoundRobin:
      return round_robin(c, n);
    default:
      return c.fail(n, "not a control node");
  }
}

void halt_memory(Context& c, int n) {
  const Node& nd = c.node(n);
  if (!halt_clears_memory(nd.kind)) return;
  std::int32_t* m = c.mem(n);
  std::fill(m, m + memory_words(nd.kind, nd.child_count), 0);
}

}  // namespace pdbt::bt::detail
