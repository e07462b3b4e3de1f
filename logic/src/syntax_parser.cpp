// Recursive-descent parser for the policy language (grammar in docs/policy-language.md).
#include <cctype>
#include <memory>
#include <stdexcept>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/parser.hpp"
#include "syntax.hpp"

namespace pdbt::logic::detail {

namespace {

// Thrown inside the parser only, to abandon the current item after a syntax error.
struct SyntaxError {};

bool is_deontic_operator(const Token& t) {
  return t.kind == Tok::Name && (t.text == "O" || t.text == "F" || t.text == "P");
}

class Parser {
 public:
  Parser(std::string_view text, std::vector<Token> tokens, std::vector<Diagnostic>& diagnostics)
      : text_(text), tokens_(std::move(tokens)), diagnostics_(diagnostics) {
    match_parentheses();
  }

  RawFile file() {
    RawFile out;
    while (peek().kind != Tok::End) {
      std::size_t before = pos_;
      depth_ = 0;
      try {
        item(out);
      } catch (const SyntaxError&) {
        recover(before);
      }
    }
    return out;
  }

  std::optional<RawExpr> whole_expression() {
    try {
      RawExpr e = expression();
      if (peek().kind != Tok::End)
        fail(peek(), "expected end of expression, found '" + peek().text + "'");
      return e;
    } catch (const SyntaxError&) {
      return std::nullopt;
    }
  }

 private:
  const Token& peek(std::size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  const Token& take() {
    const Token& t = tokens_[pos_];
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return t;
  }
  bool accept(Tok kind) {
    if (peek().kind != kind) return false;
    take();
    return true;
  }

  [[noreturn]] void fail(const Token& at, std::string message, std::string suggestion = {},
                         const char* code = codes::kPolicySyntax) {
    if (at.kind == Tok::Invalid) message = "unexpected character '" + at.text + "'";
    diagnostics_.push_back(
        {Severity::Error, at.location, std::move(message), std::move(suggestion), code});
    throw SyntaxError{};
  }

  const Token& expect(Tok kind, const char* context) {
    if (peek().kind != kind) {
      std::string found = peek().kind == Tok::End ? "end of input" : "'" + peek().text + "'";
      fail(peek(), std::string("expected ") + describe(kind) + " " + context + ", found " + found);
    }
    return take();
  }

  RawName name(const char* context) {
    const Token& t = expect(Tok::Name, context);
    return {t.text, t.location};
  }

  // Skips to just after the next ';' (or before the next item keyword) after a syntax error.
  void recover(std::size_t item_start) {
    if (pos_ == item_start) take();
    while (peek().kind != Tok::End) {
      if (peek().kind == Tok::Semicolon || peek().kind == Tok::RBrace) {
        take();
        return;
      }
      if (peek().kind == Tok::Name && is_item_keyword(peek().text) && peek(1).kind != Tok::Comma)
        return;
      take();
    }
  }

  static bool is_item_keyword(const std::string& w) {
    return w == "ontology" || w == "atoms" || w == "actions" || w == "numbers" || w == "levels" ||
           w == "constraint" || w == "exclusive" || w == "policy";
  }

  void item(RawFile& out) {
    const Token& t = peek();
    if (t.kind != Tok::Name || !is_item_keyword(t.text)) {
      fail(t,
           "expected 'ontology', 'atoms', 'actions', 'numbers', 'levels', 'constraint', "
           "'exclusive' or 'policy', found '" +
               t.text + "'");
    }
    std::string keyword = take().text;
    if (keyword == "ontology") return ontology(out);
    if (keyword == "atoms") return name_block(out.atoms, "in 'atoms'");
    if (keyword == "actions") return name_block(out.actions, "in 'actions'");
    if (keyword == "numbers") return numbers(out);
    if (keyword == "levels") return levels(out);
    if (keyword == "constraint") return constraint(out);
    if (keyword == "exclusive") return exclusive(out);
    policy(out);
  }

  void ontology(RawFile& out) {
    expect(Tok::LBrace, "after 'ontology'");
    while (!accept(Tok::RBrace)) {
      RawClassDecl decl;
      decl.name = name("for an ontology class");
      if (accept(Tok::Dot)) {
        decl.attribute = name("for an attribute after '.'");
      } else if (accept(Tok::Greater)) {
        do decl.subclasses.push_back(name("for a subclass after '>'"));
        while (accept(Tok::Comma));
      }
      expect(Tok::Semicolon, "after a class declaration");
      out.classes.push_back(std::move(decl));
    }
  }

  void name_block(std::vector<RawName>& into, const char* context) {
    expect(Tok::LBrace, context);
    if (accept(Tok::RBrace)) return;
    do into.push_back(name(context));
    while (accept(Tok::Comma));
    expect(Tok::RBrace, context);
  }

  // numbers { name ':' type ['[' bound ',' bound ']'] ['unit' STRING] ';' ... }
  void numbers(RawFile& out) {
    expect(Tok::LBrace, "after 'numbers'");
    while (!accept(Tok::RBrace)) {
      RawNumberDecl d;
      d.name = name("for a number in 'numbers'");
      expect(Tok::Colon, "after the number's name (write 'battery: int [0, 100];')");
      d.kind = name("for the number's type ('int' or 'real')");
      if (peek().kind == Tok::LBracket) {
        d.range_location = take().location;
        d.min = bound();
        expect(Tok::Comma, "between the bounds of the range");
        d.max = bound();
        expect(Tok::RBracket, "after the range");
      }
      if (peek().kind == Tok::Name && peek().text == "unit") {
        take();
        const Token& u = expect(Tok::String, "after 'unit' (units are quoted: unit \"m\")");
        d.unit = RawName{u.text, u.location};
      }
      expect(Tok::Semicolon, "after a number declaration");
      out.numbers.push_back(std::move(d));
    }
  }

  // A range bound: a number with an optional '-'.
  RawTerm bound() {
    SourceLocation at = peek().location;
    bool negative = accept(Tok::Minus);
    const Token& digits = expect(Tok::Number, "for a bound of the range");
    RawTerm number{RawTerm::Kind::Number, digits.text, std::nullopt, digits.location, {}, {}};
    if (!negative) return number;
    return RawTerm{RawTerm::Kind::Negate, {}, std::nullopt, at, {std::move(number)}, {}};
  }

  void levels(RawFile& out) {
    expect(Tok::LBrace, "after 'levels'");
    std::vector<RawName> block;
    do block.push_back(name("in 'levels'"));
    while (accept(Tok::Less));
    expect(Tok::RBrace,
           "after the levels (write them lowest first: 'levels { operator < safety }')");
    out.level_blocks.push_back(std::move(block));
  }

  void constraint(RawFile& out) {
    std::size_t begin = peek().offset;
    SourceLocation at = peek().location;
    RawExpr formula = expression();
    std::string text(text_.substr(begin, peek().offset - begin));
    expect(Tok::Semicolon, "after the constraint");
    out.constraints.push_back({std::move(formula), trim(text), at});
  }

  void exclusive(RawFile& out) {
    std::vector<RawName> group;
    group.push_back(name("in 'exclusive'"));
    expect(Tok::Comma, "in 'exclusive' (a group needs at least two actions)");
    do group.push_back(name("in 'exclusive'"));
    while (accept(Tok::Comma));
    expect(Tok::Semicolon, "after the exclusive group");
    out.exclusives.push_back(std::move(group));
  }

  void policy(RawFile& out) {
    RawPolicy p;
    p.name = name("for the policy name");
    if (peek().kind == Tok::Name && peek().text == "at") {
      take();
      p.level = name("for the level after 'at'");
    }
    expect(Tok::Colon, "after the policy name");
    std::size_t begin = peek().offset;
    p.condition = disjunction();
    if (peek().kind == Tok::Iff)
      fail(peek(), "'<->' cannot follow a policy condition; use parentheses");
    expect(Tok::Implies, "between the condition and the head (the policy arrow '->', '=>' or '⊃')");
    do p.head.push_back(deon());
    while (accept(Tok::And));
    p.source_text = trim(std::string(text_.substr(begin, peek().offset - begin)));
    expect(Tok::Semicolon, "after the policy head");
    out.policies.push_back(std::move(p));
  }

  RawDeon deon() {
    const Token& op = peek();
    if (!is_deontic_operator(op)) {
      fail(op, "expected a deontic literal 'O x', 'F x' or 'P x' in the policy head, found '" +
                   op.text + "'");
    }
    take();
    RawDeon d;
    d.modality = op.text[0];
    bool parens = accept(Tok::LParen);
    d.negated = accept(Tok::Not);
    d.action = name("for the action of a deontic literal");
    if (parens) expect(Tok::RParen, "after the action");
    return d;
  }

  static RawExpr node(Op op, const SourceLocation& at, std::vector<RawExpr> children) {
    return RawExpr{op, {}, at, std::move(children)};  // moved, never copied: chains stay linear
  }

  // expr := iff; iff := implies ('<->' implies)*; implies := or ('->' implies)?
  // Chains are read in loops, so only parentheses nest the parser (and the tree walks after it).
  RawExpr expression() {
    std::vector<RawExpr> operands;
    std::vector<SourceLocation> operators;
    operands.push_back(implication());
    while (peek().kind == Tok::Iff) {
      operators.push_back(take().location);
      operands.push_back(implication());
    }
    return balanced_iff(operands, operators, 0, operands.size());
  }

  // '<->' is associative, so a chain becomes a tree of logarithmic depth; up to three operands
  // it is the left-nested tree the grammar describes.
  static RawExpr balanced_iff(std::vector<RawExpr>& operands,
                              const std::vector<SourceLocation>& operators, std::size_t begin,
                              std::size_t end) {
    if (end - begin == 1) return std::move(operands[begin]);
    std::size_t mid = begin + (end - begin + 1) / 2;
    std::vector<RawExpr> kids;
    kids.push_back(balanced_iff(operands, operators, begin, mid));
    kids.push_back(balanced_iff(operands, operators, mid, end));
    return node(Op::Iff, operators[mid - 1], std::move(kids));
  }

  // a1 -> a2 -> ... -> an (right-associative) is (a1 & ... & an-1) -> an: one flat node.
  RawExpr implication() {
    SourceLocation first = peek().location;
    std::vector<RawExpr> premises;
    premises.push_back(disjunction());
    if (peek().kind != Tok::Implies) return std::move(premises.front());
    SourceLocation at = take().location;
    RawExpr conclusion = disjunction();
    while (accept(Tok::Implies)) {
      premises.push_back(std::move(conclusion));
      conclusion = disjunction();
    }
    std::vector<RawExpr> kids;
    kids.push_back(premises.size() == 1 ? std::move(premises.front())
                                        : node(Op::And, first, std::move(premises)));
    kids.push_back(std::move(conclusion));
    return node(Op::Implies, at, std::move(kids));
  }

  RawExpr disjunction() { return chain(Op::Or, Tok::Or, &Parser::conjunction); }
  RawExpr conjunction() { return chain(Op::And, Tok::And, &Parser::unary); }

  RawExpr chain(Op op, Tok tok, RawExpr (Parser::*operand)()) {
    SourceLocation at = peek().location;
    std::vector<RawExpr> items;
    items.push_back((this->*operand)());
    while (accept(tok)) items.push_back((this->*operand)());
    if (items.size() == 1) return std::move(items.front());
    return node(op, at, std::move(items));
  }

  // A run of '!' is counted, not recursed: '!!x' is x.
  RawExpr unary() {
    SourceLocation at = peek().location;
    bool negated = false;
    while (accept(Tok::Not)) negated = !negated;
    RawExpr operand = primary();
    if (!negated) return operand;
    std::vector<RawExpr> kids;
    kids.push_back(std::move(operand));
    return node(Op::Not, at, std::move(kids));
  }

  RawExpr primary() {
    const Token& t = peek();
    if (starts_comparison()) return comparison();
    if (accept(Tok::LParen)) {
      if (++depth_ > kMaxPolicyNesting) {
        fail(t, "nesting too deep (limit " + std::to_string(kMaxPolicyNesting) + ")", {},
             codes::kPolicyTooDeep);
      }
      RawExpr inner = expression();
      expect(Tok::RParen, "to close '('");
      --depth_;
      return inner;
    }
    if (t.kind != Tok::Name) {
      std::string found = t.kind == Tok::End ? "end of input" : "'" + t.text + "'";
      fail(t, "expected a name, 'true', 'false', '!' or '(', found " + found);
    }
    if (t.text == "true" || t.text == "false") {
      take();
      return RawExpr{t.text == "true" ? Op::True : Op::False, {}, t.location, {}};
    }
    if (is_deontic_operator(t)) {
      fail(t, "'" + t.text + "' is a deontic operator and can only appear in a policy head");
    }
    if (t.text == "exists") take();  // 'exists C' means the same as C
    RawName first = name("after 'exists'");
    std::string full = first.text;
    if (accept(Tok::Dot)) full += "." + name("for an attribute after '.'").text;
    return RawExpr{Op::Atom, full, first.location, {}};
  }

  static bool is_comparison(Tok k) {
    return k == Tok::Less || k == Tok::LessEq || k == Tok::Greater || k == Tok::GreaterEq ||
           k == Tok::EqEq || k == Tok::NotEq;
  }
  static bool is_arithmetic(Tok k) {
    return k == Tok::Plus || k == Tok::Minus || k == Tok::Star || is_comparison(k);
  }

  // closing_[i] is the index of the ')' matching a '(' at token i (or 0 when unmatched), so that
  // telling "(a + b) < 5" from "(a & b)" takes one look instead of a scan.
  void match_parentheses() {
    closing_.assign(tokens_.size(), 0);
    std::vector<std::size_t> open;
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      if (tokens_[i].kind == Tok::LParen) open.push_back(i);
      if (tokens_[i].kind == Tok::RParen && !open.empty()) {
        closing_[open.back()] = i;
        open.pop_back();
      }
    }
  }

  // A numeric comparison starts with a number, a '-', a name followed by arithmetic or a
  // comparison, or a parenthesised group followed by one.
  bool starts_comparison() const {
    const Token& t = peek();
    if (t.kind == Tok::Number || t.kind == Tok::Minus) return true;
    if (t.kind == Tok::Name) return is_arithmetic(peek(1).kind);
    if (t.kind != Tok::LParen || closing_[pos_] == 0) return false;
    std::size_t after = closing_[pos_] + 1;
    return after < tokens_.size() && is_arithmetic(tokens_[after].kind);
  }

  RawExpr comparison() {
    auto c = std::make_shared<RawComparison>();
    SourceLocation start = peek().location;
    c->lhs = sum();
    const Token& op = peek();
    if (!is_comparison(op.kind)) {
      std::string found = op.kind == Tok::End ? "end of input" : "'" + op.text + "'";
      fail(op, "expected a comparison ('<', '<=', '>', '>=', '==' or '!=') after the term, found " +
                   found);
    }
    c->location = take().location;
    c->op = comparison_op(op.kind);
    c->rhs = sum();
    if (is_comparison(peek().kind)) {
      fail(peek(), "comparisons do not chain; write 'a < x & x < b'");
    }
    RawExpr out{Op::Atom, {}, start, {}};
    out.comparison = std::move(c);
    return out;
  }

  static CmpOp comparison_op(Tok k) {
    switch (k) {
      case Tok::Less:
        return CmpOp::Less;
      case Tok::LessEq:
        return CmpOp::LessEq;
      case Tok::Greater:
        return CmpOp::Greater;
      case Tok::GreaterEq:
        return CmpOp::GreaterEq;
      case Tok::EqEq:
        return CmpOp::Equal;
      default:
        return CmpOp::NotEqual;
    }
  }

  // sum := product (('+' | '-') product)*, one flat node.
  RawTerm sum() {
    RawTerm out{RawTerm::Kind::Sum, {}, std::nullopt, peek().location, {}, {}};
    out.children.push_back(product());
    out.minus.push_back(false);
    while (peek().kind == Tok::Plus || peek().kind == Tok::Minus) {
      out.minus.push_back(take().kind == Tok::Minus);
      out.children.push_back(product());
    }
    if (out.children.size() == 1) return std::move(out.children.front());
    return out;
  }

  // product := signed ('*' signed)*, one flat node.
  RawTerm product() {
    RawTerm out{RawTerm::Kind::Product, {}, std::nullopt, peek().location, {}, {}};
    out.children.push_back(signed_factor());
    while (accept(Tok::Star)) out.children.push_back(signed_factor());
    if (out.children.size() == 1) return std::move(out.children.front());
    return out;
  }

  // A run of '-' is counted, not recursed.
  RawTerm signed_factor() {
    SourceLocation at = peek().location;
    bool negative = false;
    while (accept(Tok::Minus)) negative = !negative;
    RawTerm operand = factor();
    if (!negative) return operand;
    RawTerm out{RawTerm::Kind::Negate, {}, std::nullopt, at, {}, {}};
    out.children.push_back(std::move(operand));
    return out;
  }

  // factor := NUMBER [unit] | NAME | '(' sum ')'; a unit is a name, '%' or a quoted string.
  RawTerm factor() {
    const Token& t = peek();
    if (t.kind == Tok::Number) {
      take();
      RawTerm out{RawTerm::Kind::Number, t.text, std::nullopt, t.location, {}, {}};
      const Token& u = peek();
      if (u.kind == Tok::Percent || u.kind == Tok::String ||
          (u.kind == Tok::Name && !is_deontic_operator(u))) {
        out.unit = take().text;
      }
      return out;
    }
    if (t.kind == Tok::Name) {
      take();
      return RawTerm{RawTerm::Kind::Name, t.text, std::nullopt, t.location, {}, {}};
    }
    if (accept(Tok::LParen)) {
      if (++depth_ > kMaxPolicyNesting) {
        fail(t, "nesting too deep (limit " + std::to_string(kMaxPolicyNesting) + ")", {},
             codes::kPolicyTooDeep);
      }
      RawTerm out{RawTerm::Kind::Group, {}, std::nullopt, t.location, {}, {}};
      out.children.push_back(sum());
      expect(Tok::RParen, "to close '('");
      --depth_;
      return out;
    }
    std::string found = t.kind == Tok::End ? "end of input" : "'" + t.text + "'";
    fail(t, "expected a number, a numeric variable or '(' in the term, found " + found);
  }

  static std::string trim(std::string s) {
    auto first = s.find_first_not_of(" \t\r\n");
    auto last = s.find_last_not_of(" \t\r\n");
    return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
  }

  std::string_view text_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::vector<std::size_t> closing_;
  int depth_ = 0;  // open parentheses around the current token
  std::vector<Diagnostic>& diagnostics_;
};

void print_term(const RawTerm& t, std::string& out);

// A unit is written bare when the lexer reads it back as one token (a name or '%'), else quoted.
void print_unit(const std::string& unit, std::string& out) {
  bool name = !unit.empty() && !std::isdigit(static_cast<unsigned char>(unit[0]));
  for (char c : unit) name = name && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  bool bare = unit == "%" || (name && unit != "O" && unit != "F" && unit != "P" && unit != "and" &&
                              unit != "or" && unit != "not");
  out += bare ? " " + unit : " \"" + unit + "\"";
}

void print_term(const RawTerm& t, std::string& out) {
  switch (t.kind) {
    case RawTerm::Kind::Number:
      out += t.text;
      if (t.unit) print_unit(*t.unit, out);
      return;
    case RawTerm::Kind::Name:
      out += t.text;
      return;
    case RawTerm::Kind::Negate:
      out += "-";
      print_term(t.children.front(), out);
      return;
    case RawTerm::Kind::Group:
      out += "(";
      print_term(t.children.front(), out);
      out += ")";
      return;
    case RawTerm::Kind::Sum:
      for (std::size_t i = 0; i < t.children.size(); ++i) {
        if (i) out += t.minus[i] ? " - " : " + ";
        print_term(t.children[i], out);
      }
      return;
    case RawTerm::Kind::Product:
      for (std::size_t i = 0; i < t.children.size(); ++i) {
        if (i) out += " * ";
        print_term(t.children[i], out);
      }
      return;
  }
}

}  // namespace

std::string comparison_name(const RawComparison& comparison) {
  std::string out;
  print_term(comparison.lhs, out);
  out += std::string(" ") + to_string(comparison.op) + " ";
  print_term(comparison.rhs, out);
  return out;
}

RawFile parse_file_syntax(std::string_view text, const std::string& file,
                          std::vector<Diagnostic>& diagnostics) {
  return Parser(text, tokenize(text, {file, 1, 1}), diagnostics).file();
}

std::optional<RawExpr> parse_expression_syntax(std::string_view text, const SourceLocation& start,
                                               std::vector<Diagnostic>& diagnostics) {
  return Parser(text, tokenize(text, start), diagnostics).whole_expression();
}

}  // namespace pdbt::logic::detail
