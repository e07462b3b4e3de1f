// IC3/PDR over the transition relation of one tick, by Z3's Spacer (symbolic.hpp). Per property
// the Horn clauses  Init(s) -> Inv(s);  Inv(s) & T(s,i,s') -> Inv(s');  Inv(s) & Tick(s,i) &
// hit(s,i) -> Bad  are queried for Bad. Unsat gives an inductive invariant, re-checked by a
// separate solver before `holds`; sat means the hit is reachable, and BMC at increasing depth
// finds its shortest trace, which replays through the executor as every symbolic trace does.
#include <chrono>
#include <memory>
#include <optional>

#include "symbolic_pdr.hpp"
#include "symbolic_relation.hpp"
#include "symbolic_trace.hpp"
#include "symbolic_unroll.hpp"
#include "symbolic_watch.hpp"

namespace pdbt::mc {
namespace {

using symbolic::Expr;
using Clock = std::chrono::steady_clock;

// BMC's bound when Spacer says a hit is reachable: a trace is never longer than a run can go
// without repeating a state; this only guards against a disagreement between the two.
constexpr int kMaxTraceTicks = 10000;

bool finds_witness(const bt::Property& p) {
  return p.form == bt::PropertyForm::Reachable;
}

class Pdr {
 public:
  Pdr(const McModel& model, const SymbolicOptions& options)
      : model_(model),
        options_(options),
        encoder_(ctx_, *model.spec().tree, static_cast<int>(model.spec().policies->atoms.size()),
                 static_cast<int>(model.spec().policies->actions.size()), options.deadline),
        start_(Clock::now()) {
    const auto& props = model.spec().properties->properties;
    result_.properties.resize(props.size());
    for (std::size_t i = 0; i < props.size(); ++i) result_.properties[i].name = props[i].name;
    result_.stats.engine = "pdr";
    encoder_.stop_at(limit());
  }

  McResult run();
  bool stopped_early() const { return stopped_early_; }

 private:
  Deadline limit() const;
  std::uint64_t memory_cap() const { return options_.max_memory_mb * 1024 * 1024; }
  /// The message of a call Z3 gave up on.
  std::string gave_up(const symbolic::Z3Watch& watch, const std::string& z3_reason);
  Expr apply(z3::func_decl& inv, const std::vector<Expr>& args);
  void add_rules(z3::fixedpoint& fp, const symbolic::TransitionRelation& r, z3::func_decl& inv);
  /// Spacer's answer for property p: true reachable, false proved (the invariant over the
  /// state words in `inv_out`).
  std::optional<bool> query(z3::fixedpoint& fp, std::size_t p, z3::func_decl& inv,
                            const symbolic::TransitionRelation& r, Expr& inv_out);
  /// Whether `inv` over r.current is inductive and excludes property p's hit; nullopt: no answer.
  std::optional<bool> recheck(const symbolic::TransitionRelation& r, const Expr& inv,
                              std::size_t p);
  std::string show(const symbolic::TransitionRelation& r, const Expr& inv);
  void prove(std::size_t p, const symbolic::TransitionRelation& r, const Expr& inv);
  /// BMC from the initial state until every property in `reachable` is hit.
  void find_traces(std::vector<std::size_t> reachable);
  bool hit_at_last_tick(z3::solver& solver, symbolic::Unrolling& base,
                        std::vector<std::size_t>& reachable);
  /// Every property not decided yet is unknown for this reason.
  void give_up_open(const std::string& why) {
    for (std::size_t p = 0; p < result_.properties.size(); ++p) {
      const PropertyResult& r = result_.properties[p];
      if (r.verdict == Verdict::Unknown && r.message.empty()) unknown(p, why);
    }
  }
  void unknown(std::size_t p, const std::string& why) {
    result_.properties[p].verdict = Verdict::Unknown;
    result_.properties[p].message = why;
  }

  const McModel& model_;
  SymbolicOptions options_;
  z3::context ctx_;
  symbolic::TickEncoder encoder_;
  Clock::time_point start_;
  McResult result_;
  bool stopped_early_ = false;
};

Deadline Pdr::limit() const {
  Deadline limit = options_.deadline;
  if (options_.timeout_ms > 0) {
    auto budget = start_ + std::chrono::milliseconds(options_.timeout_ms);
    if (!limit.at || budget < *limit.at) {
      limit.at = budget;
      limit.seconds = static_cast<double>(options_.timeout_ms) / 1000.0;
    }
  }
  return limit;
}

std::string Pdr::gave_up(const symbolic::Z3Watch& watch, const std::string& z3_reason) {
  stopped_early_ = true;
  using Reason = symbolic::Z3Watch::Reason;
  if (watch.reason() == Reason::Memory)
    return "Z3 used more than " + std::to_string(options_.max_memory_mb) + " MB (--max-memory)";
  if (watch.reason() == Reason::Deadline || limit().passed()) {
    Deadline l = limit();
    if (l.interrupted()) return "interrupted";
    std::string s = l.timed_out(0);
    return s.substr(0, s.find(" at depth"));
  }
  return "Spacer gave up: " + z3_reason;
}

Expr Pdr::apply(z3::func_decl& inv, const std::vector<Expr>& args) {
  z3::expr_vector v(ctx_);
  for (const Expr& a : args) v.push_back(a);
  return inv(v);
}

void Pdr::add_rules(z3::fixedpoint& fp, const symbolic::TransitionRelation& r, z3::func_decl& inv) {
  Expr init = apply(inv, r.initial);
  fp.add_rule(init, ctx_.str_symbol("init"));
  Expr body = apply(inv, r.current) && r.tick && r.continues;
  z3::expr_vector vars(ctx_);
  for (const Expr& v : symbolic::free_constants(body)) vars.push_back(v);
  Expr rule = z3::forall(vars, z3::implies(body, apply(inv, r.next)));
  fp.add_rule(rule, ctx_.str_symbol("step"));
}

std::optional<bool> Pdr::query(z3::fixedpoint& fp, std::size_t p, z3::func_decl& inv,
                               const symbolic::TransitionRelation& r, Expr& inv_out) {
  z3::func_decl bad =
      ctx_.function(("bad_" + std::to_string(p)).c_str(), 0, nullptr, ctx_.bool_sort());
  fp.register_relation(bad);
  Expr body = apply(inv, r.current) && r.tick && r.hit[p];
  Expr clause = z3::implies(body, bad());
  z3::expr_vector vars(ctx_);  // of the body: the head `bad` is a relation, not a variable
  for (const Expr& v : symbolic::free_constants(body)) vars.push_back(v);
  Expr rule = z3::forall(vars, clause);
  fp.add_rule(rule, ctx_.str_symbol(("bad_rule_" + std::to_string(p)).c_str()));
  z3::check_result answer = z3::unknown;
  {
    symbolic::Z3Watch watch(ctx_, limit(), memory_cap());
    if (limit().passed()) {  // an earlier query used up the time: none is started
      unknown(p, gave_up(watch, "no time left"));
      return std::nullopt;
    }
    std::string error;
    try {
      Expr goal = bad();
      answer = fp.query(goal);
    } catch (const z3::exception& e) {
      error = e.msg();  // an interrupted Spacer throws "canceled"
    }
    if (answer == z3::unknown) {
      unknown(p, gave_up(watch, error.empty() ? fp.reason_unknown() : error));
      return std::nullopt;
    }
  }
  if (answer == z3::sat) return true;
  // Spacer's frames: the lemmas of level j hold in frames 0..j, those of level -1 in all. A
  // level without lemmas of its own means frames k and k+1 are equal: the lemmas above it form
  // an inductive invariant (held to it by recheck()). Variable i is Inv's argument i.
  const int levels = static_cast<int>(fp.get_num_levels(inv));
  Expr cover = fp.get_cover_delta(-1, inv);
  int empty = levels;
  for (int k = 0; k < levels; ++k) {
    if (fp.get_cover_delta(k, inv).is_true()) {
      empty = k;
      break;
    }
  }
  for (int j = empty + 1; j < levels; ++j) cover = cover && fp.get_cover_delta(j, inv);
  z3::expr_vector to(ctx_);
  for (const Expr& w : r.current) to.push_back(w);
  inv_out = cover.substitute(to);
  return false;
}

// An independent solver (not Spacer's) holds the invariant to the three conditions of a proof.
std::optional<bool> Pdr::recheck(const symbolic::TransitionRelation& r, const Expr& inv,
                                 std::size_t p) {
  z3::expr_vector from(ctx_), to_init(ctx_), to_next(ctx_);
  for (std::size_t i = 0; i < r.current.size(); ++i) {
    from.push_back(r.current[i]);
    to_init.push_back(r.initial[i]);
    to_next.push_back(r.next[i]);
  }
  Expr at_init = inv;
  Expr at_next = inv;
  at_init = at_init.substitute(from, to_init);
  at_next = at_next.substitute(from, to_next);
  const Expr failures[] = {!at_init, inv && r.tick && r.continues && !at_next,
                           inv && r.tick && r.hit[p]};
  for (const Expr& failure : failures) {
    z3::solver s(ctx_);
    s.add(failure);
    z3::check_result answer = z3::unknown;
    {
      symbolic::Z3Watch watch(ctx_, limit(), memory_cap());
      answer = s.check();
      if (answer == z3::unknown) {
        unknown(p, "the invariant found could not be re-checked: " +
                       gave_up(watch, s.reason_unknown()));
        return std::nullopt;
      }
    }
    if (answer == z3::sat) return false;
  }
  return true;
}

// The invariant over the mission's names (the state words renamed), simplified.
std::string Pdr::show(const symbolic::TransitionRelation& r, const Expr& inv) {
  auto names = symbolic::word_names(model_);
  z3::expr_vector from(ctx_), to(ctx_);
  for (std::size_t i = 0; i < r.current.size(); ++i) {
    from.push_back(r.current[i]);
    to.push_back(ctx_.bv_const(names[i].c_str(), r.widths[i]));
  }
  Expr named = inv;
  // Z3 prints over several lines; one line, so that a text line and a JSON string hold it.
  std::string text = named.substitute(from, to).simplify().to_string();
  std::string line;
  for (char c : text) {
    if (c == '\n') {
      line += ' ';
    } else if (c != ' ' || line.empty() || line.back() != ' ') {
      line += c;
    }
  }
  return line;
}

void Pdr::prove(std::size_t p, const symbolic::TransitionRelation& r, const Expr& inv) {
  const bt::Property& prop = model_.spec().properties->properties[p];
  std::optional<bool> sound = recheck(r, inv, p);
  if (!sound) return;  // unknown, set by recheck
  PropertyResult& out = result_.properties[p];
  if (!*sound) {
    unknown(p,
            "internal error: the invariant Spacer found is not inductive (please report); use "
            "--engine kind or explicit");
    return;
  }
  out.verdict = finds_witness(prop) ? Verdict::Violated : Verdict::Holds;
  out.message = std::string(finds_witness(prop) ? "unreachable" : "holds") +
                ", proved by PDR (inductive invariant re-checked)";
  out.invariant = show(r, inv);
}

// At the last tick of `base`: one query per round for the properties still to be hit; each
// model decides the ones it hits. False when Z3 gave up (they are then unknown).
bool Pdr::hit_at_last_tick(z3::solver& solver, symbolic::Unrolling& base,
                           std::vector<std::size_t>& reachable) {
  const auto& hits = base.tick(base.ticks() - 1).hit;
  for (int round = 0; !reachable.empty(); ++round) {
    Expr any = ctx_.bool_val(false);
    for (std::size_t p : reachable) any = any || hits[p];
    Expr query = ctx_.bool_const(
        ("q_" + std::to_string(base.ticks()) + "_" + std::to_string(round)).c_str());
    solver.add(z3::implies(query, any));
    z3::expr_vector assumptions(ctx_);
    assumptions.push_back(query);
    symbolic::Z3Watch watch(ctx_, limit(), memory_cap());
    z3::check_result answer = solver.check(assumptions);
    if (answer == z3::unsat) return true;
    if (answer == z3::unknown) {
      std::string why = "reachable per Spacer, but no trace within the limits: " +
                        gave_up(watch, solver.reason_unknown());
      for (std::size_t p : reachable) unknown(p, why);
      return false;
    }
    z3::model m = solver.get_model();
    std::vector<std::size_t> still;
    for (std::size_t p : reachable) {
      if (!m.eval(hits[p], true).is_true()) {
        still.push_back(p);
        continue;
      }
      std::string name = result_.properties[p].name;
      result_.properties[p] = symbolic::trace_verdict(model_, base, p, m);
      result_.properties[p].name = name;
    }
    reachable = std::move(still);
  }
  return true;
}

// BMC at increasing depth: the first tick that hits a property gives its shortest trace.
void Pdr::find_traces(std::vector<std::size_t> reachable) {
  if (reachable.empty()) return;
  z3::solver solver(ctx_);
  symbolic::Unrolling base(ctx_, solver, model_, encoder_, true, "b_");
  while (!reachable.empty()) {
    if (base.ticks() >= kMaxTraceTicks) {
      for (std::size_t p : reachable)
        unknown(p, "internal error: Spacer finds it reachable, BMC not within " +
                       std::to_string(kMaxTraceTicks) + " ticks (please report)");
      return;
    }
    base.extend();
    if (!hit_at_last_tick(solver, base, reachable)) return;
    if (!reachable.empty()) base.commit(false);
  }
}

McResult Pdr::run() {
  const auto& props = model_.spec().properties->properties;
  if (const std::string why = symbolic::refusal(model_, encoder_); !why.empty()) {
    for (std::size_t p = 0; p < props.size(); ++p) unknown(p, why);
    stopped_early_ = encoder_.bound_query_stopped();  // as in symbolic_engine.cpp's run()
    return result_;
  }
  std::vector<std::size_t> reachable;
  try {
    symbolic::TransitionRelation r = symbolic::encode_relation(ctx_, model_, encoder_);
    // Adding a wide tree's rules preprocesses them for minutes: the limits hold meanwhile too.
    symbolic::Z3Watch watch(ctx_, limit(), memory_cap());
    z3::fixedpoint fp(ctx_);
    z3::params params(ctx_);
    params.set("engine", "spacer");
    // Inlining could remove Inv altogether (a mission whose clauses collapse), and then there is
    // no invariant to re-check: keep the predicate.
    params.set("xform.inline_eager", false);
    params.set("xform.inline_linear", false);
    fp.set(params);
    // Spacer over the state words: over the bit-blasted relation (one Boolean per bit) it was
    // slower still (docs/verification.md, "PDR").
    z3::sort_vector domain(ctx_);
    for (unsigned w : r.widths) domain.push_back(ctx_.bv_sort(w));
    z3::func_decl inv = ctx_.function("Inv", domain, ctx_.bool_sort());
    fp.register_relation(inv);
    add_rules(fp, r, inv);
    for (std::size_t p = 0; p < props.size(); ++p) {
      Expr invariant(ctx_);
      std::optional<bool> hit = query(fp, p, inv, r, invariant);
      if (!hit) continue;
      if (*hit)
        reachable.push_back(p);
      else
        prove(p, r, invariant);
    }
    find_traces(reachable);
  } catch (const symbolic::OutOfTime&) {
    stopped_early_ = true;
    give_up_open("timed out while encoding a tick");
  } catch (const z3::exception& e) {  // interrupted while the rules were added
    stopped_early_ = true;
    const bool over_memory =
        options_.max_memory_mb > 0 && Z3_get_estimated_alloc_size() > memory_cap();
    give_up_open(over_memory ? "Z3 used more than " + std::to_string(options_.max_memory_mb) +
                                   " MB (--max-memory)"
                 : limit().passed() ? "timed out while the clauses were prepared"
                                    : std::string("Z3 error: ") + e.msg());
  }
  result_.stats.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  return result_;
}

}  // namespace

McResult verify_pdr(const McModel& model, const SymbolicOptions& options) {
  auto engine = std::make_unique<Pdr>(model, options);
  McResult result = engine->run();
  // Z3 4.8.12 can take minutes to destroy a context whose calls were interrupted (see retire()
  // in symbolic_engine.cpp): such an engine is left to the operating system at exit.
  if (engine->stopped_early()) static_cast<void>(engine.release());
  return result;
}

}  // namespace pdbt::mc
