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
  auto blackboard = s.words.begin() + tree.status_words + tree.memory_words;
  std::copy(tree.key_init.begin(), tree.key_init.end(), blackboard);
  std::copy(tree.type_init.begin(), tree.type_init.end(),
            blackboard + static_cast<std::ptrdiff_t>(tree.keys.size()));
  return s;
}

namespace detail {

Status Context::fail(int n, const char* message) {
  if (out->error.empty()) {
    out->error = message;
    out->error_node = n;
  }
  return Status::Failure;
}

ScriptBlackboard Context::script_blackboard() {
  ScriptBlackboard b;
  b.words = blackboard();
  b.type_words = blackboard() + tree->keys.size();
  b.typed = &tree->key_typed;
  b.strings = &tree->strings;
  b.keys = &tree->keys;
  b.enums = &tree->enums;
  if (tree->sequence_words > 0) {
    b.sequence_words = b.type_words + tree->type_init.size();
    b.sequenced = &tree->key_sequence;
  }
  return b;
}

// BT.CPP wraps a script's throw as "Error in script [text]\n<reason>"; pdbt adds the node.
void Context::script_error(int script, const std::string& reason) {
  const Script& s = tree->scripts[static_cast<std::size_t>(script)];
  const int n = s.owner >= 0 ? s.owner : (stack_->empty() ? 0 : stack_->back().node);
  std::string message =
      "script error in " + node(n).path + ": Error in script [" + s.text + "]\n" + reason;
  fail(n, message.c_str());
}

ScriptOutcome Context::evaluate(int script) {
  static const logic::Valuation kNoFacts;
  ScriptOutcome r = run_script(tree->scripts[static_cast<std::size_t>(script)], script_blackboard(),
                               in->facts ? *in->facts : kNoFacts);
  if (!r.error.empty()) script_error(script, r.error);
  return r;
}

std::int32_t Context::run(int script) {
  ScriptOutcome r = evaluate(script);
  if (!r.error.empty()) return 0;
  if (script_truth(r.value, r.error)) return 1;
  if (!r.error.empty()) script_error(script, r.error);
  return 0;
}

void Context::exec(int script) {
  evaluate(script);
}

// An untyped target keeps pdbt's 32-bit word (the literal's number or string handle); a typed
// one takes the value with its type, as BT.CPP's Blackboard::set of an Any replaces it.
Status Context::set_blackboard(int n) {
  const Node& nd = node(n);
  std::int32_t* bb = blackboard();
  if (tree->key_typed[static_cast<std::size_t>(nd.params[0])] < 0) {
    bb[nd.params[0]] = nd.params[1] ? bb[nd.params[2]] : nd.params[2];
    return Status::Success;
  }
  ScriptBlackboard entries = script_blackboard();
  if (nd.params[1] == 2) {  // a literal into an entry declared without a converter: empty
    entries.put(nd.params[0], {ScriptType::Empty, 0, 0});
    entries.touch(nd.params[0]);
    return Status::Success;
  }
  ScriptValue v = nd.params[1] ? entries.get(nd.params[2]) : ScriptValue::string(nd.params[2]);
  if (v.type == ScriptType::Absent)
    return fail(n,
                ("SetBlackboard " + nd.path + ": Can't find the port referred by [value]").c_str());
  if (v.type == ScriptType::Empty) return Status::Failure;
  entries.put(nd.params[0], v);
  entries.touch(nd.params[0]);
  return Status::Success;
}

Step Context::ask_leaf(Frame& f, StatusMask allowed, std::uint8_t resume) {
  f.pc = resume;
  question_ = {f.node, false, allowed};
  asking_ = true;
  return {Step::Kind::Ask, Status::Idle, -1};
}

Step Context::ask_gate(Frame& f, std::uint8_t resume) {
  f.pc = resume;
  question_ = {f.node, true, 0};
  asking_ = true;
  return {Step::Kind::Ask, Status::Idle, -1};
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
  if (s == Status::Success && post[kOnSuccess] >= 0) exec(post[kOnSuccess]);
  if (s == Status::Failure && post[kOnFailure] >= 0) exec(post[kOnFailure]);
  if (post[kPost] >= 0) exec(post[kPost]);
}

Step Context::tick_kind(Frame& f) {
  const Node& nd = node(f.node);
  switch (kind_info(nd.kind).category) {
    case NodeCategory::Control:
      return nd.kind == NodeKind::OpaqueControl ? tick_leaf(*this, f) : tick_control(*this, f);
    case NodeCategory::Decorator:
    case NodeCategory::SubTree:
      return nd.child_count == 0 ? tick_leaf(*this, f) : tick_decorator(*this, f);
    case NodeCategory::Action:
    case NodeCategory::Condition:
      break;
  }
  return tick_leaf(*this, f);
}

void Context::start(int root, bool asks) {
  asks_ = asks;
  asking_ = false;
  returns_ = 0;
  first_returns_ = 0;
  inner_ticks_ = 0;
  aborted_ = false;
  child_status = Status::Idle;
  stack_->clear();
  stack_->push_back(Frame{root});
}

// The entry half of BT.CPP's executeTick: the loop guard and the pre-conditions. Leaves the
// frame at pc 0 when its tick() is to run, or pops it with its return.
void Context::enter(Frame& f) {
  const int n = f.node;
  if (aborted_) {
    stack_->pop_back();
    child_status = Status::Failure;
    return;
  }
  if (++returns_ > Executor::kMaxReturnsPerTick) {
    aborted_ = true;
    Status s = fail(n, "the tick does not terminate (a loop never yields)");
    stack_->pop_back();
    child_status = s;
    return;
  }
  f.prev = status(n);
  f.pc = 0;
  if (auto pre = check_pre(n, f.prev)) finish(*pre);
}

// The exit half of executeTick for the frame on top: post-conditions, the status update, the
// decorator's reset of a completed child, the event.
void Context::finish(Status s) {
  const int n = stack_->back().node;
  stack_->pop_back();
  const Node& nd = node(n);
  const NodeCategory cat = kind_info(nd.kind).category;
  if (is_completed(s)) check_post(n, s);
  if (s != Status::Skipped) set_status(n, s);
  // DecoratorNode::executeTick resets a completed child.
  if ((cat == NodeCategory::Decorator || cat == NodeCategory::SubTree) && nd.child_count == 1) {
    int c = child(n, 0);
    if (is_completed(status(c))) set_status(c, Status::Idle);
  }
  out->events.push_back({n, s});
  Status& returned = out->returned[static_cast<std::size_t>(n)];
  if (returned == Status::Idle) ++first_returns_;
  if (trail) trail->save_return(n, returned);
  returned = s;
  if (n == 0 && !nested_) out->root_ticks.push_back(s);
  child_status = s;
}

// BT.CPP's tickRoot(ONCE_UNLESS_WOKEN_UP): `while (status == RUNNING && wake_up_->waitFor(0))
// status = rootNode()->executeTick();`. A throw (a tick error) ends tickOnce.
bool Context::tick_again() {
  if (!tree->wake_words || nested_ || aborted_ || !out->error.empty()) return false;
  if (child_status != Status::Running || !w[tree->state_words() - 1]) return false;
  blackboard();  // saves the signal in the trail before it is cleared
  w[tree->state_words() - 1] = 0;
  ++inner_ticks_;
  stack_->push_back(Frame{0});
  return true;
}

void Context::advance() {
  do {
    run_frames();
  } while (!asking_ && tick_again());
}

void Context::run_frames() {
  while (!asking_ && !stack_->empty()) {
    Frame& f = stack_->back();
    if (f.pc == Frame::kEnter) {
      enter(f);
      continue;
    }
    const Step step = tick_kind(f);
    switch (step.kind) {
      case Step::Kind::Call:
        stack_->push_back(Frame{step.child});  // invalidates f
        break;
      case Step::Kind::Ask:
        return;
      case Step::Kind::Done:
        finish(step.status == Status::Idle
                   ? fail(f.node, "a node returned IDLE (BT.CPP throws a LogicError)")
                   : step.status);
        break;
    }
  }
}

void Context::halt_node(int n) {
  const Node& nd = node(n);
  catch_while_halting(*this, n);
  if (status(n) == Status::Running && nd.is_leaf()) out->halted.push_back(n);
  reset_children(n);
  halt_memory(*this, n);
  set_status(n, Status::Idle);
  if (nd.post[kOnHalted] >= 0) exec(nd.post[kOnHalted]);
}

Status Context::tick_while_halting(int n) {
  std::vector<Frame> frames{Frame{n}};
  std::vector<Frame>* outer = stack_;
  const Status outer_child = child_status;
  const bool outer_asks = asks_;
  const bool outer_nested = nested_;
  stack_ = &frames;
  asks_ = in->oracle != nullptr;
  nested_ = true;
  for (advance(); asking_; advance()) {
    if (question_.gate) {
      answer_gate(in->oracle->gate_open(question_.node));
    } else {
      answer_leaf(in->oracle->leaf_outcome(question_.node, question_.allowed));
    }
  }
  const Status s = child_status;
  stack_ = outer;
  child_status = outer_child;
  asks_ = outer_asks;
  nested_ = outer_nested;
  return s;
}

void begin_tick(const Tree& t, int action_count, const TickInput& input, TickResult& out) {
  out.root = Status::Idle;
  out.events.clear();
  out.root_ticks.clear();
  out.returned.assign(t.nodes.size(), Status::Idle);
  out.halted.clear();
  out.gated.clear();
  out.executed.clear();
  out.executing.assign(static_cast<std::size_t>(action_count), 0);
  if (input.facts) {
    out.next_facts = *input.facts;
  } else {
    out.next_facts.clear();
  }
  out.error.clear();
  out.error_node = -1;
}

void end_tick(Context& c) {
  c.out->root = c.root_status();
  std::int32_t* bb = c.blackboard();
  for (const auto& p : *c.pending) bb[p.slot] = p.value;
}

}  // namespace detail

Executor::Executor(const Tree& tree, int action_count)
    : tree_(&tree), action_count_(action_count) {}

void Executor::tick(TreeState& state, const TickInput& input, TickResult& out) const {
  const Tree& t = *tree_;
  detail::begin_tick(t, action_count_, input, out);
  if (t.nodes.empty()) return;
  std::vector<detail::PendingVar> pending;
  // The frame buffer is reused across ticks of this thread (no allocation per tick); a tick
  // started from inside an oracle callback gets its own.
  thread_local std::vector<detail::Frame> reused;
  thread_local bool in_use = false;
  std::vector<detail::Frame> own;
  const bool reuse = !in_use;
  std::vector<detail::Frame>& frames = reuse ? reused : own;
  in_use = true;
  struct Release {
    bool reuse;
    ~Release() {
      if (reuse) in_use = false;
    }
  } release{reuse};
  detail::Context c(t, state, input, out, frames);
  c.pending = &pending;
  c.start(0, input.oracle != nullptr);
  for (c.advance(); c.asking(); c.advance()) {
    const detail::Question& q = c.question();
    if (q.gate) {
      c.answer_gate(input.oracle->gate_open(q.node));
    } else {
      c.answer_leaf(input.oracle->leaf_outcome(q.node, q.allowed));
    }
  }
  detail::end_tick(c);
}

TreeState Executor::step(const TreeState& state, const TickInput& input, TickResult& out) const {
  TreeState next = state;
  tick(next, input, out);
  return next;
}

void Executor::halt_all(TreeState& state, Oracle* oracle) const {
  if (tree_->nodes.empty()) return;
  TickResult scratch;
  scratch.returned.assign(tree_->nodes.size(), Status::Idle);
  TickInput none;
  none.oracle = oracle;
  std::vector<detail::Frame> frames;        // halting pushes no frame on this stack
  std::vector<detail::PendingVar> pending;  // a catch child ticked while halting may succeed
  detail::Context c(*tree_, state, none, scratch, frames);
  c.pending = &pending;
  c.reset(0);
  std::int32_t* bb = c.blackboard();
  for (const auto& p : pending) bb[p.slot] = p.value;
}

}  // namespace pdbt::bt
