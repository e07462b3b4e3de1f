#pragma once
// Private to the symbolic engines: McModel's transition system as one relation over a current
// and a next state (the unrolling of one tick, symbolic_unroll.hpp), for the engines that reason
// about all reachable states at once (PDR) and for the bit-level export (AIGER).
#include <string>
#include <vector>

#include "pdbt/mc/model.hpp"
#include "symbolic_encoder.hpp"

namespace pdbt::mc::symbolic {

struct TransitionRelation {
  explicit TransitionRelation(z3::context& ctx) : tick(ctx), continues(ctx) {}
  std::vector<Expr> current;  // state words s (bit-vector constants)
  std::vector<Expr> next;     // state words s' (bit-vector constants)
  std::vector<Expr> initial;  // McModel's initial state (numerals)
  std::vector<unsigned> widths;
  /// One tick from s: the environment's choice within dynamics and ontology, the policies, the
  /// tree, the monitor; defines the hit literals. Its other constants are the tick's inputs.
  Expr tick;
  /// The tick is not the run's last, and s' is its successor.
  Expr continues;
  std::vector<Expr> hit;  // per property: violated (always, respond) / witnessed (reachable)
};

/// Encodes the relation with `encoder` (throws OutOfTime like Unrolling).
TransitionRelation encode_relation(z3::context& ctx, const McModel& model, TickEncoder& encoder);

/// The relation at bit level: every bit-vector constant (state words, oracle answers) replaced
/// by Boolean constants, one per bit, and the formulas bit-blasted and simplified by Z3, so that
/// tick, continues and the hits are propositional.
struct BitRelation {
  explicit BitRelation(z3::context& ctx) : tick(ctx), continues(ctx) {}
  std::vector<std::vector<Expr>> current, next;  // per word, bit 0 first
  std::vector<std::vector<bool>> initial;        // per word, bit 0 first
  Expr tick;
  Expr continues;         // a Boolean constant defined by `tick`
  std::vector<Expr> hit;  // Boolean constants defined by `tick`
};
BitRelation bit_blast(z3::context& ctx, const TransitionRelation& r);

/// The uninterpreted constants of `e` (each once, in the order first met).
std::vector<Expr> free_constants(const Expr& e);

/// A name per state word, over the mission's names: `status(PATH)`, `PATH.memory[J]`, the
/// blackboard key, `type[K]`, `sequence[K]`, `wake-up`, the persistent atom's name, a held
/// number's `NAME` (`NAME - LOW`: the word holds the value less its range's lower end) and
/// `set(NAME)`,
/// `pending(PROPERTY)` for a respond property's counter, `ticks`.
std::vector<std::string> word_names(const McModel& model);

}  // namespace pdbt::mc::symbolic
