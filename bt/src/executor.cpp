// The tick entry point and BT.CPP's executeTick / haltNode wrappers shared by every kind.
#include "pdbt/bt/executor.hpp"

#include "executor_context.hpp"

namespace pdbt::bt {

std::size_t TreeState::hash() const {
  std::uint64_t h = 1469598103934665603ull;
  for (std::int32_t v : words) {
    h ^= static_cast<std::uint32_t>(v);
    h *= 1099511628211ull;
  }
  return static_cast<std::size_t>(h);
}

TreeState initial_state(const Tree& tree) {
  TreeState s;
  s.words.assign(tree.state_words(), 0);
  std::copy(tree.key_init.begin(), tree.key_init.end(),
            s.words.begin() + tree.status_words + tree.memory_words);
  return s;
}

namespace detail {

Status Context::fail(int n, const char* message) {
  if (out.error.empty()) {
    out.error = message;
    out.error_node = n;
  }
  return Status::Failure;
}

std::int32_t Context::run(int script) {
  static const logic::Valuation kNoFacts;
  return run_script(tree.scripts[static_cast<std::size_t>(script)], blackboard(),
                    in.facts ? *in.facts : kNoFacts);
}

bool Context::gate_open(int n) {
  if (!in.oracle) return true;
  return in.oracle->gate_open(n);
}

std::optional<Status> Context::check_pre(int n, Status prev) {
  const auto& pre = node(n).pre;
  if ((pre[0] & pre[1] & pre[2] & pre[3]) == -1) return std::nullopt;  // no script (all -1)
  for (int i = 0; i < 4; ++i) {
    int script = pre[static_cast<std::size_t>(i)];
    if (script < 0) continue;
    if (prev == Status::Idle || prev == Status::Skipped) {
      bool holds = run(script) != 0;
      if (holds && i == kFailureIf) return Status::Failure;
      if (holds && i == kSuccessIf) return Status::Success;
      if (holds && i == kSkipIf) return Status::Skipped;
      if (!holds && i == kWhile) return Status::Skipped;
    } else if (prev == Status::Running && i == kWhile && run(script) == 0) {
      halt_node(n);
      return Status::Skipped;
    }
  }
  return std::nullopt;
}

void Context::check_post(int n, Status s) {
  const auto& post = node(n).post;
  if ((post[kOnSuccess] & post[kOnFailure] & post[kPost]) == -1) return;  // no script
  if (s == Status::Success && post[kOnSuccess] >= 0) run(post[kOnSuccess]);
  if (s == Status::Failure && post[kOnFailure] >= 0) run(post[kOnFailure]);
  if (post[kPost] >= 0) run(post[kPost]);
}

Status Context::tick_kind(int n, Status prev, NodeCategory category) {
  switch (category) {
    case NodeCategory::Control:
      return node(n).kind == NodeKind::OpaqueControl ? tick_leaf(*this, n, prev)
                                                     : tick_control(*this, n, prev);
    case NodeCategory::Decorator:
    case NodeCategory::SubTree:
      return node(n).child_count == 0 ? tick_leaf(*this, n, prev) : tick_decorator(*this, n, prev);
    default:
      return tick_leaf(*this, n, prev);
  }
}

Status Context::execute(int n) {
  if (aborted_) return Status::Failure;
  if (++returns_ > Executor::kMaxReturnsPerTick) {
    aborted_ = true;
    return fail(n, "the tick does not terminate (a loop never yields)");
  }
  Status prev = status(n);
  const Node& nd = node(n);
  const NodeCategory cat = kind_info(nd.kind).category;
  Status s;
  if (auto pre = check_pre(n, prev)) {
    s = *pre;
  } else {
    s = tick_kind(n, prev, cat);
    if (s == Status::Idle) s = fail(n, "a node returned IDLE (BT.CPP throws a LogicError)");
  }
  if (is_completed(s)) check_post(n, s);
  if (s != Status::Skipped) set_status(n, s);
  // DecoratorNode::executeTick resets a completed child.
  if ((cat == NodeCategory::Decorator || cat == NodeCategory::SubTree) && nd.child_count == 1) {
    int c = child(n, 0);
    if (is_completed(status(c))) set_status(c, Status::Idle);
  }
  out.events.push_back({n, s});
  out.returned[static_cast<std::size_t>(n)] = s;
  return s;
}

void Context::halt_node(int n) {
  const Node& nd = node(n);
  if (status(n) == Status::Running && nd.is_leaf()) out.halted.push_back(n);
  reset_children(n);
  halt_memory(*this, n);
  set_status(n, Status::Idle);
  if (nd.post[kOnHalted] >= 0) run(nd.post[kOnHalted]);
}

}  // namespace detail

Executor::Executor(const Tree& tree, int action_count)
    : tree_(&tree), action_count_(action_count) {}

void Executor::tick(TreeState& state, const TickInput& input, TickResult& out) const {
  const Tree& t = *tree_;
  out.root = Status::Idle;
  out.events.clear();
  out.returned.assign(t.nodes.size(), Status::Idle);
  out.halted.clear();
  out.gated.clear();
  out.executed.clear();
  out.executing.assign(static_cast<std::size_t>(action_count_), 0);
  if (input.facts) {
    out.next_facts = *input.facts;
  } else {
    out.next_facts.clear();
  }
  out.error.clear();
  out.error_node = -1;
  if (t.nodes.empty()) return;
  std::vector<detail::PendingVar> pending;
  detail::Context c(t, state, input, out);
  c.pending = &pending;
  out.root = c.execute(0);
  std::int32_t* bb = c.blackboard();
  for (const auto& p : pending) bb[p.slot] = p.value;
}

TreeState Executor::step(const TreeState& state, const TickInput& input, TickResult& out) const {
  TreeState next = state;
  tick(next, input, out);
  return next;
}

void Executor::halt_all(TreeState& state) const {
  if (tree_->nodes.empty()) return;
  TickResult scratch;
  scratch.returned.assign(tree_->nodes.size(), Status::Idle);
  TickInput none;
  detail::Context c(*tree_, state, none, scratch);
  c.reset(0);
}

}  // namespace pdbt::bt
