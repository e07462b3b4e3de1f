#pragma once
// The mission's transition system at bit level as an AIGER 1.9 circuit (docs/verification.md,
// "AIGER export"), for hardware model checkers such as ABC (`berkeley-abc -c "read_aiger F;
// pdr"`). It is the relation the symbolic engines check (one tick of the Z3 encoding, bit-blasted
// by Z3), as a circuit:
//  * one latch per state bit (tree words, persistent atoms, monitor counters, the tick word),
//    stored XOR its initial value so that every latch starts at 0 as AIGER 1.0 readers assume;
//  * inputs: the tick's facts, the oracle's answers, the successor's bits (the relation is
//    encoded with the next state as inputs that the tick's constraint ties to the current one)
//    and `continues`, which the tick's constraint ties to the continuation;
//  * a last latch `valid` (starts at 1): the run so far satisfied every constraint (dynamics,
//    ontology, oracle domains, the tick's result) and has not ended. Folding the constraints into
//    it means a checker that ignores AIGER invariant constraints still answers right;
//  * one output per property, 1 when the property is hit this tick from a valid state: always
//    and respond violated, reachable witnessed. A proof that an output never rises is `holds`
//    (reachable: unreachable); a trace to it is a violation (reachable: a witness).
// The symbol table names latches and inputs after the mission (word names as --show-invariant
// prints them, `next W[b]`, `fact ATOM`).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/mc/model.hpp"

namespace pdbt::mc {

struct AigerOptions {
  std::optional<std::size_t> property;  // only this property's output (McSpec order)
  bool binary = false;                  // "aig" instead of "aag"
};

/// An and-inverter graph as AIGER numbers it: literal 2v (+1 negated), variables 1..I inputs,
/// I+1..I+L latches, then the and gates in order.
struct Aig {
  struct Latch {
    std::uint32_t next = 0;  // literal
  };
  struct And {
    std::uint32_t lhs = 0, rhs0 = 0, rhs1 = 0;
  };
  std::uint32_t inputs = 0;
  std::vector<Latch> latches;
  std::vector<std::uint32_t> outputs;  // literals
  std::vector<And> ands;
  std::vector<std::string> input_names, latch_names, output_names;
  std::uint32_t max_var() const {
    return inputs + static_cast<std::uint32_t>(latches.size() + ands.size());
  }
};

/// The circuit of `model`, written as AIGER text (aag) or binary (aig). A tree the symbolic
/// encoding cannot handle is an error naming the node kind.
logic::Result<std::string> to_aiger(const McModel& model, const AigerOptions& options = {});

/// Reads an AIGER file, ASCII or binary, with its symbol table. Errors are located
/// ("FILE:LINE:1: ..."; binary: the line of the header or of the symbol table).
logic::Result<Aig> parse_aiger(std::string_view text, const std::string& file);

}  // namespace pdbt::mc
