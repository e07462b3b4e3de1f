#pragma once
// Tokens of the property language: the policy language's operators and synonyms
// (! ¬ not, & && ∧ and, | || ∨ or, -> => → ⊃, <-> ↔) plus comparisons and numbers.
// Names may contain dots (`Bomb.aboutToExplode`). Comments run from // or # to the line's end.
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::bt::detail {

enum class PTok {
  Name,
  Number,
  Not,
  And,
  Or,
  Implies,
  Iff,
  LParen,
  RParen,
  Comma,
  Minus,
  Eq,  // == or =   (Eq..Ge must stay contiguous: the parser tests the range)
  Ne,  // !=
  Lt,
  Le,
  Gt,
  Ge,
  End,
  Invalid,
};

struct PToken {
  PTok kind = PTok::End;
  std::string text;
  logic::SourceLocation location;
};

std::vector<PToken> tokenize_property(std::string_view text, const logic::SourceLocation& start);

}  // namespace pdbt::bt::detail
