#pragma once
// Private to the symbolic engines: the Z3 encoding of one tick of a bt::Tree. It mirrors
// bt/src/executor.cpp, controls.cpp, decorators.cpp and leaves.cpp statement by statement as a
// guarded symbolic execution: every node invocation runs under a guard (the Boolean condition
// under which the executor reaches it), writes become `word := ite(guard, value, word)`, loops
// over children are unrolled, and every oracle question becomes a fresh variable. The result is
// the successor state, each node's return, executing(x) and the next facts as terms over the
// current state words, the tick's facts, the gate's blocked(x) and the oracle variables.
// tests/mc/symbolic/tick_crosscheck_test.cpp holds it to bt::Executor word for word.
#include <z3++.h>

#include <cstdint>
#include <string>
#include <vector>

#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/policy_set.hpp"
#include "pdbt/mc/model.hpp"
#include "pdbt/mc/result.hpp"

namespace pdbt::mc::symbolic {

using Expr = z3::expr;

/// Constant-folding constructors: keep terms small where the state is known (the initial
/// state, static parameters) and let guards that fold to false prune whole sub-encodings.
class Terms {
 public:
  explicit Terms(z3::context& ctx) : ctx_(ctx) {}
  z3::context& ctx() const { return ctx_; }
  Expr truth(bool value) const { return ctx_.bool_val(value); }
  Expr bv(std::int64_t value, unsigned width) const;
  Expr conj(const Expr& a, const Expr& b) const;
  Expr disj(const Expr& a, const Expr& b) const;
  Expr neg(const Expr& a) const;
  Expr ite(const Expr& c, const Expr& a, const Expr& b) const;
  Expr eq(const Expr& a, const Expr& b) const;
  Expr zext32(const Expr& v) const;                    // a word read as a 32-bit value
  Expr narrow(const Expr& v32, unsigned width) const;  // stored back into a word
  /// Folds an operation whose arguments are all numerals (or Boolean constants).
  Expr fold(const Expr& e) const;
  static bool is_false(const Expr& e) { return e.is_false(); }
  static bool is_true(const Expr& e) { return e.is_true(); }
  static bool numeral(const Expr& e, std::uint64_t& value);

 private:
  z3::context& ctx_;
};

/// The width in bits of every state word: statuses 3, node memory just wide enough for the
/// kind's range, blackboard 32 (scripts compute in int32 with wrap-around).
std::vector<unsigned> word_widths(const bt::Tree& tree, std::string& unsupported);
/// The largest value each tree word holds in reachable states as far as the executor's code
/// shows (-1: unknown). Only candidates: the k-induction engine keeps the inductive ones.
std::vector<std::int64_t> word_maxima(const bt::Tree& tree);
/// Bits for values 0..max_value.
unsigned bits_for(std::int64_t max_value);

/// One place of the encoded tick where `node` asks the oracle: its `occurrence`-th such place,
/// asked when `asked` holds. The places are listed in the order of the encoding, which is the
/// executor's order along every run, so the k-th place of a node that is asked is the executor's
/// k-th question of that node.
struct OracleVar {
  explicit OracleVar(z3::context& ctx) : var(ctx), asked(ctx) {}
  int node = 0;
  int occurrence = 0;
  bool gate = false;         // a Nav2 gate (Bool); else a leaf outcome (3-bit status)
  std::uint8_t allowed = 0;  // leaf: the binding's StatusMask
  Expr var;
  Expr asked;
};

struct TickInputs {
  std::vector<Expr> words;    // current state words (bit-vectors of word_widths)
  std::vector<Expr> facts;    // Bool per policy atom
  std::vector<Expr> blocked;  // Bool per policy action: Forbidden or Conflict this tick
};

struct TickOutputs {
  explicit TickOutputs(z3::context& ctx) : root(ctx), error(ctx) {}
  std::vector<Expr> words;       // successor state words
  std::vector<Expr> returned;    // per node, 3-bit: last return this tick, IDLE if not ticked
  std::vector<Expr> executing;   // Bool per action
  std::vector<Expr> next_facts;  // Bool per atom: the facts with the effects applied
  Expr root;                     // the root's return
  Expr error;                    // BT.CPP would throw (TickResult::error non-empty)
  std::vector<Expr> domain;      // constraints on the oracle variables (allowed outcomes)
  std::vector<OracleVar> oracle;
  /// Per policy number some leaf `sets` (shorter when the last ones are set by none): a node's
  /// SUCCESS this tick set it (Bool), and the value the last such SUCCESS gave (32-bit), as
  /// detail::HeldNumbers::sets_of reads the tick's events.
  std::vector<Expr> number_set;
  std::vector<Expr> number_value;
};

/// Thrown by the encoding (TickEncoder, Unrolling) when its deadline passes while a tick is
/// built: a wide tree's tick takes seconds to encode, longer than a short time limit. The
/// engine catches it and reports what is undecided as unknown.
struct OutOfTime {};

/// Encodes ticks of one tree. Construction checks that every node can be encoded; encode()
/// may then be called once per unrolled step (names of fresh variables get `prefix`).
/// In tick mode once a step is a whole tickOnce: the root's first executeTick and its inner
/// ones, unrolled up to a bound that Z3 proves (from any state) no tick exceeds.
class TickEncoder {
 public:
  /// The most inner root ticks of one tickOnce the encoding unrolls; a tree that may need more
  /// is refused.
  static constexpr int kMaxInnerTicks = 16;
  /// `deadline` bounds the proof of the inner-tick bound (tick mode once) as well as encode():
  /// each of its queries gets at most the time left, and stops on the deadline's interrupt.
  TickEncoder(z3::context& ctx, const bt::Tree& tree, int atom_count, int action_count,
              const Deadline& deadline = {});
  /// Non-empty when some node cannot be encoded: names the node kind and path.
  const std::string& unsupported() const { return unsupported_; }
  const std::vector<unsigned>& widths() const { return widths_; }
  const bt::Tree& tree() const { return tree_; }
  /// encode() throws OutOfTime once `deadline` has passed (checked per node ticked or halted).
  void stop_at(const Deadline& deadline) { deadline_ = deadline; }
  /// Throws OutOfTime if the deadline has passed.
  void check_time() const {
    if (deadline_.passed()) throw OutOfTime{};
  }
  TickOutputs encode(const TickInputs& in, const std::string& prefix);
  /// Tick mode once: the inner root ticks each encoded tick unrolls (0 in exactly_once).
  int inner_ticks() const { return inner_bound_; }
  /// When the inner ticks are refused as unbounded: the emitter named, and why (else -1, "").
  int unbounded_emitter() const { return unbounded_emitter_; }
  /// Whether the bound's proof ran out of time: a Z3 query of this context was stopped, and
  /// Z3 4.8.12 may then take minutes to destroy the context.
  bool bound_query_stopped() const { return bound_query_stopped_; }
  const std::string& unbounded_why() const { return unbounded_why_; }

 private:
  struct PendingVar {
    int slot;
    Expr value;
    Expr guard;
  };

  // The executor's Context, symbolically (symbolic_tick.cpp).
  void begin(const TickInputs& in, const std::string& prefix);
  Expr execute(int n, const Expr& g);
  Expr check_pre(int n, const Expr& prev, const Expr& g, Expr& decided);
  void check_post(int n, const Expr& s, const Expr& g);
  Expr tick_kind(int n, const Expr& prev, const Expr& g);
  void halt_node(int n, const Expr& g);
  void reset(int n, const Expr& g);
  void reset_children(int n, const Expr& g);
  void reset_children_from(int n, int first, const Expr& g);
  void halt_memory(int n, const Expr& g);
  Expr run_script(int script, const Expr& g);
  Expr gate_open(int n, const Expr& g);
  Expr question(OracleVar v, const Expr& g);  // records v asked under g, returns its answer
  Expr leaf_outcome(int n, std::uint8_t allowed, const Expr& g);
  /// Node n returned `s` under g: its `sets` take effect when s is SUCCESS.
  void record_sets(int n, const Expr& s, const Expr& g);
  void fail(const Expr& g) { error_ = t_.disj(error_, g); }

  // tickOnce's wake-up loop (symbolic_wake_up.cpp).
  /// TreeNode::emitWakeUpSignal by node n under g (kept only in tick mode once).
  void wake_up(int n, const Expr& g);
  /// The root's executeTick, then as many inner ones as inner_bound_ allows.
  Expr tick_root();
  /// tickOnce ticks the root again after a first return `root`: RUNNING, the signal pending,
  /// no error.
  Expr ticks_again(const Expr& root) const;
  /// One inner executeTick of the root under `go`; consumes the signal.
  Expr tick_root_again(const Expr& root, const Expr& go);
  /// Sets inner_bound_, or returns the located refusal when no bound is proved, or the
  /// deadline's timed_out(0) when it passed (or its interrupt came) before the proof ended.
  std::string bound_inner_ticks();
  std::string prove_inner_tick_bound();
  /// The refusal when no bound is proved: `more` (Z3 found a tick that needs more inner ticks
  /// than kMaxInnerTicks) or not decided in time; names the emitter `n`.
  std::string unbounded_refusal(const bt::Node& n, bool more);

  // Families (symbolic_tick.cpp: leaves; symbolic_controls.cpp; symbolic_decorators.cpp).
  Expr tick_leaf(int n, const Expr& prev, const Expr& g);
  Expr bound_leaf(int n, const Expr& prev, const Expr& g);
  Expr tick_sleep(int n, const Expr& g);
  Expr tick_control(int n, const Expr& prev, const Expr& g);
  Expr tick_decorator(int n, const Expr& prev, const Expr& g);
  Expr sequence(int n, const Expr& prev, const Expr& g, bool memory, bool async);
  Expr fallback(int n, const Expr& prev, const Expr& g, bool async);
  Expr value_in(const Expr& v, const std::vector<std::int32_t>& values) const;
  Expr switch_case_matches(int n, int i);
  Expr switch_node(int n, const Expr& g);
  Expr try_catch(int n, const Expr& prev, const Expr& g);
  Expr reactive(int n, const Expr& g, bool sequence);
  Expr parallel(int n, const Expr& g);
  Expr parallel_all(int n, const Expr& g);
  Expr if_then_else(int n, const Expr& g);
  Expr while_do_else(int n, const Expr& g);
  Expr pipeline_sequence(int n, const Expr& g);
  Expr recovery(int n, const Expr& g);
  Expr round_robin(int n, const Expr& g);
  Expr loop(int n, const Expr& g, bool repeat);
  Expr invert_or_force(int n, const Expr& g);
  Expr keep_running(int n, const Expr& g);
  Expr run_once(int n, const Expr& g);
  Expr advance_timer(int n, int ticks, const Expr& g);
  Expr delay(int n, const Expr& g);
  Expr timeout(int n, const Expr& g);
  Expr precondition(int n, const Expr& g);
  Expr subtree(int n, const Expr& prev, const Expr& g);
  Expr gated_restart(int n, const Expr& prev, const Expr& g);
  Expr path_longer(int n, const Expr& g);
  Expr single_trigger(int n, const Expr& g);
  Expr blackboard_check(int n, const Expr& g);

  // State access. Statuses are 3-bit; memory and blackboard are read as 32-bit values.
  const bt::Node& node(int n) const { return tree_.nodes[static_cast<std::size_t>(n)]; }
  int child(int n, int i) const {
    return tree_.child_ids[static_cast<std::size_t>(node(n).first_child + i)];
  }
  Expr st(int n) const { return w_[static_cast<std::size_t>(n)]; }
  Expr status(bt::Status s) const { return t_.bv(static_cast<int>(s), 3); }
  Expr is(const Expr& s, bt::Status v) const { return t_.eq(s, status(v)); }
  Expr completed(const Expr& s) const {
    return t_.disj(is(s, bt::Status::Success), is(s, bt::Status::Failure));
  }
  /// !is_active(s): IDLE or SKIPPED.
  Expr inactive(const Expr& s) const {
    return t_.disj(is(s, bt::Status::Idle), is(s, bt::Status::Skipped));
  }
  void set_status(int n, bt::Status s, const Expr& g) { set_status(n, status(s), g); }
  void set_status(int n, const Expr& s, const Expr& g);
  std::size_t mem_index(int n, int j) const {
    return static_cast<std::size_t>(node(n).memory + j);  // memory is a word offset
  }
  Expr mem(int n, int j) const;
  void set_mem(int n, int j, const Expr& v32, const Expr& g);
  void set_mem(int n, int j, std::int64_t v, const Expr& g) { set_mem(n, j, i32(v), g); }
  std::size_t bb_index(int slot) const {
    return static_cast<std::size_t>(tree_.status_words + tree_.memory_words + slot);
  }
  Expr i32(std::int64_t v) const { return t_.bv(v, 32); }
  void put(std::size_t word, const Expr& v32, const Expr& g);
  Expr get(std::size_t word) const;
  /// `result := ite(g, value, result)`: the status of a return under guard g.
  void ret(Expr& result, const Expr& g, const Expr& value) const {
    result = t_.ite(g, value, result);
  }

  z3::context& ctx_;
  Terms t_;
  const bt::Tree& tree_;
  int atom_count_;
  int action_count_;
  std::vector<unsigned> widths_;
  std::string unsupported_;
  Deadline deadline_;
  int inner_bound_ = 0;
  bool bound_query_stopped_ = false;
  int unbounded_emitter_ = -1;
  std::string unbounded_why_;
  struct Wake {
    int node;
    Expr guard;
  };

  // Per encode() call.
  std::string prefix_;
  std::vector<Expr> w_;
  std::vector<Expr> returned_;
  std::vector<Expr> executing_;
  std::vector<Expr> next_facts_;
  const TickInputs* in_ = nullptr;
  Expr error_;
  std::vector<PendingVar> pending_;
  std::vector<Expr> domain_;
  std::vector<OracleVar> oracle_;
  std::vector<int> instances_;  // per node: oracle variables created so far
  bool reticking_ = false;      // an inner executeTick of tickOnce: timers do not advance
  std::vector<Wake> wakes_;     // the wake-up signals emitted, under their guards
  std::vector<Expr> number_set_, number_value_;  // TickOutputs::number_set / number_value
};

/// pdbt::logic's semantics (logic/src/evaluator.cpp) over symbolic facts: which policies fire,
/// which literals survive defeat by higher levels, every action's effective status (3-bit,
/// logic::ActionStatus numbering). symbolic_policy.cpp; cross-checked against logic::Evaluator.
struct PolicyTerms {
  std::vector<Expr> fired;    // Bool per policy
  std::vector<Expr> status;   // 3-bit per action
  std::vector<Expr> blocked;  // Bool per action: Forbidden or Conflict
  Expr any_conflict;          // some unresolved conflict (some action in Conflict)
  explicit PolicyTerms(z3::context& ctx) : any_conflict(ctx) {}
};
PolicyTerms encode_policies(const Terms& t, const logic::PolicySet& set,
                            const std::vector<Expr>& facts);
/// A policy-language formula over symbolic facts.
Expr encode_formula(const Terms& t, const logic::Expr& formula, const std::vector<Expr>& facts);
/// Every axiom and constraint holds (the facts form a situation).
Expr situation(const Terms& t, const logic::PolicySet& set, const std::vector<Expr>& facts);

/// Why the symbolic engines cannot check `model`, or "": the encoder's refusal, else a held
/// number's whose values do not fit 32 bits (symbolic_numbers.hpp).
std::string refusal(const McModel& model, const TickEncoder& encoder);

}  // namespace pdbt::mc::symbolic
