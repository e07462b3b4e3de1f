#pragma once
// Tokens of the policy language. Accepts ASCII operators and their Unicode synonyms
// (¬ ∧ ∨ → ⊃ ↔) and the arithmetic of numeric comparisons; comments run from // or # to the end of
// the line.
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::logic::detail {

enum class Tok {
  Name,       // identifier: letter or _ first, then letters, digits, _
  Not,        // ! ¬ not
  And,        // & && ∧ and
  Or,         // | || ∨ or
  Implies,    // -> => → ⊃
  Iff,        // <-> ↔
  LBrace,     // {
  RBrace,     // }
  LParen,     // (
  RParen,     // )
  Comma,      // ,
  Semicolon,  // ;
  Colon,      // :
  Dot,        // .
  Less,       // <
  Greater,    // >
  LessEq,     // <=
  GreaterEq,  // >=
  EqEq,       // ==
  NotEq,      // !=
  Plus,       // +
  Minus,      // -
  Star,       // *
  Percent,    // % (a unit)
  LBracket,   // [
  RBracket,   // ]
  Number,     // 20, 1.5 (no sign: '-' is an operator)
  String,     // "m/s": a unit name; no escapes, ends on the same line
  End,        // end of input
  Invalid,    // a character the language does not use
};

struct Token {
  Tok kind = Tok::End;
  std::string text;  // as written
  SourceLocation location;
  std::size_t offset = 0;  // byte offset of the token in the scanned text
};

/// Splits `text` into tokens; `start` gives the location of its first character. Invalid
/// characters become Tok::Invalid tokens so the parser can report them in place.
std::vector<Token> tokenize(std::string_view text, const SourceLocation& start);

const char* describe(Tok kind);

}  // namespace pdbt::logic::detail
