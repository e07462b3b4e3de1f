#pragma once
// The policy language's syntax tree before name resolution, and its parser.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lexer.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/expr.hpp"
#include "pdbt/logic/numbers.hpp"

namespace pdbt::logic::detail {

// An arithmetic term of a comparison, as written. Sums and products are flat (a chain of '+'
// is one node), so only parentheses nest it.
struct RawTerm {
  enum class Kind { Number, Name, Sum, Product, Negate, Group } kind = Kind::Number;
  std::string text;                 // Number: the digits ("1.5"); Name: the variable
  std::optional<std::string> unit;  // Number: the unit written after it ("m", "%")
  SourceLocation location;
  std::vector<RawTerm> children;
  std::vector<bool> minus;  // Sum: per child, whether '-' precedes it (never for the first)
};

struct RawComparison {
  RawTerm lhs;
  CmpOp op = CmpOp::Less;
  RawTerm rhs;
  SourceLocation location;  // of the operator
};

struct RawExpr {
  Op op = Op::True;
  std::string name;  // for Op::Atom: "Bomb" or "Bomb.aboutToExplode"
  SourceLocation location;
  std::vector<RawExpr> children;
  /// For Op::Atom: a numeric comparison instead of a named atom (`name` is then empty).
  std::shared_ptr<const RawComparison> comparison = {};
};

struct RawName {
  std::string text;
  SourceLocation location;
};

/// `battery: int [0, 100] unit "%";`
struct RawNumberDecl {
  RawName name;
  RawName kind;  // "int" or "real" (checked by the resolver)
  std::optional<RawTerm> min, max;
  SourceLocation range_location;
  std::optional<RawName> unit;
};

/// `Super > Sub1, Sub2` (subs non-empty), `Class` alone, or `Class.attribute`.
struct RawClassDecl {
  RawName name;
  std::vector<RawName> subclasses;
  std::optional<RawName> attribute;
};

struct RawDeon {
  char modality = 'O';  // 'O', 'F' or 'P'
  bool negated = false;
  RawName action;
};

struct RawPolicy {
  RawName name;
  std::optional<RawName> level;
  RawExpr condition;
  std::vector<RawDeon> head;
  std::string source_text;
};

struct RawConstraint {
  RawExpr formula;
  std::string text;
  SourceLocation location;
};

struct RawFile {
  std::vector<RawClassDecl> classes;
  std::vector<RawName> atoms;
  std::vector<RawName> actions;
  std::vector<RawNumberDecl> numbers;
  std::vector<std::vector<RawName>> level_blocks;
  std::vector<RawConstraint> constraints;
  std::vector<std::vector<RawName>> exclusives;
  std::vector<RawPolicy> policies;
};

/// Parses a whole file; syntax errors are appended to `diagnostics` (parsing resumes at the next
/// ';' so that one run reports several errors).
RawFile parse_file_syntax(std::string_view text, const std::string& file,
                          std::vector<Diagnostic>& diagnostics);

/// The comparison as it is named: single spaces between tokens, the parentheses as written
/// ("2 * speed <= maxSpeed", "distanceToHuman < 1.5 m"). Parsing the name gives it back.
std::string comparison_name(const RawComparison& comparison);

/// Parses one full expression that must span all of `text`.
std::optional<RawExpr> parse_expression_syntax(std::string_view text, const SourceLocation& start,
                                               std::vector<Diagnostic>& diagnostics);

}  // namespace pdbt::logic::detail
