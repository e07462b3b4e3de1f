#pragma once
// Private to the symbolic engines: McModel's transition system unrolled tick by tick into one
// Z3 solver. States are McLayout word vectors (tree words, persistent atoms, held numbers,
// monitor counters, the tick word) as bit-vectors; each tick chooses the held numbers' values
// and fresh facts within their dynamics and the ontology, evaluates the policies, ticks the tree
// (TickEncoder) and advances the monitor exactly as McModel::for_each_transition does.
#include <cstdint>
#include <vector>

#include "pdbt/mc/model.hpp"
#include "symbolic_encoder.hpp"
#include "symbolic_numbers.hpp"

namespace pdbt::mc::symbolic {

/// One encoded tick from a state: the literals of each property's outcome and the successor.
struct EncodedTick {
  std::vector<Expr> hit;   // per property: violated (always, respond) / witnessed (reachable)
  Expr last;               // the run ends with this tick
  std::vector<Expr> next;  // successor state words
  explicit EncodedTick(z3::context& ctx) : last(ctx) {}
};

class Unrolling {
 public:
  /// `from_initial`: s_0 is McModel's initial state; otherwise s_0 is free (for the inductive
  /// step) and constrained by the invariants given to constrain().
  Unrolling(z3::context& ctx, z3::solver& solver, const McModel& model, TickEncoder& encoder,
            bool from_initial, const char* name);

  /// Encodes the tick from the latest state (tick number ticks()+1 of the unrolling). Throws
  /// OutOfTime when the encoder's deadline passes meanwhile.
  void extend();
  /// Makes the latest tick a continuing one (not the run's last) and its successor the latest
  /// state. With `distinct`, the new state differs from every earlier one (simple path).
  /// Throws OutOfTime like extend().
  void commit(bool distinct);
  /// Candidate invariants over a state (filtered by the engine with Houdini); each a term.
  std::vector<Expr> candidates(const std::vector<Expr>& s) const;
  /// Asserts the candidates with these indices on every state, now and later.
  void assume_invariants(const std::vector<int>& kept);

  int ticks() const { return static_cast<int>(ticks_.size()); }
  const EncodedTick& tick(int i) const { return ticks_[static_cast<std::size_t>(i)]; }
  const std::vector<Expr>& state(int i) const { return states_[static_cast<std::size_t>(i)]; }
  int states() const { return static_cast<int>(states_.size()); }
  const std::vector<unsigned>& widths() const { return widths_; }
  const McModel& model() const { return model_; }
  Terms& terms() { return t_; }

  /// The state words of s_0 .. s_{states()-1} in a model of the solver, as McModel's states
  /// hold them (the held numbers' values decoded).
  std::vector<std::vector<std::int32_t>> path(const z3::model& m) const;

 private:
  std::vector<Expr> fresh_state(const std::string& name);
  Expr tick_view(const std::vector<Expr>& s) const;

  z3::context& ctx_;
  z3::solver& solver_;
  const McModel& model_;
  TickEncoder& encoder_;
  Terms t_;
  std::string name_;
  std::vector<unsigned> widths_;
  std::vector<std::vector<Expr>> states_;
  std::vector<EncodedTick> ticks_;
  std::vector<int> kept_;  // invariant candidates asserted on every state
  NumberTerms numbers_;
};

}  // namespace pdbt::mc::symbolic
