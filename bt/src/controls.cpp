// tick() of the control nodes, following BT.CPP v4 (src/controls/*.cpp) and Nav2
// (nav2_behavior_tree/plugins/control/*.cpp) line by line; docs/bt-semantics.md has the tables.
#include <algorithm>
#include <optional>

#include "executor_context.hpp"
#include "pdbt/bt/parallel_threshold.hpp"
#include "pdbt/bt/switch_match.hpp"

namespace pdbt::bt::detail {
namespace {

int count(const Context& c, int n) {
  return c.node(n).child_count;
}

// Every kind below resumes at pc 1 (or 2) after the child it called returned.

// SequenceNode, FallbackNode (with asynch_: AsyncSequence, AsyncFallback) and
// SequenceWithMemory: they tick children in order from the current one; `proceed` (SUCCESS for
// sequences, FAILURE for fallbacks) moves to the next child, the other completed status ends
// the node. The async kinds and SequenceWithMemory yield after a child that completed within
// this tick.
Step ordered(Context& c, Frame& f, Status proceed, bool memory, bool async = false) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] current child, [1] skipped children
  const int size = c.node(n).child_count;
  const Status stop = proceed == Status::Success ? Status::Failure : Status::Success;
  if (f.pc == 0) {
    if (!is_active(f.prev)) m[1] = 0;
    c.set_status(n, Status::Running);
  } else {
    const int child = c.child(n, m[0]);
    const Status s = c.child_status;
    if (s == Status::Running) return done(Status::Running);
    if (s == stop) {
      if (memory) {
        c.reset_children_from(n, m[0]);  // keeps the index: resume at the failed child
      } else {
        c.reset_children(n);
        m[0] = 0;
      }
      return done(stop);
    }
    if (s == Status::Idle) return done(c.fail(child, "a child returned IDLE"));
    ++m[0];
    if (s == Status::Skipped) {
      ++m[1];
    } else if ((memory || async) && c.yields() && f.before == Status::Idle && m[0] < size) {
      c.wake_up();
      return done(Status::Running);
    }
    if (c.aborted()) return done(Status::Failure);
  }
  if (m[0] < size) {
    const int child = c.child(n, m[0]);
    f.before = c.status(child);
    return c.call(f, child, 1);
  }
  const bool all_skipped = m[1] == size;
  if (m[0] == size) {
    c.reset_children(n);
    m[0] = 0;
    m[1] = 0;
  }
  return done(all_skipped ? Status::Skipped : proceed);
}

// ReactiveSequence (sequence = true) and ReactiveFallback. f.i: the child being ticked;
// f.flag: every child so far was skipped.
Step reactive(Context& c, Frame& f, bool sequence) {
  const int n = f.node;
  const int size = count(c, n);
  const Status stop = sequence ? Status::Failure : Status::Success;
  if (f.pc == 0) {
    f.flag = true;
    f.i = 0;
    c.set_status(n, Status::Running);
  } else {
    const int i = f.i;
    const int child = c.child(n, i);
    const Status s = c.child_status;
    f.flag = f.flag && s == Status::Skipped;
    if (s == Status::Running) {
      for (int j = 0; j < size; ++j) {
        if (j != i) c.reset(c.child(n, j));
      }
      return done(Status::Running);
    }
    if (s == stop) {
      c.reset_children(n);
      return done(stop);
    }
    if (s == Status::Skipped) c.reset(child);
    if (s == Status::Idle) return done(c.fail(child, "a child returned IDLE"));
    ++f.i;
  }
  if (f.i < size) return c.call(f, c.child(n, f.i), 1);
  c.reset_children(n);
  return done(f.flag ? Status::Skipped : (sequence ? Status::Success : Status::Failure));
}

// Parallel: after child f.i (ticked or already completed), the thresholds decide.
std::optional<Status> parallel_verdict(Context& c, int n, int need, int max_fail, int skipped) {
  const Node& nd = c.node(n);
  std::int32_t* m = c.mem(n);  // [0] successes, [1] failures, [2..] completed flags
  const int size = nd.child_count;
  auto clear = [&] { std::fill(m, m + 2 + size, 0); };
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
  return std::nullopt;
}

// Parallel and ParallelAll: records the return of child f.i (its completed flag, the success
// and failure counts, the skipped count); false when it returned IDLE.
bool record_parallel_child(Context& c, Frame& f, std::int32_t* successes, std::int32_t* failures,
                           std::int32_t* completed) {
  switch (c.child_status) {
    case Status::Skipped:
      ++f.skipped;
      return true;
    case Status::Success:
      completed[f.i] = 1;
      if (successes) ++*successes;
      return true;
    case Status::Failure:
      completed[f.i] = 1;
      ++*failures;
      return true;
    case Status::Running:
      return true;
    case Status::Idle:
      break;
  }
  return false;
}

Step parallel(Context& c, Frame& f) {
  const int n = f.node;
  const Node& nd = c.node(n);
  std::int32_t* m = c.mem(n);
  const int size = nd.child_count;
  const int need = parallel_threshold(nd.params[0], size);
  const int max_fail = parallel_threshold(nd.params[1], size);
  if (f.pc == 0) {
    if (size < need)
      return done(c.fail(n, "Parallel: fewer children than success_count, can never succeed"));
    if (size < max_fail)
      return done(c.fail(n, "Parallel: fewer children than failure_count, can never fail"));
    c.set_status(n, Status::Running);
    f.skipped = 0;
    f.i = 0;
  } else {
    if (!record_parallel_child(c, f, &m[0], &m[1], m + 2))
      return done(c.fail(c.child(n, f.i), "a child returned IDLE"));
    if (auto verdict = parallel_verdict(c, n, need, max_fail, f.skipped)) return done(*verdict);
    ++f.i;
  }
  for (; f.i < size; ++f.i) {
    if (!m[2 + f.i]) return c.call(f, c.child(n, f.i), 1);
    if (auto verdict = parallel_verdict(c, n, need, max_fail, f.skipped)) return done(*verdict);
  }
  return done(f.skipped == size ? Status::Skipped : Status::Running);
}

Step parallel_all(Context& c, Frame& f) {
  const int n = f.node;
  const Node& nd = c.node(n);
  std::int32_t* m = c.mem(n);  // [0] failures, [1..] completed flags
  const int size = nd.child_count;
  const int max_fail = parallel_threshold(nd.params[0], size);
  if (f.pc == 0) {
    if (size < max_fail)
      return done(c.fail(n, "ParallelAll: fewer children than max_failures, can never fail"));
    c.set_status(n, Status::Running);
    f.skipped = 0;
    f.i = 0;
  } else {
    if (!record_parallel_child(c, f, nullptr, &m[0], m + 1))
      return done(c.fail(c.child(n, f.i), "a child returned IDLE"));
    ++f.i;
  }
  for (; f.i < size; ++f.i) {
    if (!m[1 + f.i]) return c.call(f, c.child(n, f.i), 1);
  }
  if (f.skipped == size) return done(Status::Skipped);
  int completed =
      static_cast<int>(std::count_if(m + 1, m + 1 + size, [](std::int32_t v) { return v != 0; }));
  if (f.skipped + completed >= size) {
    c.reset_children(n);
    std::fill(m + 1, m + 1 + size, 0);
    Status s = m[0] >= max_fail ? Status::Failure : Status::Success;
    m[0] = 0;
    return done(s);
  }
  return done(Status::Running);
}

// IfThenElse: pc 1 after the condition, pc 2 after the branch.
Step if_then_else(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] branch: 0 condition, 1 then, 2 else
  const int size = count(c, n);
  if (f.pc == 0) {
    c.set_status(n, Status::Running);
    if (m[0] == 0) return c.call(f, c.child(n, 0), 1);
  } else if (f.pc == 1) {
    const Status cond = c.child_status;
    if (cond == Status::Running) return done(Status::Running);
    if (cond == Status::Success) {
      m[0] = 1;
    } else if (cond == Status::Failure) {
      if (size != 3) return done(Status::Failure);
      m[0] = 2;
    }
  } else {
    const Status s = c.child_status;
    if (s == Status::Running) return done(Status::Running);
    c.reset_children(n);
    m[0] = 0;
    return done(s);
  }
  if (m[0] > 0) return c.call(f, c.child(n, m[0]), 2);
  return done(c.fail(n, "IfThenElse: the condition was skipped (BT.CPP throws)"));
}

// WhileDoElse: pc 1 after the condition, pc 2 after the branch.
Step while_do_else(Context& c, Frame& f) {
  const int n = f.node;
  const int size = count(c, n);
  Status s = Status::Idle;
  if (f.pc == 0) {
    c.set_status(n, Status::Running);
    return c.call(f, c.child(n, 0), 1);
  }
  if (f.pc == 1) {
    const Status cond = c.child_status;
    if (cond == Status::Running) return done(Status::Running);
    if (cond == Status::Success) {
      if (size == 3) c.reset(c.child(n, 2));
      return c.call(f, c.child(n, 1), 2);
    }
    if (cond == Status::Failure) {
      if (size != 3) {
        s = Status::Failure;
      } else {
        c.reset(c.child(n, 1));
        return c.call(f, c.child(n, 2), 2);
      }
    }
  } else {
    s = c.child_status;
  }
  if (s == Status::Running) return done(Status::Running);
  c.reset_children(n);
  return done(s);  // IDLE when the condition was skipped: BT.CPP's parent throws
}

Step pipeline_sequence(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] last child ticked
  const int size = count(c, n);
  if (f.pc == 0) {
    c.set_status(n, Status::Running);
    f.i = 0;
  } else {
    const int child = c.child(n, f.i);
    const Status s = c.child_status;
    if (s == Status::Failure) {
      c.reset_children(n);
      m[0] = 0;
      return done(Status::Failure);
    }
    if (s == Status::Running && f.i >= m[0]) {
      m[0] = f.i;
      return done(Status::Running);
    }
    if (s == Status::Idle) return done(c.fail(child, "a child returned IDLE"));
    ++f.i;
  }
  if (f.i < size) return c.call(f, c.child(n, f.i), 1);
  c.reset_children(n);
  m[0] = 0;
  return done(Status::Success);
}

// Nav2's RecoveryNode: a `while` loop within one tick. A failed action with retries left runs
// the recovery at once; a recovery that succeeds counts a retry and runs the action at once.
Step recovery(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] current child, [1] retries done
  const int retries = c.node(n).params[0];
  auto finish = [&](Status result) {
    c.reset_children(n);
    m[0] = 0;
    m[1] = 0;
    return done(result);
  };
  auto loop = [&] {  // the while condition; the index is always a child here
    if (m[1] > retries) return finish(Status::Failure);
    return c.call(f, c.child(n, m[0]), 1);
  };
  if (f.pc == 0) {
    c.set_status(n, Status::Running);
    return loop();
  }
  const Status s = c.child_status;
  if (s == Status::Idle) return done(c.fail(n, "a child returned IDLE"));
  if (s == Status::Running) return done(Status::Running);
  if (c.aborted()) return done(Status::Failure);
  if (m[0] == 0) {
    if (s != Status::Failure) return finish(s);  // SUCCESS, SKIPPED
    if (m[1] >= retries) return finish(Status::Failure);
    c.reset(c.child(n, 0));
    m[0] = 1;
    return loop();
  }
  switch (s) {
    case Status::Skipped:  // no recovery is possible; not a retry
      m[0] = 0;
      c.reset(c.child(n, 1));
      return done(Status::Failure);
    case Status::Success:
      c.reset(c.child(n, 1));
      ++m[1];
      m[0] = 0;
      return loop();
    case Status::Failure:
    case Status::Running:
    case Status::Idle:
      break;
  }
  return finish(Status::Failure);
}

// Nav2's RoundRobinNode. Without wrap_around (Nav2 main's default) a completed last child ends
// the loop before its status is looked at: FAILURE (SKIPPED when every child skipped), even
// after a SUCCESS, as round_robin_node.cpp's `break` does.
Step round_robin(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] current child, [1] failed children in a row
  const int size = count(c, n);
  const bool wraps = c.node(n).params[0] != 0;
  auto leave = [&] {
    c.reset_children(n);
    m[0] = 0;
    m[1] = 0;
    return done(f.skipped == size ? Status::Skipped : Status::Failure);
  };
  if (f.pc == 0) {
    c.set_status(n, Status::Running);
    f.skipped = 0;
  } else {
    const int child = c.child(n, m[0]);
    const Status s = c.child_status;
    if (s == Status::Idle) return done(c.fail(child, "a child returned IDLE"));
    if (s != Status::Running && ++m[0] == size) {
      if (!wraps) {
        f.skipped += s == Status::Skipped;
        return leave();
      }
      m[0] = 0;
    }
    switch (s) {
      case Status::Success:
        m[1] = 0;
        c.reset_children(n);
        return done(Status::Success);
      case Status::Failure:
        ++m[1];
        break;
      case Status::Skipped:
        ++f.skipped;
        break;
      case Status::Running:
        return done(Status::Running);
      case Status::Idle:
        return done(c.fail(child, "a child returned IDLE"));
    }
    if (c.aborted()) return done(Status::Failure);
  }
  if (m[1] + f.skipped < size) return c.call(f, c.child(n, m[0]), 1);
  return leave();
}

// SwitchNode<N>: the index of the first case the variable matches, N (the default) if none.
int switch_match(Context& c, int n) {
  const Node& nd = c.node(n);
  const SwitchPorts& ports = c.tree->switches[static_cast<std::size_t>(nd.params[1])];
  const int cases = nd.params[0];
  const SwitchOperand& var = ports.variable;
  if (var.kind == SwitchOperand::Absent) return cases;
  const std::int32_t* bb = c.blackboard();
  for (int i = 0; i < cases; ++i) {
    const SwitchOperand& k = ports.cases[static_cast<std::size_t>(i)];
    bool match = false;
    if (k.kind == SwitchOperand::Absent) continue;
    if (var.kind == SwitchOperand::Literal && k.kind == SwitchOperand::Literal) {
      match = switch_texts_match(*c.tree, var.text, k.text);
    } else if (var.kind == SwitchOperand::Literal) {
      match = switch_value_matches_text(*c.tree, bb[k.slot], var.text);
    } else if (k.kind == SwitchOperand::Literal) {
      match = switch_value_matches_text(*c.tree, bb[var.slot], k.text);
    } else {
      match = switch_values_match(*c.tree, bb[var.slot], bb[k.slot]);
    }
    if (match) return i;
  }
  return cases;
}

// SwitchNode<N>: halts the child that was running when another case matches now.
Step switch_node(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] the running child + 1, 0: none
  if (f.pc == 0) {
    if (count(c, n) != c.node(n).params[0] + 1)
      return done(c.fail(n, "Switch: wrong number of children, must be num_cases + default"));
    f.i = switch_match(c, n);
    if (m[0] != 0 && m[0] - 1 != f.i) c.reset(c.child(n, m[0] - 1));
    return c.call(f, c.child(n, f.i), 1);
  }
  const Status s = c.child_status;
  if (s == Status::Skipped) {
    m[0] = 0;
  } else if (s == Status::Running) {
    m[0] = f.i + 1;
  } else {
    c.reset_children(n);
    m[0] = 0;
  }
  return done(s);  // IDLE included: BT.CPP's parent throws
}

// TryCatchNode: children 0..N-2 as a sequence; when one fails, the last (catch) child runs
// until it completes, and the node returns FAILURE. pc 1: a try child returned; pc 2: the
// catch child returned.
Step try_catch(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] current try child, [1] skipped, [2] in the catch child
  const int size = count(c, n);
  const int tries = size - 1;
  if (f.pc == 0) {
    if (size < 2) return done(c.fail(n, "TryCatch requires at least 2 children"));
    if (!is_active(f.prev)) {
      m[1] = 0;
      m[2] = 0;
    }
    c.set_status(n, Status::Running);
    if (m[2]) return c.call(f, c.child(n, tries), 2);
  } else if (f.pc == 1) {
    const Status s = c.child_status;
    if (s == Status::Running) return done(Status::Running);
    if (s == Status::Idle) return done(c.fail(c.child(n, m[0]), "a child returned IDLE"));
    if (s == Status::Failure) {
      c.reset_children(n);
      m[0] = 0;
      m[2] = 1;
      return c.call(f, c.child(n, tries), 2);
    }
    ++m[0];
    if (s == Status::Skipped) ++m[1];
  } else {
    if (c.child_status == Status::Running) return done(Status::Running);
    c.reset_children(n);  // the catch child completed (or was skipped): FAILURE
    m[0] = 0;
    m[2] = 0;
    return done(Status::Failure);
  }
  if (m[0] < tries) return c.call(f, c.child(n, m[0]), 1);
  const bool all_skipped = m[1] == tries;
  c.reset_children(n);
  m[0] = 0;
  m[1] = 0;
  return done(all_skipped ? Status::Skipped : Status::Success);
}

}  // namespace

void catch_while_halting(Context& c, int n) {
  const Node& nd = c.node(n);
  const std::int32_t* m = c.mem(n);
  if (nd.kind != NodeKind::TryCatch || !nd.params[0] || m[2] || !is_active(c.status(n)) ||
      nd.child_count < 2)
    return;
  for (int i = 0; i + 1 < nd.child_count; ++i) c.reset(c.child(n, i));
  const int catcher = c.child(n, nd.child_count - 1);
  if (c.tick_while_halting(catcher) == Status::Running) c.reset(catcher);
}

Step tick_control(Context& c, Frame& f) {
  switch (c.node(f.node).kind) {
    case NodeKind::Sequence:
      return ordered(c, f, Status::Success, false);
    case NodeKind::SequenceWithMemory:
      return ordered(c, f, Status::Success, true);
    case NodeKind::Fallback:
      return ordered(c, f, Status::Failure, false);
    case NodeKind::ReactiveSequence:
      return reactive(c, f, true);
    case NodeKind::ReactiveFallback:
      return reactive(c, f, false);
    case NodeKind::Parallel:
      return parallel(c, f);
    case NodeKind::ParallelAll:
      return parallel_all(c, f);
    case NodeKind::IfThenElse:
      return if_then_else(c, f);
    case NodeKind::WhileDoElse:
      return while_do_else(c, f);
    case NodeKind::PipelineSequence:
      return pipeline_sequence(c, f);
    case NodeKind::RecoveryNode:
      return recovery(c, f);
    case NodeKind::RoundRobin:
      return round_robin(c, f);
    case NodeKind::AsyncSequence:
      return ordered(c, f, Status::Success, false, true);
    case NodeKind::AsyncFallback:
      return ordered(c, f, Status::Failure, false, true);
    case NodeKind::Switch2:
    case NodeKind::Switch3:
    case NodeKind::Switch4:
    case NodeKind::Switch5:
    case NodeKind::Switch6:
      return switch_node(c, f);
    case NodeKind::TryCatch:
      return try_catch(c, f);
    case NodeKind::Inverter:
    case NodeKind::ForceSuccess:
    case NodeKind::ForceFailure:
    case NodeKind::Repeat:
    case NodeKind::RetryUntilSuccessful:
    case NodeKind::KeepRunningUntilFailure:
    case NodeKind::RunOnce:
    case NodeKind::Delay:
    case NodeKind::Timeout:
    case NodeKind::Precondition:
    case NodeKind::SubTree:
    case NodeKind::BlackboardCheck:
    case NodeKind::LoopInt:
    case NodeKind::LoopDouble:
    case NodeKind::LoopString:
    case NodeKind::LoopBool:
    case NodeKind::SkipUnlessUpdated:
    case NodeKind::WaitValueUpdate:
    case NodeKind::WasEntryUpdated:
    case NodeKind::UnsetBlackboard:
    case NodeKind::RateController:
    case NodeKind::DistanceController:
    case NodeKind::SpeedController:
    case NodeKind::GoalUpdatedController:
    case NodeKind::GoalUpdater:
    case NodeKind::PathLongerOnApproach:
    case NodeKind::SingleTrigger:
    case NodeKind::AlwaysSuccess:
    case NodeKind::AlwaysFailure:
    case NodeKind::Script:
    case NodeKind::ScriptCondition:
    case NodeKind::SetBlackboard:
    case NodeKind::Sleep:
    case NodeKind::Action:
    case NodeKind::Condition:
    case NodeKind::OpaqueControl:
      break;
  }
  return done(c.fail(f.node, "not a control node"));
}

void halt_memory(Context& c, int n) {
  const Node& nd = c.node(n);
  if (!halt_clears_memory(nd.kind)) return;
  std::int32_t* m = c.mem(n);
  std::fill(m, m + memory_words(nd.kind, nd.child_count), 0);
}

}  // namespace pdbt::bt::detail
