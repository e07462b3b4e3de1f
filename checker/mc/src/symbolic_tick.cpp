// The symbolic tick: term constructors, word widths, BT.CPP's executeTick / haltNode wrappers,
// scripts and leaves (mirrors bt/src/executor.cpp, leaves.cpp and script.cpp).
#include <algorithm>
#include <bit>
#include <functional>

#include "symbolic_encoder.hpp"

namespace pdbt::mc::symbolic {

using bt::NodeKind;
using bt::Status;

// --- Terms --------------------------------------------------------------------------------

Expr Terms::bv(std::int64_t value, unsigned width) const {
  std::uint64_t mask = width >= 64 ? ~0ull : (1ull << width) - 1;
  return ctx_.bv_val(static_cast<std::uint64_t>(value) & mask, width);
}

bool Terms::numeral(const Expr& e, std::uint64_t& value) {
  return e.is_numeral() && e.is_numeral_u64(value);
}

Expr Terms::conj(const Expr& a, const Expr& b) const {
  if (a.is_false() || b.is_false()) return truth(false);
  if (a.is_true()) return b;
  if (b.is_true() || z3::eq(a, b)) return a;
  return a && b;
}

Expr Terms::disj(const Expr& a, const Expr& b) const {
  if (a.is_true() || b.is_true()) return truth(true);
  if (a.is_false()) return b;
  if (b.is_false() || z3::eq(a, b)) return a;
  return a || b;
}

Expr Terms::neg(const Expr& a) const {
  if (a.is_true()) return truth(false);
  if (a.is_false()) return truth(true);
  if (a.is_app() && a.decl().decl_kind() == Z3_OP_NOT) return a.arg(0);
  return !a;
}

Expr Terms::ite(const Expr& c, const Expr& a, const Expr& b) const {
  if (c.is_true() || z3::eq(a, b)) return a;
  if (c.is_false()) return b;
  if (a.is_bool()) {
    if (a.is_true()) return disj(c, b);
    if (a.is_false()) return conj(neg(c), b);
    if (b.is_true()) return disj(neg(c), a);
    if (b.is_false()) return conj(c, a);
  }
  return z3::ite(c, a, b);
}

namespace {
bool is_ite(const Expr& e) {
  return e.is_app() && e.decl().decl_kind() == Z3_OP_ITE;
}
// eq(ite(c, x, y), k) = ite(c, x == k, y == k), a few levels deep: status chains fold.
Expr eq_depth(const Terms& t, const Expr& a, const Expr& b, int depth) {
  std::uint64_t x = 0, y = 0;
  if (z3::eq(a, b)) return t.truth(true);
  if (Terms::numeral(a, x) && Terms::numeral(b, y)) return t.truth(x == y);
  if (a.is_bool() && (a.is_true() || a.is_false()) && (b.is_true() || b.is_false()))
    return t.truth(a.is_true() == b.is_true());
  if (depth > 0 && b.is_numeral() && is_ite(a))
    return t.ite(a.arg(0), eq_depth(t, a.arg(1), b, depth - 1),
                 eq_depth(t, a.arg(2), b, depth - 1));
  if (depth > 0 && a.is_numeral() && is_ite(b)) return eq_depth(t, b, a, depth);
  return a == b;
}
}  // namespace

Expr Terms::eq(const Expr& a, const Expr& b) const {
  return eq_depth(*this, a, b, 6);
}

Expr Terms::fold(const Expr& e) const {
  if (!e.is_app()) return e;
  for (unsigned i = 0; i < e.num_args(); ++i) {
    Expr a = e.arg(i);
    if (!a.is_numeral() && !a.is_true() && !a.is_false()) return e;
  }
  return e.simplify();
}

Expr Terms::zext32(const Expr& v) const {
  unsigned width = v.get_sort().bv_size();
  if (width == 32) return v;
  std::uint64_t x = 0;
  if (numeral(v, x)) return bv(static_cast<std::int64_t>(x), 32);
  return z3::zext(v, 32 - width);
}

Expr Terms::narrow(const Expr& v32, unsigned width) const {
  if (width == 32) return v32;
  std::uint64_t x = 0;
  if (numeral(v32, x)) return bv(static_cast<std::int64_t>(x), width);
  return v32.extract(width - 1, 0);
}

// --- Word widths ---------------------------------------------------------------------------

unsigned bits_for(std::int64_t max_value) {
  if (max_value <= 1) return 1;
  return std::min(32u,
                  static_cast<unsigned>(std::bit_width(static_cast<std::uint64_t>(max_value))));
}

std::vector<std::int64_t> word_maxima(const bt::Tree& tree) {
  std::vector<std::int64_t> maxima(tree.state_words(), -1);
  std::fill(maxima.begin(), maxima.begin() + tree.status_words, 3);  // SKIPPED is never stored
  for (const bt::Node& n : tree.nodes) {
    auto m = bt::memory_maxima(n);
    for (std::size_t j = 0; j < m.size(); ++j) {
      auto word = static_cast<std::size_t>(n.memory) + j;
      if (word < maxima.size()) maxima[word] = m[j];
    }
  }
  if (tree.wake_words) maxima.back() = 1;  // the pending wake-up signal
  return maxima;
}

std::vector<unsigned> word_widths(const bt::Tree& tree, std::string& unsupported) {
  std::vector<unsigned> widths(tree.state_words(), 32);
  std::fill(widths.begin(), widths.begin() + tree.status_words, 3u);
  int offset = 0;
  for (const bt::Node& n : tree.nodes) {
    auto maxima = bt::memory_maxima(n);
    if (!maxima.empty() && n.memory != tree.status_words + offset) {
      unsupported = "the memory layout of node '" + n.path +
                    "' is not the one pdbt's symbolic "
                    "engine knows";
      return widths;
    }
    for (std::size_t j = 0; j < maxima.size(); ++j) {
      widths[static_cast<std::size_t>(tree.status_words + offset) + j] =
          maxima[j] < 0 ? 32u : bits_for(maxima[j]);
    }
    offset += static_cast<int>(maxima.size());
  }
  if (offset != tree.memory_words && unsupported.empty())
    unsupported = "the tree's memory layout is not the one pdbt's symbolic engine knows";
  if (tree.wake_words) widths.back() = 1;  // the pending wake-up signal
  return widths;
}

namespace {
// The symbolic engines' refusal of the first script of a tree, located at its node.
std::string script_refusal(const bt::Tree& tree) {
  if (tree.scripts.empty()) return {};
  const bt::Script& s = tree.scripts.front();
  std::string at = s.location.file + ":" + std::to_string(s.location.line) + ":" +
                   std::to_string(s.location.column);
  std::string node = s.owner >= 0 ? " of '" + tree.nodes[std::size_t(s.owner)].path + "'" : "";
  return at + ": script '" + s.text + "'" + node +
         ": the symbolic engine does not encode BT.CPP's typed script values (real "
         "arithmetic, 64-bit integers, entry types and script errors); use --engine explicit";
}

// The symbolic engines' refusal of a Repeat, RetryUntilSuccessful or RunOnce whose count or
// then_skip names a blackboard entry, located at the node.
std::string port_refusal(const bt::Node& n) {
  return n.location.file + ":" + std::to_string(n.location.line) + ":" +
         std::to_string(n.location.column) + ": node kind " + bt::kind_info(n.kind).name + " ('" +
         n.path +
         "') reads its parameter from the blackboard on every tick; the symbolic engine encodes "
         "literal parameters only; use --engine explicit";
}

// The symbolic engines' refusal of a node whose kind they do not encode, located at the node.
std::string kind_refusal(const bt::Node& n) {
  std::string at = n.location.file + ":" + std::to_string(n.location.line) + ":" +
                   std::to_string(n.location.column) + ": ";
  std::string why = " has no symbolic encoding";
  if (bt::is_queue_loop(n.kind))
    why =
        ": its queue elements are BT.CPP typed values (integers, reals, strings from a queue "
        "that may be read from the blackboard) that the symbolic engine does not encode";
  if (bt::watches_entry(n.kind))
    why =
        ": it compares a blackboard entry's count of writes (BT.CPP's Entry::sequence_id), a "
        "counter without bound that the symbolic engine does not encode";
  if (n.kind == NodeKind::UnsetBlackboard)
    why =
        ": it removes a blackboard entry; the symbolic engine does not encode entries that "
        "may not exist";
  return at + "node kind " + bt::kind_info(n.kind).name + " ('" + n.path + "')" + why +
         "; use --engine explicit";
}
}  // namespace

// --- Encoder ---------------------------------------------------------------------------------

namespace {
// The kinds this encoder mirrors. A kind added to bt::NodeKind fails to compile here until it is
// either encoded (true) or refused (false: the engine answers `unknown`), never guessed.
bool encodable(NodeKind kind) {
  switch (kind) {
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
    case NodeKind::RateController:
    case NodeKind::DistanceController:
    case NodeKind::SpeedController:
    case NodeKind::GoalUpdatedController:
    case NodeKind::GoalUpdater:
    case NodeKind::PathLongerOnApproach:
    case NodeKind::SingleTrigger:
    case NodeKind::BlackboardCheck:
    case NodeKind::AlwaysSuccess:
    case NodeKind::AlwaysFailure:
    case NodeKind::Script:
    case NodeKind::ScriptCondition:
    case NodeKind::SetBlackboard:
    case NodeKind::Sleep:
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
      return true;
    case NodeKind::LoopInt:
    case NodeKind::LoopDouble:
    case NodeKind::LoopString:
    case NodeKind::LoopBool:
    case NodeKind::SkipUnlessUpdated:
    case NodeKind::WaitValueUpdate:
    case NodeKind::WasEntryUpdated:
    case NodeKind::UnsetBlackboard:
      return false;  // refused with a located error (kind_refusal)
  }
  return false;
}
}  // namespace

TickEncoder::TickEncoder(z3::context& ctx, const bt::Tree& tree, int atom_count, int action_count,
                         const Deadline& deadline)
    : ctx_(ctx),
      t_(ctx),
      tree_(tree),
      atom_count_(atom_count),
      action_count_(action_count),
      error_(ctx.bool_val(false)) {
  deadline_ = deadline;
  widths_ = word_widths(tree, unsupported_);
  if (unsupported_.empty()) unsupported_ = script_refusal(tree);
  for (const bt::Node& n : tree.nodes) {
    if (!unsupported_.empty()) break;
    if (!encodable(n.kind)) {
      unsupported_ = kind_refusal(n);
      break;
    }
    if (n.kind == NodeKind::TryCatch && n.params[0]) {
      unsupported_ = "node kind TryCatch ('" + n.path +
                     "') with catch_on_halt=\"true\" ticks its catch child while halting; the "
                     "symbolic engines do not encode it; use --engine explicit";
      break;
    }
    bool loop = n.kind == NodeKind::Repeat || n.kind == NodeKind::RetryUntilSuccessful;
    if ((loop || n.kind == NodeKind::RunOnce) && n.params[1] > 0) {
      unsupported_ = port_refusal(n);
      break;
    }
    // BTCPP_format 3 loops do not yield: a whole loop runs inside one tick. Unrolled when short.
    if (loop && n.child_count == 1 && tree.format < 4 && (n.params[0] < 0 || n.params[0] > 16)) {
      unsupported_ = "node kind " + std::string(bt::kind_info(n.kind).name) + " ('" + n.path +
                     "') with " + std::to_string(n.params[0]) +
                     " cycles in a BTCPP_format 3 tree loops inside one tick; the symbolic "
                     "engines unroll at most 16 cycles";
    }
  }
  if (unsupported_.empty() && tree.wake_words) unsupported_ = bound_inner_ticks();
}

void TickEncoder::set_status(int n, const Expr& s, const Expr& g) {
  auto i = static_cast<std::size_t>(n);
  w_[i] = t_.ite(g, s, w_[i]);
}

Expr TickEncoder::get(std::size_t word) const {
  return t_.zext32(w_[word]);
}

void TickEncoder::put(std::size_t word, const Expr& v32, const Expr& g) {
  w_[word] = t_.ite(g, t_.narrow(v32, widths_[word]), w_[word]);
}

Expr TickEncoder::mem(int n, int j) const {
  return get(mem_index(n, j));
}

void TickEncoder::set_mem(int n, int j, const Expr& v32, const Expr& g) {
  put(mem_index(n, j), v32, g);
}

void TickEncoder::begin(const TickInputs& in, const std::string& prefix) {
  prefix_ = prefix;
  in_ = &in;
  w_ = in.words;
  const std::size_t nodes = tree_.nodes.size();
  returned_.assign(nodes, status(Status::Idle));
  executing_.assign(static_cast<std::size_t>(action_count_), t_.truth(false));
  next_facts_ = in.facts;
  error_ = t_.truth(false);
  pending_.clear();
  domain_.clear();
  oracle_.clear();
  instances_.assign(nodes, 0);
  reticking_ = false;
  wakes_.clear();
  number_set_.clear();
  number_value_.clear();
  for (const bt::Node& n : tree_.nodes) {
    for (const bt::NumberSet& s : n.leaf.sets) {
      const auto number = static_cast<std::size_t>(s.number);
      if (number >= number_set_.size()) {
        number_set_.resize(number + 1, t_.truth(false));
        number_value_.resize(number + 1, i32(0));
      }
    }
  }
}

TickOutputs TickEncoder::encode(const TickInputs& in, const std::string& prefix) {
  begin(in, prefix);
  TickOutputs out(ctx_);
  out.root = status(Status::Idle);
  if (!tree_.nodes.empty()) out.root = tick_root();
  for (const PendingVar& p : pending_) put(bb_index(p.slot), p.value, p.guard);
  out.words = w_;
  out.returned = returned_;
  out.executing = executing_;
  out.next_facts = next_facts_;
  out.error = error_;
  out.domain = domain_;
  out.oracle = oracle_;
  out.number_set = number_set_;
  out.number_value = number_value_;
  in_ = nullptr;
  return out;
}

// --- executeTick / haltNode ------------------------------------------------------------------

Expr TickEncoder::execute(int n, const Expr& g) {
  if (g.is_false()) return status(Status::Failure);  // never reached: any value will do
  check_time();
  Expr prev = st(n);
  Expr decided = t_.truth(false);
  Expr pre = check_pre(n, prev, g, decided);
  Expr tick_guard = t_.conj(g, t_.neg(decided));
  Expr s = tick_kind(n, prev, tick_guard);
  Expr idle = is(s, Status::Idle);
  fail(t_.conj(tick_guard, idle));  // a node returned IDLE: BT.CPP throws
  s = t_.ite(idle, status(Status::Failure), s);
  s = t_.ite(decided, pre, s);
  check_post(n, s, g);
  set_status(n, s, t_.conj(g, t_.neg(is(s, Status::Skipped))));
  const bt::Node& nd = node(n);
  auto cat = bt::kind_info(nd.kind).category;
  if ((cat == bt::NodeCategory::Decorator || cat == bt::NodeCategory::SubTree) &&
      nd.child_count == 1) {
    int c = child(n, 0);
    set_status(c, Status::Idle, t_.conj(g, completed(st(c))));
  }
  auto i = static_cast<std::size_t>(n);
  returned_[i] = t_.ite(g, s, returned_[i]);
  record_sets(n, s, g);
  return s;
}

void TickEncoder::record_sets(int n, const Expr& s, const Expr& g) {
  const auto& sets = node(n).leaf.sets;
  if (sets.empty()) return;
  const Expr success = t_.conj(g, is(s, Status::Success));
  for (const bt::NumberSet& set : sets) {  // in tick order: the last SUCCESS's value stays
    const auto number = static_cast<std::size_t>(set.number);
    number_set_[number] = t_.disj(number_set_[number], success);
    number_value_[number] = t_.ite(success, i32(set.value.floor()), number_value_[number]);
  }
}

Expr TickEncoder::check_pre(int n, const Expr& prev, const Expr& g, Expr& decided) {
  Expr result = status(Status::Failure);
  const auto& pre = node(n).pre;
  const Expr idle_like = t_.disj(is(prev, Status::Idle), is(prev, Status::Skipped));
  const Expr running = is(prev, Status::Running);
  for (int i = 0; i < 4; ++i) {
    int script = pre[static_cast<std::size_t>(i)];
    if (script < 0) continue;
    Expr open = t_.conj(g, t_.neg(decided));
    Expr checked = t_.conj(open, idle_like);
    Expr while_running = i == bt::kWhile ? t_.conj(open, running) : t_.truth(false);
    Expr holds = t_.neg(t_.eq(run_script(script, t_.disj(checked, while_running)), i32(0)));
    Expr fires = t_.truth(false);
    Status outcome = Status::Skipped;
    switch (i) {
      case bt::kFailureIf:
        fires = t_.conj(checked, holds);
        outcome = Status::Failure;
        break;
      case bt::kSuccessIf:
        fires = t_.conj(checked, holds);
        outcome = Status::Success;
        break;
      case bt::kSkipIf:
        fires = t_.conj(checked, holds);
        break;
      default: {
        fires = t_.conj(checked, t_.neg(holds));
        Expr halts = t_.conj(while_running, t_.neg(holds));
        halt_node(n, halts);
        fires = t_.disj(fires, halts);
      }
    }
    ret(result, fires, status(outcome));
    decided = t_.disj(decided, fires);
  }
  return result;
}

void TickEncoder::check_post(int n, const Expr& s, const Expr& g) {
  const auto& post = node(n).post;
  if (post[bt::kOnSuccess] >= 0)
    run_script(post[bt::kOnSuccess], t_.conj(g, is(s, Status::Success)));
  if (post[bt::kOnFailure] >= 0)
    run_script(post[bt::kOnFailure], t_.conj(g, is(s, Status::Failure)));
  if (post[bt::kPost] >= 0) run_script(post[bt::kPost], t_.conj(g, completed(s)));
}

Expr TickEncoder::tick_kind(int n, const Expr& prev, const Expr& g) {
  if (g.is_false()) return status(Status::Failure);
  switch (bt::kind_info(node(n).kind).category) {
    case bt::NodeCategory::Control:
      return node(n).kind == NodeKind::OpaqueControl ? tick_leaf(n, prev, g)
                                                     : tick_control(n, prev, g);
    case bt::NodeCategory::Decorator:
    case bt::NodeCategory::SubTree:
      return node(n).child_count == 0 ? tick_leaf(n, prev, g) : tick_decorator(n, prev, g);
    case bt::NodeCategory::Action:
    case bt::NodeCategory::Condition:
      break;
  }
  return tick_leaf(n, prev, g);
}

void TickEncoder::halt_node(int n, const Expr& g) {
  if (g.is_false()) return;
  check_time();
  reset_children(n, g);
  halt_memory(n, g);
  set_status(n, Status::Idle, g);
  const bt::Node& nd = node(n);
  if (nd.post[bt::kOnHalted] >= 0) run_script(nd.post[bt::kOnHalted], g);
}

void TickEncoder::reset(int n, const Expr& g) {
  if (g.is_false()) return;
  halt_node(n, t_.conj(g, is(st(n), Status::Running)));
  set_status(n, Status::Idle, g);
}

void TickEncoder::reset_children(int n, const Expr& g) {
  reset_children_from(n, 0, g);
}

void TickEncoder::reset_children_from(int n, int first, const Expr& g) {
  if (g.is_false()) return;
  for (int i = first; i < node(n).child_count; ++i) reset(child(n, i), g);
}

void TickEncoder::halt_memory(int n, const Expr& g) {
  const bt::Node& nd = node(n);
  if (!bt::halt_clears_memory(nd.kind)) return;
  for (std::size_t j = 0; j < bt::memory_maxima(nd).size(); ++j)
    set_mem(n, static_cast<int>(j), 0, g);
}

// --- Oracle questions ------------------------------------------------------------------------

// Every place in the unrolled tick where a node asks gets a variable of its own. A place runs at
// most once per tick, so the answers stay independent, as the executor's are; choosing the
// variable by the node's ask count instead would cost a multiplexer and a counter per question.
Expr TickEncoder::question(OracleVar v, const Expr& g) {
  v.asked = g;
  oracle_.push_back(v);
  return v.var;
}

Expr TickEncoder::leaf_outcome(int n, std::uint8_t allowed, const Expr& g) {
  OracleVar v(ctx_);
  v.node = n;
  v.occurrence = instances_[static_cast<std::size_t>(n)]++;
  v.allowed = allowed;
  std::string name = prefix_ + "leaf" + std::to_string(n) + "_" + std::to_string(v.occurrence);
  v.var = ctx_.bv_const(name.c_str(), 3);
  Expr in_domain = t_.truth(false);
  for (Status s : {Status::Running, Status::Success, Status::Failure}) {
    if (bt::contains(allowed, s)) in_domain = t_.disj(in_domain, v.var == status(s));
  }
  domain_.push_back(in_domain);
  return question(v, g);
}

Expr TickEncoder::gate_open(int n, const Expr& g) {
  OracleVar v(ctx_);
  v.node = n;
  v.occurrence = instances_[static_cast<std::size_t>(n)]++;
  v.gate = true;
  std::string name = prefix_ + "gate" + std::to_string(n) + "_" + std::to_string(v.occurrence);
  v.var = ctx_.bool_const(name.c_str());
  return question(v, g);
}

// --- Scripts ---------------------------------------------------------------------------------

// Trees with scripts are refused when the encoder is made (script_refusal): BT.CPP's typed
// script values (doubles, 64-bit integers, entry types and their throws) have no encoding
// here, so no script is ever encoded and no tick reaches this.
Expr TickEncoder::run_script(int, const Expr&) {
  return i32(0);
}

// --- Leaves ----------------------------------------------------------------------------------

Expr TickEncoder::bound_leaf(int n, const Expr& prev, const Expr& g) {
  const bt::LeafBehavior& leaf = node(n).leaf;
  const auto action = static_cast<std::size_t>(leaf.performs);
  const bool acts = leaf.performs >= 0 && leaf.performs < action_count_;
  Expr blocked = t_.truth(false);
  if (acts && leaf.gated) {
    blocked = t_.conj(g, in_->blocked[action]);
    halt_node(n, t_.conj(blocked, is(prev, Status::Running)));
  }
  Expr go = t_.conj(g, t_.neg(blocked));
  Expr s = status(Status::Failure);
  if (leaf.reads >= 0) {
    if (leaf.reads < atom_count_)
      s = t_.ite(in_->facts[static_cast<std::size_t>(leaf.reads)], status(Status::Success),
                 status(Status::Failure));
  } else if (leaf.outcomes == bt::mask_of(Status::Running)) {
    s = status(Status::Running);
  } else if (leaf.outcomes == bt::mask_of(Status::Success)) {
    s = status(Status::Success);
  } else if (leaf.outcomes == bt::mask_of(Status::Failure)) {
    s = status(Status::Failure);
  } else if (!go.is_false()) {
    s = leaf_outcome(n, leaf.outcomes, go);
  }
  if (acts) {
    Expr runs = t_.conj(go, t_.disj(is(s, Status::Running), is(s, Status::Success)));
    executing_[action] = t_.disj(executing_[action], runs);
  }
  Expr succeeded = t_.conj(go, is(s, Status::Success));
  for (const bt::Effect& e : leaf.effects) {
    if (e.target == bt::Effect::Atom) {
      if (e.index >= 0 && e.index < atom_count_) {
        auto a = static_cast<std::size_t>(e.index);
        next_facts_[a] = t_.ite(succeeded, t_.truth(e.value != 0), next_facts_[a]);
      }
    } else {
      pending_.push_back({e.index, i32(e.value), succeeded});
    }
  }
  return t_.ite(blocked, status(Status::Failure), s);
}

Expr TickEncoder::tick_sleep(int n, const Expr& g) {
  const int ticks = node(n).params[0];
  Expr fired = advance_timer(n, ticks, g);
  if (ticks > 0) wake_up(n, t_.conj(g, fired));  // sleep_node.cpp's timer callback
  Expr waiting = t_.fold(mem(n, 1) < i32(ticks));
  set_mem(n, 0, 0, t_.conj(g, t_.neg(waiting)));
  return t_.ite(waiting, status(Status::Running), status(Status::Success));
}

Expr TickEncoder::tick_leaf(int n, const Expr& prev, const Expr& g) {
  const bt::Node& nd = node(n);
  switch (nd.kind) {
    case NodeKind::AlwaysSuccess:
      return status(Status::Success);
    case NodeKind::AlwaysFailure:
      return status(Status::Failure);
    case NodeKind::Script:
      if (nd.params[0] >= 0) run_script(nd.params[0], g);
      return status(Status::Success);
    case NodeKind::ScriptCondition:
      if (nd.params[0] < 0) return status(Status::Failure);
      return t_.ite(t_.eq(run_script(nd.params[0], g), i32(0)), status(Status::Failure),
                    status(Status::Success));
    case NodeKind::SetBlackboard: {
      Expr value = nd.params[1] ? get(bb_index(nd.params[2])) : i32(nd.params[2]);
      put(bb_index(nd.params[0]), value, g);
      return status(Status::Success);
    }
    case NodeKind::Sleep:
      return tick_sleep(n, g);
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
  return bound_leaf(n, prev, g);
}

}  // namespace pdbt::mc::symbolic
