// BMC and k-induction over the unrolled transition system (symbolic.hpp).
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "pdbt/mc/symbolic.hpp"
#include "symbolic_pdr.hpp"
#include "symbolic_trace.hpp"
#include "symbolic_unroll.hpp"
#include "symbolic_watch.hpp"

namespace pdbt::mc {

const char* to_string(SymbolicEngine engine) {
  switch (engine) {
    case SymbolicEngine::Bmc:
      return "bmc";
    case SymbolicEngine::Kind:
      return "kind";
    case SymbolicEngine::Pdr:
      return "pdr";
  }
  return "bmc";
}

namespace {

using symbolic::Expr;
using Clock = std::chrono::steady_clock;

bool finds_witness(const bt::Property& p) {
  return p.form == bt::PropertyForm::Reachable;
}

class Engine {
 public:
  Engine(const McModel& model, const SymbolicOptions& options)
      : model_(model),
        options_(options),
        encoder_(ctx_, *model.spec().tree, static_cast<int>(model.spec().policies->atoms.size()),
                 static_cast<int>(model.spec().policies->actions.size()), options.deadline),
        base_solver_(ctx_),
        step_solver_(ctx_),
        start_(Clock::now()) {
    const auto& props = model.spec().properties->properties;
    result_.properties.resize(props.size());
    for (std::size_t i = 0; i < props.size(); ++i) result_.properties[i].name = props[i].name;
    decided_.assign(props.size(), false);
    result_.stats.engine = to_string(options.engine);
    encoder_.stop_at(time_limit());
  }

  McResult run();
  /// A query was stopped by the time budget or an interrupt.
  bool stopped_early() const { return timed_out_; }

 private:
  /// The deadline and the budget of timeout_ms from the start, whichever comes first.
  Deadline time_limit() const;
  void run_to_depth(int& depth, bool& complete);
  // The answer of one query within the remaining time budget.
  z3::check_result check(z3::solver& s, const std::vector<Expr>& assumptions);
  void decide_by_trace(symbolic::Unrolling& u, std::size_t p, const z3::model& m);
  bool base_tick(symbolic::Unrolling& base, int tick);
  void step_check(symbolic::Unrolling& step, int k);
  /// Calls options_.progress with `depth` when a second has passed since the last call.
  void report_progress(int depth);
  std::vector<int> houdini();
  void finish(int depth, bool complete);
  bool all_decided() const {
    for (bool d : decided_) {
      if (!d) return false;
    }
    return true;
  }
  void give_up(const std::string& message) {
    for (std::size_t p = 0; p < decided_.size(); ++p) {
      if (decided_[p]) continue;
      result_.properties[p].verdict = Verdict::Unknown;
      result_.properties[p].message = message;
      decided_[p] = true;
    }
  }

  const McModel& model_;
  SymbolicOptions options_;
  z3::context ctx_;
  symbolic::TickEncoder encoder_;
  z3::solver base_solver_;
  z3::solver step_solver_;
  Clock::time_point start_;
  McResult result_;
  std::vector<bool> decided_;
  bool timed_out_ = false;
  /// The deadline passed (between depths: a query may not have noticed).
  bool out_of_time() {
    if (options_.deadline.passed()) timed_out_ = true;
    return timed_out_;
  }
  std::map<Z3_solver, std::int64_t> timeouts_;  // per solver: the timeout last set (ms)
  Clock::time_point last_progress_ = Clock::now();
};

Deadline Engine::time_limit() const {
  Deadline limit = options_.deadline;
  if (options_.timeout_ms > 0) {
    auto budget = start_ + std::chrono::milliseconds(options_.timeout_ms);
    if (!limit.at || budget < *limit.at) limit.at = budget;
  }
  return limit;
}

z3::check_result Engine::check(z3::solver& s, const std::vector<Expr>& assumptions) {
  std::int64_t left = time_limit().remaining_ms();
  if (left >= 0) {
    if (left <= 0) {
      timed_out_ = true;
      return z3::unknown;
    }
    // Setting solver parameters is costly (a global registry); refresh the per-check timeout
    // only when the budget left has shrunk well below the value last set.
    std::int64_t& last = timeouts_[static_cast<Z3_solver>(s)];
    if (last == 0 || left < last * 3 / 4) {
      z3::params params(ctx_);
      params.set("timeout", static_cast<unsigned>(left));
      s.set(params);
      last = left;
    }
  }
  z3::expr_vector v(ctx_);
  for (const Expr& a : assumptions) v.push_back(a);
  z3::check_result r = z3::unknown;
  {
    Deadline interrupt_only;  // the deadline itself is Z3's timeout
    interrupt_only.interrupt = options_.deadline.interrupt;
    symbolic::Z3Watch watch(ctx_, interrupt_only);
    r = s.check(v);
  }
  if (r == z3::unknown) timed_out_ = true;
  return r;
}

// A hit at the last tick of `u` in model `m` decides the property through its trace.
void Engine::decide_by_trace(symbolic::Unrolling& u, std::size_t p, const z3::model& m) {
  PropertyResult& r = result_.properties[p];
  std::string name = std::move(r.name);
  r = symbolic::trace_verdict(model_, u, p, m);
  r.name = std::move(name);
  decided_[p] = true;
}

// BMC at one tick: can this tick hit some undecided property? One query for all of them; a
// model decides every property it hits (all with a shortest trace), then the rest is asked
// again. Returns false on timeout.
bool Engine::base_tick(symbolic::Unrolling& base, int tick) {
  base.extend();
  const auto& hits = base.tick(tick - 1).hit;
  for (int round = 0;; ++round) {
    Expr any = ctx_.bool_val(false);
    for (std::size_t p = 0; p < hits.size(); ++p) {
      if (!decided_[p]) any = any || hits[p];
    }
    if (any.is_false()) return true;
    Expr query =
        ctx_.bool_const(("q_" + std::to_string(tick) + "_" + std::to_string(round)).c_str());
    base_solver_.add(z3::implies(query, any));
    z3::check_result r = check(base_solver_, {query});
    if (r == z3::unknown) return false;
    if (r == z3::unsat) return true;
    z3::model m = base_solver_.get_model();
    for (std::size_t p = 0; p < hits.size(); ++p) {
      if (!decided_[p] && m.eval(hits[p], true).is_true()) decide_by_trace(base, p, m);
    }
  }
}

// The inductive step at k for every undecided property, batched: "some open property has a
// simple path with k good ticks and a bad one". Each model removes the properties it
// refutes at this k; when the query is unsat, every property left is proved.
void Engine::step_check(symbolic::Unrolling& step, int k) {
  const auto& props = model_.spec().properties->properties;
  std::vector<std::size_t> open;
  std::vector<Expr> refuted;  // per open property: its step counterexample at k
  for (std::size_t p = 0; p < props.size(); ++p) {
    if (decided_[p]) continue;
    Expr path = step.tick(k).hit[p];
    for (int i = 0; i < k; ++i) path = path && !step.tick(i).hit[p];
    Expr literal = ctx_.bool_const(("c_" + std::to_string(k) + "_" + std::to_string(p)).c_str());
    step_solver_.add(z3::implies(literal, path));
    open.push_back(p);
    refuted.push_back(literal);
  }
  for (int round = 0; !open.empty(); ++round) {
    Expr any = ctx_.bool_val(false);
    for (const Expr& c : refuted) any = any || c;
    Expr query = ctx_.bool_const(("sq_" + std::to_string(k) + "_" + std::to_string(round)).c_str());
    step_solver_.add(z3::implies(query, any));
    z3::check_result r = check(step_solver_, {query});
    if (r == z3::unknown) return;
    if (r == z3::unsat) break;
    z3::model m = step_solver_.get_model();
    std::vector<std::size_t> still;
    std::vector<Expr> still_refuted;
    for (std::size_t i = 0; i < open.size(); ++i) {
      if (m.eval(refuted[i], true).is_true()) continue;
      still.push_back(open[i]);
      still_refuted.push_back(refuted[i]);
    }
    open = std::move(still);
    refuted = std::move(still_refuted);
  }
  for (std::size_t p : open) {
    PropertyResult& r = result_.properties[p];
    decided_[p] = true;
    r.k = k;
    r.verdict = finds_witness(props[p]) ? Verdict::Violated : Verdict::Holds;
    r.message = std::string(finds_witness(props[p]) ? "unreachable" : "holds") + ", proved by " +
                std::to_string(k) + "-induction";
  }
}

// The largest inductive subset of the candidate invariants (Houdini): initially true, and
// preserved by every continuing tick from any state satisfying them.
std::vector<int> Engine::houdini() {
  z3::solver s(ctx_);
  symbolic::Unrolling u(ctx_, s, model_, encoder_, false, "inv_");
  u.extend();
  u.commit(false);
  auto before = u.candidates(u.state(0));
  auto after = u.candidates(u.state(1));
  auto init = model_.initial_state();
  std::vector<int> kept;
  {
    z3::solver init_check(ctx_);
    for (std::size_t i = 0; i < init.size(); ++i)
      init_check.add(u.state(0)[i] == u.terms().bv(init[i], u.widths()[i]));
    for (std::size_t c = 0; c < before.size(); ++c) {
      init_check.push();
      init_check.add(!before[c]);
      z3::check_result r = check(init_check, {});
      init_check.pop();
      if (r == z3::unknown) break;
      if (r == z3::unsat) kept.push_back(static_cast<int>(c));
    }
    timeouts_.erase(static_cast<Z3_solver>(init_check));  // its address may be reused
    if (timed_out_) return {};
  }
  while (!kept.empty()) {
    std::vector<Expr> assumptions;
    Expr all_after = ctx_.bool_val(true);
    for (int c : kept) {
      assumptions.push_back(ctx_.bool_const(("inv_b" + std::to_string(c)).c_str()));
      s.add(z3::implies(assumptions.back(), before[static_cast<std::size_t>(c)]));
      all_after = all_after && after[static_cast<std::size_t>(c)];
    }
    Expr goal = ctx_.bool_const(("inv_goal" + std::to_string(kept.size())).c_str());
    s.add(z3::implies(goal, !all_after));
    assumptions.push_back(goal);
    z3::check_result r = check(s, assumptions);
    if (r == z3::unsat) break;
    if (r == z3::unknown) return {};
    z3::model m = s.get_model();
    std::vector<int> still;
    for (int c : kept) {
      if (m.eval(after[static_cast<std::size_t>(c)], true).is_true()) still.push_back(c);
    }
    if (still.size() == kept.size()) return {};  // no progress: be safe
    kept = still;
  }
  return kept;
}

void Engine::report_progress(int depth) {
  const auto now = Clock::now();
  if (!options_.progress || now - last_progress_ < std::chrono::seconds(1)) return;
  last_progress_ = now;
  Progress p;
  p.engine = to_string(options_.engine);
  p.depth = depth;
  p.seconds = std::chrono::duration<double>(now - start_).count();
  options_.progress(p);
}

void Engine::finish(int depth, bool complete) {
  const auto& props = model_.spec().properties->properties;
  for (std::size_t p = 0; p < props.size(); ++p) {
    if (decided_[p]) continue;
    PropertyResult& r = result_.properties[p];
    if (timed_out_) {
      r.verdict = Verdict::Unknown;
      r.message = options_.deadline.passed()
                      ? options_.deadline.timed_out(depth)
                      : "the solver ran out of time after " + std::to_string(depth) + " ticks";
      if (depth > 0 && !finds_witness(props[p])) r.bound = depth;
      continue;
    }
    r.verdict = finds_witness(props[p]) ? Verdict::Violated : Verdict::Holds;
    if (complete) {
      r.message = finds_witness(props[p]) ? "no run reaches it" : "holds";
      r.message += " (every run ends within " + std::to_string(depth) + " ticks)";
    } else {
      r.bound = depth;
      r.message = finds_witness(props[p]) ? "not reached within " + std::to_string(depth) + " ticks"
                                          : "holds up to depth " + std::to_string(depth);
      if (options_.engine == SymbolicEngine::Kind)
        r.message += "; k-induction did not succeed up to k = " + std::to_string(depth);
    }
  }
  result_.stats.depth = depth;
  result_.stats.complete = complete;
}

McResult Engine::run() {
  if (const std::string why = symbolic::refusal(model_, encoder_); !why.empty()) {
    give_up(why);
    // A refusal after a stopped proof of the inner-tick bound: the context is retired as
    // after a timeout (retire() below), or destroying it would delay the verdict by minutes.
    timed_out_ = encoder_.bound_query_stopped();
    return result_;
  }
  int depth = 0;
  bool complete = false;
  try {
    run_to_depth(depth, complete);
  } catch (const symbolic::OutOfTime&) {
    timed_out_ = true;  // stopped while encoding a tick: `depth` ticks were fully searched
  }
  finish(depth, complete);
  result_.stats.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  return result_;
}

// Houdini and the inductive step at 0 (Kind), then one tick deeper per round until every
// property is decided, the depth is reached, no run goes on or time is up.
void Engine::run_to_depth(int& depth, bool& complete) {
  symbolic::Unrolling base(ctx_, base_solver_, model_, encoder_, true, "b_");
  const bool kind = options_.engine == SymbolicEngine::Kind;
  std::unique_ptr<symbolic::Unrolling> step;
  if (kind) {
    std::vector<int> invariants = houdini();
    step = std::make_unique<symbolic::Unrolling>(ctx_, step_solver_, model_, encoder_, false, "k_");
    step->assume_invariants(invariants);
    step->extend();
    step_check(*step, 0);
  }
  while (!all_decided() && depth < options_.depth && !out_of_time()) {
    if (!base_tick(base, depth + 1)) break;
    ++depth;
    report_progress(depth);
    if (all_decided()) break;
    base.commit(false);
    z3::check_result more = check(base_solver_, {});
    if (more == z3::unsat) {
      complete = true;  // no run lasts longer than `depth` ticks
      break;
    }
    if (more == z3::unknown || out_of_time()) break;
    if (kind) {
      step->commit(true);
      step->extend();
      step_check(*step, depth);
    }
  }
}

// Z3 4.8.12 can take minutes to destroy a context whose queries were stopped by a timeout or
// an interrupt (the house search's k-induction stopped after 10 s: more than 5 min in
// Z3_del_context at 341 MB). Such an engine is kept, unreachable but not freed, until the process
// ends, when the operating system reclaims it at once; a verdict is never delayed by it. The list
// itself is never destroyed, or exit would pay the same cost.
void retire(std::unique_ptr<Engine> engine) {
  static std::mutex mutex;
  static auto* kept = new std::vector<std::unique_ptr<Engine>>();
  std::lock_guard<std::mutex> lock(mutex);
  kept->push_back(std::move(engine));
}

}  // namespace

McResult verify_symbolic(const McModel& model, const SymbolicOptions& options) {
  try {
    if (options.engine == SymbolicEngine::Pdr) return verify_pdr(model, options);
    auto engine = std::make_unique<Engine>(model, options);
    McResult result = engine->run();
    if (engine->stopped_early()) retire(std::move(engine));
    return result;
  } catch (const z3::exception& e) {
    McResult result;
    result.stats.engine = to_string(options.engine);
    for (const auto& p : model.spec().properties->properties) {
      PropertyResult r;
      r.name = p.name;
      r.verdict = Verdict::Unknown;
      r.message = std::string("Z3 error: ") + e.msg();
      result.properties.push_back(r);
    }
    return result;
  }
}

}  // namespace pdbt::mc
