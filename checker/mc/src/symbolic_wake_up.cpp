// Tick mode once, symbolically: BT.CPP's tickOnce re-ticks the root at once while it returns
// RUNNING with a wake-up signal pending (mirrors Context::advance / tick_again in
// bt/src/executor.cpp). The inner executeTicks are unrolled inside the step, on the step's
// input, so one step stays one tick of the mission; how many to unroll is proved by Z3 once per
// tree, from any state.
#include <algorithm>

#include "symbolic_encoder.hpp"
#include "symbolic_watch.hpp"
#include "wake_up_bound.hpp"

namespace pdbt::mc {
namespace symbolic {

using bt::Status;

namespace {
// Each query's own limit; within a verification's deadline, at most the time left of it.
constexpr unsigned kBoundTimeoutMs = 10000;

unsigned query_timeout_ms(const Deadline& deadline) {
  const std::int64_t left = deadline.remaining_ms();
  if (left < 0) return kBoundTimeoutMs;
  return static_cast<unsigned>(std::clamp<std::int64_t>(left, 1, kBoundTimeoutMs));
}

std::string located(const bt::Node& n) {
  return n.location.file + ":" + std::to_string(n.location.line) + ":" +
         std::to_string(n.location.column) + ": ";
}
}  // namespace

void TickEncoder::wake_up(int n, const Expr& g) {
  if (!tree_.wake_words || g.is_false()) return;
  w_.back() = t_.ite(g, t_.bv(1, 1), w_.back());
  wakes_.push_back({n, g});
}

Expr TickEncoder::ticks_again(const Expr& root) const {
  if (!tree_.wake_words) return t_.truth(false);
  Expr pending = t_.eq(w_.back(), t_.bv(1, 1));
  return t_.conj(t_.conj(is(root, Status::Running), pending), t_.neg(error_));
}

Expr TickEncoder::tick_root_again(const Expr& root, const Expr& go) {
  w_.back() = t_.ite(go, t_.bv(0, 1), w_.back());
  reticking_ = true;
  Expr s = execute(0, go);
  reticking_ = false;
  return t_.ite(go, s, root);
}

Expr TickEncoder::tick_root() {
  Expr root = execute(0, t_.truth(true));
  Expr go = t_.truth(true);
  for (int k = 0; k < inner_bound_; ++k) {
    go = t_.conj(go, ticks_again(root));
    if (go.is_false()) break;
    root = tick_root_again(root, go);
  }
  return root;
}

// The deadline may pass while the bound is proved (a wide tree's queries take seconds each):
// what is undecided is then timed out, as when it passes later, rather than refused.
std::string TickEncoder::bound_inner_ticks() {
  try {
    return prove_inner_tick_bound();
  } catch (const OutOfTime&) {
    bound_query_stopped_ = true;
    in_ = nullptr;
  }
  return deadline_.timed_out(0);
}

// Unrolls inner ticks from free state words (statuses within IDLE..FAILURE, the only ones
// stored), facts, gates and oracle answers until Z3 shows that one more is impossible: every
// reachable state is among those, so no reachable tick ticks the root more often. The bound is
// searched by doubling, then bisection (each query is on a fresh QF_BV solver: bit-blasting
// decides these far faster than the incremental core). A tree whose inner ticks are not
// bounded that way (a Repeat num_cycles="-1" over a child that succeeds at once loops forever
// in BT.CPP) is refused, naming a node that emitted the last signal.
std::string TickEncoder::prove_inner_tick_bound() {
  TickInputs in;
  z3::expr_vector states(ctx_);
  for (std::size_t i = 0; i < tree_.state_words(); ++i) {
    in.words.push_back(ctx_.bv_const(("wake_w" + std::to_string(i)).c_str(), widths_[i]));
    if (i < static_cast<std::size_t>(tree_.status_words))
      states.push_back(z3::ule(in.words.back(), status(Status::Failure)));
  }
  for (int a = 0; a < atom_count_; ++a)
    in.facts.push_back(ctx_.bool_const(("wake_f" + std::to_string(a)).c_str()));
  for (int x = 0; x < action_count_; ++x)
    in.blocked.push_back(ctx_.bool_const(("wake_b" + std::to_string(x)).c_str()));
  begin(in, "wake_");
  std::vector<Expr> again;         // again[k]: tickOnce ticks the root a (k+1)-th time again
  std::vector<std::size_t> marks;  // the signals of inner tick k start at wakes_[marks[k]]
  marks.push_back(0);
  Expr root = execute(0, t_.truth(true));
  again.push_back(ticks_again(root));
  z3::model model(ctx_);
  auto check = [&](int k, bool keep_model) {
    while (again.size() <= static_cast<std::size_t>(k)) {
      marks.push_back(wakes_.size());
      root = tick_root_again(root, again.back());
      again.push_back(t_.conj(again.back(), ticks_again(root)));
    }
    const Expr& more = again[static_cast<std::size_t>(k)];
    if (more.is_false()) return z3::unsat;
    check_time();
    z3::solver once(ctx_, "QF_BV");
    z3::params params(ctx_);
    params.set("timeout", query_timeout_ms(deadline_));
    once.set(params);
    once.add(states);
    for (const Expr& d : domain_) once.add(d);
    once.add(more);
    z3::check_result r = z3::unknown;
    {
      Z3Watch watch(ctx_, deadline_);  // the interrupt (a portfolio's stop), or the deadline
      r = once.check();
    }
    if (r == z3::unknown) bound_query_stopped_ = true;
    check_time();  // stopped by the deadline: timed out, not refused
    if (r == z3::sat && keep_model) model = once.get_model();
    return r;
  };
  int sat_at = -1, unsat_at = -1;
  z3::check_result last = z3::sat;
  for (int k : {0, 1, 2, 4, 8, kMaxInnerTicks}) {
    last = check(k, k == kMaxInnerTicks);
    if (last == z3::unsat) {
      unsat_at = k;
      break;
    }
    if (last == z3::unknown) break;
    sat_at = k;
  }
  while (unsat_at >= 0 && unsat_at - sat_at > 1) {
    const int mid = (sat_at + unsat_at) / 2;
    (check(mid, false) == z3::unsat ? unsat_at : sat_at) = mid;
  }
  in_ = nullptr;
  if (unsat_at >= 0) {
    inner_bound_ = unsat_at;
    return {};
  }
  int emitter = bt::wake_up_emitter(tree_);
  for (std::size_t i = marks.back(); last == z3::sat && i < wakes_.size(); ++i) {
    if (model.eval(wakes_[i].guard, true).is_true()) {
      emitter = wakes_[i].node;
      break;
    }
  }
  return unbounded_refusal(node(emitter), last == z3::sat);
}

std::string TickEncoder::unbounded_refusal(const bt::Node& n, bool more) {
  const std::string max = std::to_string(kMaxInnerTicks);
  unbounded_emitter_ = static_cast<int>(&n - tree_.nodes.data());
  unbounded_why_ = more ? "tickOnce may tick the root again more than " + max +
                              " times in one tick (or without end)"
                        : "Z3 could not bound within " + std::to_string(kBoundTimeoutMs / 1000) +
                              " s how often tickOnce ticks the root again in one tick";
  return located(n) + "tick mode once: node kind " + bt::kind_info(n.kind).name + " ('" + n.path +
         "') emits BT.CPP's wake-up signal; " + unbounded_why_ +
         "; the symbolic engines (bmc, kind) unroll inner ticks only up to a bound proved for the "
         "tree (at most " +
         max + "); use --engine explicit or --tick-mode exactly_once";
}

}  // namespace symbolic

InnerTickBound inner_tick_bound(const bt::Tree& tree, int atom_count, int action_count) {
  InnerTickBound bound;
  if (!tree.wake_words) return bound;
  z3::context ctx;
  symbolic::TickEncoder encoder(ctx, tree, atom_count, action_count);
  if (encoder.unsupported().empty()) {
    bound.inner_ticks = encoder.inner_ticks();
  } else if (encoder.unbounded_emitter() >= 0) {
    bound.node = encoder.unbounded_emitter();
    bound.why = encoder.unbounded_why();
  } else {
    bound.node = bt::wake_up_emitter(tree);
    bound.why = "the inner ticks are bounded with the Z3 encoding, which refuses the tree: " +
                encoder.unsupported();
  }
  return bound;
}

}  // namespace pdbt::mc
