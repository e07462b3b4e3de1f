// tick() of the decorators, following BT.CPP v4 (src/decorators/*, include/.../decorators/*)
// and Nav2's decorator plugins. Delay and Timeout count ticks instead of milliseconds.
#include <algorithm>

#include "executor_context.hpp"

namespace pdbt::bt::detail {
namespace {

// Repeat (loop on SUCCESS, repeat = true) and RetryUntilSuccessful (loop on FAILURE).
Status loop(Context& c, int n, bool repeat) {
  std::int32_t* m = c.mem(n);  // [0] completed iterations
  const int limit = c.node(n).params[0];
  const int child = c.child(n, 0);
  const Status again = repeat ? Status::Success : Status::Failure;
  const Status done = repeat ? Status::Failure : Status::Success;
  bool do_loop = m[0] < limit || limit == -1;
  c.set_status(n, Status::Running);
  while (do_loop) {
    Status before = c.status(child);
    Status s = c.execute(child);
    if (s == again) {
      ++m[0];
      do_loop = m[0] < limit || limit == -1;
      c.reset(child);
      // v4 wake-up: a child that completed within this tick makes the loop yield.
      if (c.yields() && before == Status::Idle && do_loop) return Status::Running;
      if (c.aborted()) return Status::Failure;
    } else if (s == done) {
      m[0] = 0;
      c.reset(child);
      return done;
    } else if (s == Status::Running) {
      return Status::Running;
    } else if (s == Status::Skipped) {
      c.reset(child);
      return Status::Skipped;  // the counter is kept
    } else {
      return c.fail(child, "a child returned IDLE");
    }
  }
  m[0] = 0;
  return again;
}

Status invert_or_force(Context& c, int n, NodeKind kind) {
  const int child = c.child(n, 0);
  c.set_status(n, Status::Running);
  Status s = c.execute(child);
  if (!is_completed(s)) return s;  // RUNNING or SKIPPED pass through
  c.reset(child);
  if (kind == NodeKind::ForceSuccess) return Status::Success;
  if (kind == NodeKind::ForceFailure) return Status::Failure;
  return s == Status::Success ? Status::Failure : Status::Success;
}

Status keep_running(Context& c, int n) {
  const int child = c.child(n, 0);
  c.set_status(n, Status::Running);
  Status s = c.execute(child);
  if (s == Status::Failure) {
    c.reset(child);
    return Status::Failure;
  }
  if (s == Status::Success) c.reset(child);
  return Status::Running;  // SUCCESS, RUNNING, and (BT.CPP's default branch) SKIPPED
}

Status run_once(Context& c, int n) {
  std::int32_t* m = c.mem(n);  // [0] already ticked, [1] the status it returned
  const int child = c.child(n, 0);
  if (m[0]) return c.node(n).params[0] ? Status::Skipped : static_cast<Status>(m[1]);
  c.set_status(n, Status::Running);
  Status s = c.execute(child);
  if (is_completed(s)) {
    m[0] = 1;
    m[1] = static_cast<std::int32_t>(s);
    c.reset(child);
  }
  return s;
}

// The timer of Delay/Timeout/Sleep: [0] started, [1] ticks elapsed since the start (saturating).
// Returns true on the tick the timer reaches `ticks`.
bool advance_timer(Context& c, int n, int ticks) {
  std::int32_t* m = c.mem(n);
  if (!m[0]) {
    m[0] = 1;
    m[1] = 0;
    c.set_status(n, Status::Running);
    return ticks == 0;
  }
  if (m[1] < ticks) return ++m[1] == ticks;
  return false;
}

Status delay(Context& c, int n) {
  std::int32_t* m = c.mem(n);
  const int ticks = c.node(n).params[0];
  advance_timer(c, n, ticks);
  if (m[1] < ticks) return Status::Running;
  const int child = c.child(n, 0);
  Status s = c.execute(child);
  if (is_completed(s)) {
    m[0] = 0;
    c.reset(child);
  }
  return s;
}

Status timeout(Context& c, int n) {
  std::int32_t* m = c.mem(n);
  const int ticks = c.node(n).params[0];
  const int child = c.child(n, 0);
  // The timer fires once, `ticks` ticks after the start, and halts the child if it is RUNNING.
  if (advance_timer(c, n, ticks) && ticks > 0 && c.status(child) == Status::Running) {
    c.reset(child);
    m[0] = 0;
    return Status::Failure;
  }
  Status s = c.execute(child);
  if (is_completed(s)) {
    m[0] = 0;
    c.reset(child);
  }
  return s;
}

Status precondition(Context& c, int n) {
  std::int32_t* m = c.mem(n);  // [0] the child is running (the `if` is not re-checked)
  const Node& nd = c.node(n);
  const int child = c.child(n, 0);
  if (!m[0]) m[0] = nd.params[0] >= 0 && c.run(nd.params[0]) != 0;
  if (!m[0]) return static_cast<Status>(nd.params[1]);
  Status s = c.execute(child);
  if (is_completed(s)) {
    c.reset(child);
    m[0] = 0;
  }
  return s;
}

Status subtree(Context& c, int n, Status prev) {
  if (prev == Status::Idle) c.set_status(n, Status::Running);
  const int child = c.child(n, 0);
  Status s = c.execute(child);
  if (is_completed(s)) c.reset(child);
  return s;
}

// Nav2 RateController, DistanceController, SpeedController, GoalUpdatedController: the child
// is ticked on the first tick, while it runs, and whenever the gate (period elapsed, distance
// travelled, goal updated) is open; otherwise the node stays RUNNING.
Status gated_restart(Context& c, int n, Status prev) {
  std::int32_t* m = c.mem(n);  // [0] first tick of this activation
  const int child = c.child(n, 0);
  if (!is_active(prev)) m[0] = 1;
  c.set_status(n, Status::Running);
  if (m[0] || c.status(child) == Status::Running || c.gate_open(n)) {
    m[0] = 0;
    Status s = c.execute(child);
    if (s == Status::Running || s == Status::Success) return s;
    if (c.node(n).kind == NodeKind::GoalUpdatedController) return s;
    return Status::Failure;
  }
  return Status::Running;
}

Status path_longer(Context& c, int n, Status prev) {
  std::int32_t* m = c.mem(n);  // [0] not the first tick
  const int child = c.child(n, 0);
  if (!is_active(prev)) m[0] = 0;
  c.set_status(n, Status::Running);
  if (m[0] && (c.status(child) == Status::Running || c.gate_open(n))) return c.execute(child);
  m[0] = 1;
  return Status::Success;
}

Status blackboard_check(Context& c, int n) {
  const Node& nd = c.node(n);
  const std::int32_t* bb = c.blackboard();
  std::int32_t a = nd.params[2] & (1 << 8) ? bb[nd.params[0]] : nd.params[0];
  std::int32_t b = nd.params[2] & (1 << 9) ? bb[nd.params[1]] : nd.params[1];
  const int child = c.child(n, 0);
  if (a != b) {
    c.reset(child);
    return static_cast<Status>(nd.params[2] & 0xff);
  }
  Status s = c.execute(child);
  if (is_completed(s)) c.reset(child);
  return s;
}

Status single_trigger(Context& c, int n) {
  std::int32_t* m = c.mem(n);  // [0] triggered already
  if (m[0]) return Status::Failure;
  Status s = c.execute(c.child(n, 0));
  if (is_completed(s)) m[0] = 1;
  return s;
}

}  // namespace

Status tick_decorator(Context& c, int n, Status prev) {
  const NodeKind kind = c.node(n).kind;
  switch (kind) {
    case NodeKind::Inverter:
    case NodeKind::ForceSuccess:
    case NodeKind::ForceFailure:
      return invert_or_force(c, n, kind);
    case NodeKind::Repeat:
      return loop(c, n, true);
    case NodeKind::RetryUntilSuccessful:
      return loop(c, n, false);
    case NodeKind::KeepRunningUntilFailure:
      return keep_running(c, n);
    case NodeKind::RunOnce:
      return run_once(c, n);
    case NodeKind::Delay:
      return delay(c, n);
    case NodeKind::Timeout:
      return timeout(c, n);
    case NodeKind::Precondition:
      return precondition(c, n);
    case NodeKind::SubTree:
      return subtree(c, n, prev);
    case NodeKind::GoalUpdater:
      return c.execute(c.child(n, 0));
    case NodeKind::RateController:
    case NodeKind::DistanceController:
    case NodeKind::SpeedController:
    case NodeKind::GoalUpdatedController:
      return gated_restart(c, n, prev);
    case NodeKind::PathLongerOnApproach:
      return path_longer(c, n, prev);
    case NodeKind::SingleTrigger:
      return single_trigger(c, n);
    case NodeKind::BlackboardCheck:
      return blackboard_check(c, n);
    default:
      return c.fail(n, "not a decorator");
  }
}

Status tick_sleep(Context& c, int n) {
  const int ticks = c.node(n).params[0];
  advance_timer(c, n, ticks);
  if (c.mem(n)[1] < ticks) return Status::Running;
  c.mem(n)[0] = 0;
  return Status::Success;
}

}  // namespace pdbt::bt::detail
