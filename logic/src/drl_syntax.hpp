#pragma once
// Private: the DRL syntax tree of the subset docs/drools-import.md describes, its lexer and
// parser. The mapping to policies lives in drl_import.cpp.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::logic::drl {

enum class TokenKind { Identifier, Variable, String, Number, Symbol, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;  // strings without quotes; symbols as written ("==", "(", "&&")
  int line = 1;
  int column = 1;
};

/// Splits DRL text into tokens; `//` and `/* */` comments are skipped. An unterminated string or
/// comment, or a stray character, is an error.
Result<std::vector<Token>> lex_drl(std::string_view text, const std::string& file);

/// One constraint inside a pattern's parentheses.
struct Constraint {
  enum class Kind {
    Boolean,   // `field`, `!field`, `field == true`, `field != false`, ...
    Variable,  // `field == $v`
    Other,     // anything else, kept as text (not understood)
  };
  Kind kind = Kind::Other;
  std::string field;
  bool value = true;     // Boolean: the value the field must have
  std::string variable;  // Variable: "$v"
  Token variable_token;
  std::string text;  // the constraint as written
  Token start;
};

/// A pattern `$v : Class(constraints)`.
struct Pattern {
  std::string binding;  // "$robot", empty if none
  Token binding_token;
  std::string class_name;
  Token class_token;
  std::vector<Constraint> constraints;
};

/// A conditional element of a rule's `when` part.
struct Condition {
  enum class Kind { Pattern, Not, Exists, And, Or, Eval };
  Kind kind = Kind::Pattern;
  Pattern pattern;                                   // Pattern
  std::vector<std::shared_ptr<Condition>> children;  // Not/Exists: one; And/Or: two or more
  Token start;
  std::string text;  // Eval: the expression as written
};
using ConditionPtr = std::shared_ptr<Condition>;

/// One statement of a `then` part.
struct Statement {
  enum class Kind {
    Declare,    // `Type name = new Type(args);`
    Insert,     // `insert(name);` / `insertLogical(name);`
    InsertNew,  // `insert(new Type(args));`
    Other,      // any other Java (not understood)
  };
  Kind kind = Kind::Other;
  std::string name;  // Declare: declared variable; Insert: inserted variable
  Token name_token;
  std::string type;  // Declare / InsertNew: the constructed class
  Token type_token;
  std::vector<Token> arguments;  // constructor arguments (variables or other single tokens)
  std::string text;              // Other: the statement as written
  Token start;
};

struct Attribute {
  std::string name;  // "salience", "no-loop", "agenda-group", ...
  std::string value;
  Token start;
};

struct Rule {
  std::string name;
  Token start;  // the `rule` keyword
  Token name_token;
  std::vector<Attribute> attributes;
  std::vector<ConditionPtr> conditions;  // implicitly conjoined
  std::vector<Statement> consequence;
};

struct RuleFile {
  std::string package;
  std::vector<std::string> imports;
  std::vector<Rule> rules;
  std::vector<Diagnostic> notes;  // warnings found while parsing (ignored declarations, ...)
};

/// The whole content of a file, or nothing if it cannot be read.

/// Parses the DRL subset. Syntax errors are located; anything the subset does not cover inside a
/// consequence becomes a Statement::Other, inside a pattern a Constraint::Other.
Result<RuleFile> parse_drl(std::string_view text, const std::string& file);

}  // namespace pdbt::logic::drl
