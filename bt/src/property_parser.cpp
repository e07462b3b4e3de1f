// Recursive-descent parser of tick formulas (property.hpp). It accepts the policy language's
// operators, synonyms and precedence (docs/policy-language.md) plus comparisons and the
// property functions; every error is located inside the mission file.
#include <algorithm>
#include <cctype>
#include <string>

#include "mission_comparisons.hpp"
#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/property.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/suggest.hpp"
#include "property_lexer.hpp"

namespace pdbt::bt {

namespace {
using detail::PTok;
using detail::PToken;

class FormulaParser {
 public:
  FormulaParser(std::vector<PToken> tokens, const PropertyScope& scope,
                std::vector<logic::Diagnostic>& diagnostics)
      : tokens_(std::move(tokens)), scope_(scope), diagnostics_(diagnostics) {}

  bool run(Formula& out) {
    int root = iff();
    if (failed_) return false;
    if (peek().kind != PTok::End)
      return error(peek(),
                   "expected an operator or the end of the "
                   "formula, found '" +
                       peek().text + "'");
    out.nodes = std::move(nodes_);
    out.root = root;
    return true;
  }

 private:
  const PToken& peek() const { return tokens_[pos_]; }
  const PToken& take() { return tokens_[pos_ < tokens_.size() - 1 ? pos_++ : pos_]; }
  bool accept(PTok kind) {
    if (peek().kind != kind) return false;
    take();
    return true;
  }

  bool error(const PToken& at, std::string message, std::string suggestion = {},
             const char* code = codes::kPropertySyntax) {
    if (!failed_) {
      diagnostics_.push_back(
          {logic::Severity::Error, at.location, std::move(message), std::move(suggestion), code});
    }
    failed_ = true;
    return false;
  }

  int add(FormulaNode node) {
    nodes_.push_back(node);
    return static_cast<int>(nodes_.size()) - 1;
  }
  int binary(FormulaOp op, int lhs, int rhs) { return add({op, Compare::Eq, 0, 0, lhs, rhs}); }

  // Chains of one operator are read in loops and built as balanced trees (and, or, iff are
  // associative), so only parentheses nest the parser and the walks over the formula.
  int iff() { return balanced(FormulaOp::Iff, chain(PTok::Iff, &FormulaParser::implies)); }

  // a1 -> a2 -> ... -> an (right-associative) is (a1 & ... & an-1) -> an.
  int implies() {
    std::vector<int> operands = chain(PTok::Implies, &FormulaParser::disjunction);
    if (operands.size() == 1) return operands.front();
    int conclusion = operands.back();
    operands.pop_back();
    return binary(FormulaOp::Implies, balanced(FormulaOp::And, operands), conclusion);
  }
  int disjunction() {
    return balanced(FormulaOp::Or, chain(PTok::Or, &FormulaParser::conjunction));
  }
  int conjunction() { return balanced(FormulaOp::And, chain(PTok::And, &FormulaParser::unary)); }

  std::vector<int> chain(PTok separator, int (FormulaParser::*operand)()) {
    std::vector<int> operands{(this->*operand)()};
    while (!failed_ && accept(separator)) operands.push_back((this->*operand)());
    return operands;
  }

  // Up to three operands this is the left-nested tree the grammar describes.
  int balanced(FormulaOp op, const std::vector<int>& operands) {
    return balanced(op, operands, 0, operands.size());
  }
  int balanced(FormulaOp op, const std::vector<int>& operands, std::size_t begin, std::size_t end) {
    if (end - begin == 1) return operands[begin];
    std::size_t mid = begin + (end - begin + 1) / 2;
    int lhs = balanced(op, operands, begin, mid);
    return binary(op, lhs, balanced(op, operands, mid, end));
  }

  // A run of '!' is counted, not recursed: '!!x' is x.
  int unary() {
    bool negated = false;
    while (accept(PTok::Not)) negated = !negated;
    int operand = primary();
    return negated ? add({FormulaOp::Not, Compare::Eq, 0, 0, operand, -1}) : operand;
  }

  int primary() {
    if (failed_) return 0;
    const PToken& token = take();
    switch (token.kind) {
      case PTok::LParen: {
        if (++nesting_ > kMaxFormulaNesting) {
          error(token, "nesting too deep (limit " + std::to_string(kMaxFormulaNesting) + ")", {},
                codes::kPropertyTooDeep);
          return 0;
        }
        int inner = iff();
        if (!failed_ && !accept(PTok::RParen)) error(peek(), "expected ')' here");
        --nesting_;
        return inner;
      }
      case PTok::Name:
        return name(token);
      default:
        error(token, token.kind == PTok::End ? "expected a formula, found the end of the text"
                                             : "expected a formula, found '" + token.text + "'");
        return 0;
    }
  }

  int name(const PToken& token) {
    const std::string& word = token.text;
    if (word == "true") return add({FormulaOp::True});
    if (word == "false") return add({FormulaOp::False});
    if (word == "exists" && peek().kind == PTok::Name) return atom(take());
    if (word == "ticks") return ticks(token);
    if (peek().kind == PTok::LParen) return function(token);
    if (peek().kind >= PTok::Eq && peek().kind <= PTok::Ge) return variable(token);
    return atom(token);
  }

  int atom(const PToken& token) {
    auto index = scope_.policies ? scope_.policies->find_atom(token.text) : std::nullopt;
    if (!index && scope_.policies && scope_.policies->find_number(token.text)) {
      error(token, "'" + token.text + "' is a number: compare it with a constant ('" + token.text +
                       " < 10')");
      return 0;
    }
    if (!index) {
      std::vector<std::string> names =
          scope_.policies ? scope_.policies->atom_names() : std::vector<std::string>{};
      for (const auto& [var, slot] : scope_.variables) names.push_back(var);
      error(token, "unknown atom '" + token.text + "'", logic::closest_name(token.text, names));
      return 0;
    }
    return add({FormulaOp::Atom, Compare::Eq, *index, 0, -1, -1});
  }

  bool comparison(Compare& out) {
    const PToken& token = take();
    switch (token.kind) {
      case PTok::Eq:
        out = Compare::Eq;
        return true;
      case PTok::Ne:
        out = Compare::Ne;
        return true;
      case PTok::Lt:
        out = Compare::Lt;
        return true;
      case PTok::Le:
        out = Compare::Le;
        return true;
      case PTok::Gt:
        out = Compare::Gt;
        return true;
      case PTok::Ge:
        out = Compare::Ge;
        return true;
      default:
        return error(token, "expected a comparison (== != < <= > >=), found '" + token.text + "'");
    }
  }

  bool integer(std::int32_t& out) {
    bool negative = accept(PTok::Minus);
    const PToken& token = take();
    if (token.kind != PTok::Number)
      return error(token, "expected a number, found '" + token.text + "'");
    if (token.text.find('.') != std::string::npos)
      return error(token, "expected an integer, found '" + token.text + "'");
    try {
      long long v = std::stoll(token.text);
      if (v > 1'000'000'000) return error(token, "number out of range");
      out = static_cast<std::int32_t>(negative ? -v : v);
      return true;
    } catch (...) {
      return error(token, "number out of range");
    }
  }

  int ticks(const PToken&) {
    FormulaNode node{FormulaOp::Ticks};
    if (!comparison(node.compare) || !integer(node.value)) return 0;
    return add(node);
  }

  // `battery < 10`: the comparison atom load_mission added to the policies.
  int number_comparison(const PToken& token) {
    auto text = detail::property_comparison(tokens_, pos_ - 1, *scope_.policies);
    if (!text) {
      error(token, "'" + token.text + "' is a number: compare it with a constant ('" + token.text +
                       " < 10')");
      return 0;
    }
    auto expr = logic::parse_expression(*text, *scope_.policies, token.location);
    if (!expr.ok() || expr.value->op() != logic::Op::Atom) {
      error(token, "the comparison '" + *text + "' is no atom of the mission's policies");
      return 0;
    }
    pos_ += tokens_[pos_ + 1].kind == PTok::Minus ? 3 : 2;
    return add({FormulaOp::Atom, Compare::Eq, expr.value->atom_index(), 0, -1, -1});
  }

  int variable(const PToken& token) {
    // A mission variable of the same name keeps its meaning (it came first).
    const bool is_variable = std::any_of(scope_.variables.begin(), scope_.variables.end(),
                                         [&](const auto& v) { return v.first == token.text; });
    if (!is_variable && scope_.policies && scope_.policies->find_number(token.text))
      return number_comparison(token);
    FormulaNode node{FormulaOp::Variable};
    bool found = false;
    for (const auto& [var, slot] : scope_.variables) {
      if (var == token.text) node.index = slot, found = true;
    }
    if (!found) {
      std::vector<std::string> names;
      for (const auto& [var, slot] : scope_.variables) names.push_back(var);
      error(token, "unknown variable '" + token.text + "'", logic::closest_name(token.text, names));
      return 0;
    }
    if (!comparison(node.compare)) return 0;
    if (peek().kind == PTok::Name) {
      const PToken& value = take();
      for (const auto& [name, v] : scope_.enums) {
        if (name == value.text) return node.value = v, add(node);
      }
      std::vector<std::string> names;
      for (const auto& [name, v] : scope_.enums) names.push_back(name);
      error(value, "unknown value '" + value.text + "'", logic::closest_name(value.text, names));
      return 0;
    }
    if (!integer(node.value)) return 0;
    return add(node);
  }

  int function(const PToken& token) {
    const std::string& word = token.text;
    FormulaOp op;
    if (word == "forbidden")
      op = FormulaOp::Forbidden;
    else if (word == "obliged")
      op = FormulaOp::Obliged;
    else if (word == "permitted")
      op = FormulaOp::Permitted;
    else if (word == "conflict")
      op = FormulaOp::Conflict;
    else if (word == "executing")
      op = FormulaOp::Executing;
    else if (word == "status")
      return status(token);
    else {
      error(token, "unknown function '" + word + "'",
            logic::closest_name(
                word, {"forbidden", "obliged", "permitted", "conflict", "executing", "status"}));
      return 0;
    }
    take();  // (
    if (op == FormulaOp::Conflict && accept(PTok::RParen)) return add({FormulaOp::AnyConflict});
    const PToken& arg = take();
    if (arg.kind != PTok::Name) {
      error(arg, "expected an action name, found '" + arg.text + "'");
      return 0;
    }
    auto action = scope_.policies ? scope_.policies->find_action(arg.text) : std::nullopt;
    if (!action) {
      error(arg, "unknown action '" + arg.text + "'",
            scope_.policies ? logic::closest_name(arg.text, scope_.policies->action_names()) : "");
      return 0;
    }
    if (!accept(PTok::RParen)) {
      error(peek(), "expected ')' here");
      return 0;
    }
    return add({op, Compare::Eq, *action, 0, -1, -1});
  }

  int status(const PToken& token) {
    take();  // (
    if (!scope_.tree) {
      error(token, "status() needs the mission's tree");
      return 0;
    }
    const PToken& arg = take();
    if (arg.kind != PTok::Name) {
      error(arg, "expected a node name, found '" + arg.text + "'");
      return 0;
    }
    int node = resolve_node(arg);
    if (node < 0) return 0;
    if (!accept(PTok::RParen)) {
      error(peek(), "expected ')' here");
      return 0;
    }
    FormulaNode out{FormulaOp::NodeStatus, Compare::Eq, node, 0, -1, -1};
    if (!comparison(out.compare)) return 0;
    if (out.compare != Compare::Eq && out.compare != Compare::Ne) {
      error(token, "status() compares only with == or !=");
      return 0;
    }
    const PToken& value = take();
    auto parsed = parse_status(value.text);
    if (value.kind != PTok::Name || !parsed) {
      error(value,
            "expected IDLE, RUNNING, SUCCESS, FAILURE or SKIPPED, found '" + value.text + "'",
            logic::closest_name(value.text, {"IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED"}));
      return 0;
    }
    out.value = static_cast<std::int32_t>(*parsed);
    return add(out);
  }

  // A node by name attribute, else by unique ID, else by path; `root` is node 0.
  int resolve_node(const PToken& arg) {
    const Tree& tree = *scope_.tree;
    if (arg.text == "root") return 0;
    for (const auto& match : {&Node::name, &Node::id, &Node::path}) {
      int found = -1, count = 0;
      for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
        if (tree.nodes[i].*match == arg.text) found = static_cast<int>(i), ++count;
      }
      if (count == 1) return found;
      if (count > 1) {
        error(arg, "node '" + arg.text + "' is ambiguous (" + std::to_string(count) +
                       " nodes); give it a unique name attribute or use its path");
        return -1;
      }
    }
    std::vector<std::string> names;
    for (const auto& node : tree.nodes) {
      if (!node.name.empty()) names.push_back(node.name);
      names.push_back(node.id);
    }
    error(arg, "unknown node '" + arg.text + "'", logic::closest_name(arg.text, names));
    return -1;
  }

  std::vector<PToken> tokens_;
  std::size_t pos_ = 0;
  const PropertyScope& scope_;
  std::vector<logic::Diagnostic>& diagnostics_;
  std::vector<FormulaNode> nodes_;
  int nesting_ = 0;  // open parentheses
  bool failed_ = false;
};
}  // namespace

logic::Result<Formula> parse_formula(std::string_view text, const PropertyScope& scope,
                                     const logic::SourceLocation& start) {
  logic::Result<Formula> result;
  std::vector<PToken> tokens = detail::tokenize_property(text, start);
  for (const auto& token : tokens) {
    if (token.kind == PTok::Invalid) {
      result.diagnostics.push_back({logic::Severity::Error,
                                    token.location,
                                    "unexpected character '" + token.text + "' in a formula",
                                    {},
                                    codes::kPropertySyntax});
      return result;
    }
  }
  Formula formula;
  formula.text = std::string(text);
  formula.location = start;
  FormulaParser parser(std::move(tokens), scope, result.diagnostics);
  if (parser.run(formula)) result.value = std::move(formula);
  return result;
}

}  // namespace pdbt::bt
