#pragma once
// The policy language's syntax tree before name resolution, and its parser.
#include <optional>
#include <string>
#include <vector>

#include "lexer.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/expr.hpp"

namespace pdbt::logic::detail {

struct RawExpr {
  Op op = Op::True;
  std::string name;  // for Op::Atom: "Bomb" or "Bomb.aboutToExplode"
  SourceLocation location;
  std::vector<RawExpr> children;
};

struct RawName {
  std::string text;
  SourceLocation location;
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
  std::vector<std::vector<RawName>> level_blocks;
  std::vector<RawConstraint> constraints;
  std::vector<std::vector<RawName>> exclusives;
  std::vector<RawPolicy> policies;
};

/// Parses a whole file; syntax errors are appended to `diagnostics` (parsing resumes at the next
/// ';' so that one run reports several errors).
RawFile parse_file_syntax(std::string_view text, const std::string& file,
                          std::vector<Diagnostic>& diagnostics);

/// Parses one full expression that must span all of `text`.
std::optional<RawExpr> parse_expression_syntax(std::string_view text, const SourceLocation& start,
                                               std::vector<Diagnostic>& diagnostics);

}  // namespace pdbt::logic::detail
