#pragma once
// Private to the symbolic engines: the held int numbers (held_numbers.hpp) in the Z3 encoding,
// with the explicit engine's meaning rule for rule. Per held number the state has the explicit
// engine's two words: its value, stored as value - low in a bit-vector of bits_for(high - low)
// bits, and 1 when a leaf's `sets` gave that value. [low, high] holds every value the number
// can take: from its range's lower end (where drops stop; a number that never drops: its least
// initial or set value) to its largest initial or set value. Bit-vectors, not Z3 integers: every
// other state word is one, and PDR's frames, the bit-blasting and the AIGER export need the
// state finite and bit-level; over [low, high] the offset bit-vector is exact.
#include <cstdint>
#include <string>
#include <vector>

#include "pdbt/mc/model.hpp"
#include "symbolic_encoder.hpp"

namespace pdbt::mc::symbolic {

class NumberTerms {
 public:
  explicit NumberTerms(const McModel& model);

  /// A located error when a held number's values do not fit the state's int32 words (or it drops
  /// without a lower end, which bt::load_mission refuses); else "".
  const std::string& refusal() const { return refusal_; }
  /// The widths of the number words, in McLayout order (value, set, per held number).
  std::vector<unsigned> widths() const;

  /// The tick's values (one term per held number) chosen from state `s` (all McLayout words) as
  /// detail::HeldNumbers::candidates does: any of `initial` when `first`, the value a leaf set,
  /// or the value minus a drop in [a, b], clamped at low. Adds the choice's constraints to
  /// `constraints` and makes each comparison atom's fact in `facts` its comparison of the value.
  std::vector<Expr> choose(const Terms& t, const std::vector<Expr>& s, const Expr& first,
                           const std::string& prefix, std::vector<Expr>& facts,
                           std::vector<Expr>& constraints) const;
  /// Appends the successor's number words after a tick with `values` and the tree's `out`.
  void next(const Terms& t, const std::vector<Expr>& values, const TickOutputs& out,
            std::vector<Expr>& next) const;
  /// Appends candidate invariants over state `s`: each value word at most high - low.
  void candidates(const Terms& t, const std::vector<Expr>& s, std::vector<Expr>& out) const;
  /// Number word `word` (an McLayout index) as the explicit state holds it, from its `bits`;
  /// before tick 1 (`first`) the explicit engine keeps both words 0.
  std::int32_t decode(int word, std::uint64_t bits, bool first) const;
  /// Names of the number words: `NAME` (`NAME - LOW` when low is not 0) and `set(NAME)`.
  std::vector<std::string> names() const;

 private:
  struct Held {
    int number = 0;
    const logic::NumberVar* var = nullptr;
    bt::NumberDynamics dynamics;
    std::int64_t low = 0, high = 0;
    unsigned width = 1;
    std::vector<const logic::NumericAtom*> comparisons;
  };
  Expr holds(const Terms& t, const Held& h, const logic::NumericAtom& c, const Expr& x) const;
  void refuse(const Held& h, const std::string& why);  // keeps the first refusal

  std::vector<Held> held_;
  std::size_t numbers_ = 0;  // the policies' numbers
  int begin_ = 0;            // McLayout::number_begin
  std::string refusal_;
};

}  // namespace pdbt::mc::symbolic
