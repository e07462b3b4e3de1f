// tick() of the decorators, following BT.CPP v4 (src/decorators/*, include/.../decorators/*)
// and Nav2's decorator plugins. Delay and Timeout count ticks instead of milliseconds.
#include <algorithm>

#include "executor_context.hpp"

namespace pdbt::bt::detail {
namespace {

// Every kind below resumes at pc 1 (or 2) after the child it called returned.

// Repeat (loop on SUCCESS, repeat = true) and RetryUntilSuccessful (loop on FAILURE).
Step loop(Context& c, Frame& f, bool repeat) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] completed iterations
  // A count from the blackboard is read once per tick, when it starts (f.i keeps it); a
  // missing one throws (BT.CPP).
  if (f.pc == 0) {
    f.i = c.node(n).params[0];
    if (const int key = c.node(n).params[1]; key > 0 && !blackboard_int(c, key - 1, f.i))
      return done(c.fail(n, repeat ? "Missing parameter [num_cycles] in RepeatNode"
                                   : "Missing parameter [num_attempts] in RetryNode"));
  }
  const std::int32_t limit = f.i;
  const int child = c.child(n, 0);
  const Status again = repeat ? Status::Success : Status::Failure;
  const Status done_on = repeat ? Status::Failure : Status::Success;
  if (f.pc == 0) {
    c.set_status(n, Status::Running);
  } else {
    const Status s = c.child_status;
    if (s == again) {
      ++m[0];
      const bool do_loop = m[0] < limit || limit == -1;
      c.reset(child);
      // v4 wake-up: a child that completed within this tick makes the loop yield.
      if (c.yields() && f.before == Status::Idle && do_loop) {
        c.wake_up();
        return done(Status::Running);
      }
      if (c.aborted()) return done(Status::Failure);
    } else if (s == done_on) {
      m[0] = 0;
      c.reset(child);
      return done(done_on);
    } else if (s == Status::Running) {
      return done(Status::Running);
    } else if (s == Status::Skipped) {
      c.reset(child);
      return done(Status::Skipped);  // the counter is kept
    } else {
      return done(c.fail(child, "a child returned IDLE"));
    }
  }
  if (m[0] < limit || limit == -1) {
    f.before = c.status(child);
    return c.call(f, child, 1);
  }
  m[0] = 0;
  return done(again);
}

Step invert_or_force(Context& c, Frame& f, NodeKind kind) {
  const int child = c.child(f.node, 0);
  if (f.pc == 0) {
    c.set_status(f.node, Status::Running);
    return c.call(f, child, 1);
  }
  const Status s = c.child_status;
  if (!is_completed(s)) return done(s);  // RUNNING or SKIPPED pass through
  c.reset(child);
  if (kind == NodeKind::ForceSuccess) return done(Status::Success);
  if (kind == NodeKind::ForceFailure) return done(Status::Failure);
  return done(s == Status::Success ? Status::Failure : Status::Success);
}

Step keep_running(Context& c, Frame& f) {
  const int child = c.child(f.node, 0);
  if (f.pc == 0) {
    c.set_status(f.node, Status::Running);
    return c.call(f, child, 1);
  }
  const Status s = c.child_status;
  if (s == Status::Failure) {
    c.reset(child);
    return done(Status::Failure);
  }
  if (s == Status::Success) c.reset(child);
  return done(Status::Running);  // SUCCESS, RUNNING, and (BT.CPP's default branch) SKIPPED
}

Step run_once(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] already ticked, [1] the status it returned
  const int child = c.child(n, 0);
  if (f.pc == 0) {
    bool skip = c.node(n).params[0] != 0;  // a then_skip that does not read keeps the default
    if (const int key = c.node(n).params[1]; key > 0 && !blackboard_bool(c, key - 1, skip))
      skip = true;
    if (m[0]) return done(skip ? Status::Skipped : static_cast<Status>(m[1]));
    c.set_status(n, Status::Running);
    return c.call(f, child, 1);
  }
  const Status s = c.child_status;
  if (is_completed(s)) {
    m[0] = 1;
    m[1] = static_cast<std::int32_t>(s);
    c.reset(child);
  }
  return done(s);
}

// The timer of Delay/Timeout/Sleep: [0] started, [1] ticks elapsed since the start (saturating).
// Returns true on the tick the timer reaches `ticks`. The inner ticks of tickOnce happen at the
// same instant as the first: the timer does not advance in them.
bool advance_timer(Context& c, int n, int ticks) {
  std::int32_t* m = c.mem(n);
  if (!m[0]) {
    m[0] = 1;
    m[1] = 0;
    c.set_status(n, Status::Running);
    return ticks == 0;
  }
  if (m[1] < ticks && !c.reticking()) return ++m[1] == ticks;
  return false;
}

// Delay, Timeout, Precondition, SubTree, BlackboardCheck: a completed child ends the node and
// is reset.
Step child_completed(Context& c, Frame& f, std::int32_t* clear) {
  const Status s = c.child_status;
  if (is_completed(s)) {
    if (clear) *clear = 0;
    c.reset(c.child(f.node, 0));
  }
  return done(s);
}

Step delay(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);
  if (f.pc == 1) return child_completed(c, f, &m[0]);
  const int ticks = c.node(n).params[0];
  if (advance_timer(c, n, ticks)) c.wake_up();  // delay_node.cpp's timer callback
  if (m[1] < ticks) return done(Status::Running);
  return c.call(f, c.child(n, 0), 1);
}

Step timeout(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);
  if (f.pc == 1) return child_completed(c, f, &m[0]);
  const int ticks = c.node(n).params[0];
  const int child = c.child(n, 0);
  // The timer fires once, `ticks` ticks after the start, and halts the child if it is RUNNING.
  if (advance_timer(c, n, ticks) && ticks > 0 && c.status(child) == Status::Running) {
    c.wake_up();  // timeout_node.cpp's timer callback
    c.reset(child);
    m[0] = 0;
    return done(Status::Failure);
  }
  return c.call(f, child, 1);
}

Step precondition(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] the child is running (the `if` is not re-checked)
  if (f.pc == 1) return child_completed(c, f, &m[0]);
  const Node& nd = c.node(n);
  if (!m[0]) m[0] = nd.params[0] >= 0 && c.run(nd.params[0]) != 0;
  if (!m[0]) return done(static_cast<Status>(nd.params[1]));
  return c.call(f, c.child(n, 0), 1);
}

Step subtree(Context& c, Frame& f) {
  if (f.pc == 1) return child_completed(c, f, nullptr);
  if (f.prev == Status::Idle) c.set_status(f.node, Status::Running);
  return c.call(f, c.child(f.node, 0), 1);
}

Step pass_through(Context& c, Frame& f) {
  if (f.pc == 1) return done(c.child_status);
  return c.call(f, c.child(f.node, 0), 1);
}

// Nav2 RateController, DistanceController, SpeedController, GoalUpdatedController: the child
// is ticked on the first tick, while it runs, and whenever the gate (period elapsed, distance
// travelled, goal updated) is open; otherwise the node stays RUNNING. pc 1: the gate answered;
// pc 2: the child returned.
Step gated_restart(Context& c, Frame& f) {
  const int n = f.node;
  std::int32_t* m = c.mem(n);  // [0] first tick of this activation
  const int child = c.child(n, 0);
  if (f.pc == 0) {
    if (!is_active(f.prev)) m[0] = 1;
    c.set_status(n, Status::Running);
    if (!m[0] && c.status(child) != Status::Running && c.can_ask()) return c.ask_gate(f, 1);
  } else if (f.pc == 1) {
    if (!c.answer_open) return done(Status::Running);
  } else {
    const Status s = c.child_status;
    if (s == Status::Running || s == Status::Success) return done(s);
    if (c.node(n).kind == NodeKind::GoalUpdatedController) return done(s);
    return done(Status::Failure);
  }
  m[0] = 0;
  return c.call(f, child, 2);
}

// pc 1: the gate answered; pc 2: the child returned.
Step path_longer(Context& c, Frame& f) {
  const int n = f.node;
  // [0] not the first tick. Nav2 sets its first_time_ flag at construction only: a re-entry
  // from IDLE and a halt keep it. Its re-arming on a goal change returns SUCCESS without
  // ticking the child, as a closed gate does, so the free gate covers it.
  std::int32_t* m = c.mem(n);
  const int child = c.child(n, 0);
  if (f.pc == 2) return done(c.child_status);
  if (f.pc == 0) {
    c.set_status(n, Status::Running);
    if (m[0] && c.status(child) == Status::Running) return c.call(f, child, 2);
    if (m[0] && c.can_ask()) return c.ask_gate(f, 1);
    if (m[0]) return c.call(f, child, 2);  // no oracle: the gate is open
  } else if (c.answer_open) {
    return c.call(f, child, 2);
  }
  m[0] = 1;
  return done(Status::Success);
}

Step blackboard_check(Context& c, Frame& f) {
  if (f.pc == 1) return child_completed(c, f, nullptr);
  const Node& nd = c.node(f.node);
  const std::int32_t* bb = c.blackboard();
  std::int32_t a = nd.params[2] & (1 << 8) ? bb[nd.params[0]] : nd.params[0];
  std::int32_t b = nd.params[2] & (1 << 9) ? bb[nd.params[1]] : nd.params[1];
  const int child = c.child(f.node, 0);
  if (a != b) {
    c.reset(child);
    return done(static_cast<Status>(nd.params[2] & 0xff));
  }
  return c.call(f, child, 1);
}

Step single_trigger(Context& c, Frame& f) {
  std::int32_t* m = c.mem(f.node);  // [0] triggered already
  if (f.pc == 0) {
    if (m[0]) return done(Status::Failure);
    return c.call(f, c.child(f.node, 0), 1);
  }
  const Status s = c.child_status;
  if (is_completed(s)) m[0] = 1;
  return done(s);
}

}  // namespace

Step tick_decorator(Context& c, Frame& f) {
  const NodeKind kind = c.node(f.node).kind;
  switch (kind) {
    case NodeKind::Inverter:
    case NodeKind::ForceSuccess:
    case NodeKind::ForceFailure:
      return invert_or_force(c, f, kind);
    case NodeKind::Repeat:
      return loop(c, f, true);
    case NodeKind::RetryUntilSuccessful:
      return loop(c, f, false);
    case NodeKind::KeepRunningUntilFailure:
      return keep_running(c, f);
    case NodeKind::RunOnce:
      return run_once(c, f);
    case NodeKind::Delay:
      return delay(c, f);
    case NodeKind::Timeout:
      return timeout(c, f);
    case NodeKind::Precondition:
      return precondition(c, f);
    case NodeKind::SubTree:
      return subtree(c, f);
    case NodeKind::GoalUpdater:
      return pass_through(c, f);
    case NodeKind::RateController:
    case NodeKind::DistanceController:
    case NodeKind::SpeedController:
    case NodeKind::GoalUpdatedController:
      return gated_restart(c, f);
    case NodeKind::PathLongerOnApproach:
      return path_longer(c, f);
    case NodeKind::SingleTrigger:
      return single_trigger(c, f);
    case NodeKind::BlackboardCheck:
      return blackboard_check(c, f);
    case NodeKind::LoopInt:
    case NodeKind::LoopDouble:
    case NodeKind::LoopString:
    case NodeKind::LoopBool:
      return tick_queue_loop(c, f);
    case NodeKind::SkipUnlessUpdated:
      return tick_entry_updated(c, f, Status::Skipped);
    case NodeKind::WaitValueUpdate:
      return tick_entry_updated(c, f, Status::Running);
    case NodeKind::Sequence:
    case NodeKind::SequenceWithMemory:
    case NodeKind::ReactiveSequence:
    case NodeKind::Fallback:
    case NodeKind::ReactiveFallback:
    case NodeKind::Parallel:
    case NodeKind::ParallelAll:
    case NodeKind::IfThenElse:
    case NodeKind::WhileDoElse:
    case NodeKind::PipelineSequence:
    case NodeKind::RecoveryNode:
    case NodeKind::RoundRobin:
    case NodeKind::AlwaysSuccess:
    case NodeKind::AlwaysFailure:
    case NodeKind::Script:
    case NodeKind::ScriptCondition:
    case NodeKind::SetBlackboard:
    case NodeKind::Sleep:
    case NodeKind::WasEntryUpdated:
    case NodeKind::UnsetBlackboard:
    case NodeKind::Action:
    case NodeKind::Condition:
    case NodeKind::AsyncSequence:
    case NodeKind::AsyncFallback:
    case NodeKind::Switch2:
    case NodeKind::Switch3:
    case NodeKind::Switch4:
    case NodeKind::Switch5:
    case NodeKind::Switch6:
    case NodeKind::TryCatch:
    case NodeKind::OpaqueControl:
      break;
  }
  return done(c.fail(f.node, "not a decorator"));
}

Status tick_sleep(Context& c, int n) {  // a leaf: no frame needed
  const int ticks = c.node(n).params[0];
  if (advance_timer(c, n, ticks) && ticks > 0) c.wake_up();  // sleep_node.cpp's timer callback
  if (c.mem(n)[1] < ticks) return Status::Running;
  c.mem(n)[0] = 0;
  return Status::Success;
}

}  // namespace pdbt::bt::detail
