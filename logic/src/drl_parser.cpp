// Recursive-descent parser of the DRL subset: package/import lines, rules with attributes,
// `when` conditional elements and `then` consequences.
#include <algorithm>
#include <iterator>
#include <utility>

#include "drl_syntax.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/drl.hpp"

namespace pdbt::logic::drl {
namespace {

// Writes tokens back as text: spaces between words, none around punctuation.
std::string join_tokens(const std::vector<Token>& tokens) {
  std::string out;
  for (size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    std::string piece = t.kind == TokenKind::String ? "\"" + t.text + "\"" : t.text;
    bool tight =
        t.text == "." || t.text == "(" || t.text == ")" || t.text == "," || t.text == ";" ||
        (i > 0 &&
         (tokens[i - 1].text == "." || tokens[i - 1].text == "(" || tokens[i - 1].text == "!"));
    if (t.kind == TokenKind::String) tight = i > 0 && tokens[i - 1].text == "(";
    if (!out.empty() && !tight) out += ' ';
    out += piece;
  }
  return out;
}

class Parser {
 public:
  Parser(std::vector<Token> tokens, const std::string& file)
      : tokens_(std::move(tokens)), file_(file) {}

  Result<RuleFile> run() {
    Result<RuleFile> result;
    RuleFile rules;
    while (!at_end() && !failed_) parse_item(rules);
    result.diagnostics = std::move(diagnostics_);
    if (!failed_) {
      result.diagnostics.insert(result.diagnostics.end(), rules.notes.begin(), rules.notes.end());
      rules.notes.clear();
      result.value = std::move(rules);
    }
    return result;
  }

 private:
  const Token& peek(size_t ahead = 0) const {
    size_t i = pos_ + ahead;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  bool at_end() const { return peek().kind == TokenKind::End; }
  Token take() {
    Token t = peek();
    if (!at_end()) ++pos_;
    return t;
  }
  bool is_word(const Token& t, std::string_view word) const {
    return t.kind == TokenKind::Identifier && t.text == word;
  }
  bool is_symbol(const Token& t, std::string_view symbol) const {
    return t.kind == TokenKind::Symbol && t.text == symbol;
  }
  void fail(const Token& at, std::string message, const char* code = codes::kDrlSyntax) {
    if (failed_) return;
    failed_ = true;
    diagnostics_.push_back(
        {Severity::Error, {file_, at.line, at.column}, std::move(message), "", code});
  }

  // Counts the open '(' groups of a condition while one is parsed.
  struct Nesting {
    explicit Nesting(int& depth) : depth_(++depth) {}
    ~Nesting() { --depth_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;
    int& depth_;
  };
  void note(RuleFile& rules, const Token& at, std::string message) {
    rules.notes.push_back({Severity::Warning,
                           {file_, at.line, at.column},
                           std::move(message),
                           "",
                           codes::kDrlIgnored});
  }
  bool expect_symbol(std::string_view symbol, std::string_view context) {
    if (is_symbol(peek(), symbol)) {
      take();
      return true;
    }
    fail(peek(), "expected '" + std::string(symbol) + "' " + std::string(context) + ", found " +
                     describe(peek()));
    return false;
  }
  static std::string describe(const Token& t) {
    if (t.kind == TokenKind::End) return "end of file";
    return "'" + t.text + "'";
  }

  // The rest of a line-oriented declaration (`package a.b;`, `import x.Y`): up to ';' or the
  // end of the line the keyword stands on.
  std::string rest_of_line(int line) {
    std::vector<Token> parts;
    while (!at_end() && peek().line == line && !is_symbol(peek(), ";")) parts.push_back(take());
    if (is_symbol(peek(), ";")) take();
    return join_tokens(parts);
  }

  void skip_to_end_keyword(const Token& start) {
    while (!at_end() && !is_word(peek(), "end")) take();
    if (at_end()) return fail(start, "'" + start.text + "' without a matching 'end'");
    take();
  }

  void skip_braced_block(const Token& start) {
    while (!at_end() && !is_symbol(peek(), "{")) take();
    int depth = 0;
    do {
      if (at_end()) return fail(start, "unbalanced braces in '" + start.text + "'");
      if (is_symbol(peek(), "{")) ++depth;
      if (is_symbol(peek(), "}")) --depth;
      take();
    } while (depth > 0);
  }

  void parse_item(RuleFile& rules) {
    Token t = take();
    if (is_word(t, "package")) {
      rules.package = rest_of_line(t.line);
    } else if (is_word(t, "import")) {
      rules.imports.push_back(rest_of_line(t.line));
    } else if (is_word(t, "global") || is_word(t, "dialect")) {
      note(rules, t, "'" + t.text + "' declaration ignored");
      rest_of_line(t.line);
    } else if (is_word(t, "declare") || is_word(t, "query")) {
      note(rules, t, "'" + t.text + "' block ignored");
      skip_to_end_keyword(t);
    } else if (is_word(t, "function")) {
      note(rules, t, "'function' ignored");
      skip_braced_block(t);
    } else if (is_word(t, "rule")) {
      parse_rule(rules, t);
    } else {
      fail(t, "expected 'rule', 'package' or 'import', found " + describe(t));
    }
  }

  void parse_rule(RuleFile& rules, const Token& keyword) {
    Rule rule;
    rule.start = keyword;
    rule.name_token = peek();
    if (peek().kind != TokenKind::String && peek().kind != TokenKind::Identifier) {
      return fail(peek(), "expected a rule name after 'rule', found " + describe(peek()));
    }
    rule.name = take().text;
    if (is_word(peek(), "extends")) {
      note(rules, peek(), "'extends' ignored: the parent rule's conditions are not imported");
      take();
      take();
    }
    while (!failed_ && !is_word(peek(), "when")) parse_attribute(rule);
    if (failed_) return;
    take();  // when
    while (!failed_ && !is_word(peek(), "then")) {
      if (at_end()) return fail(keyword, "rule \"" + rule.name + "\" has no 'then'");
      if (auto condition = parse_or()) rule.conditions.push_back(std::move(condition));
    }
    if (failed_) return;
    take();  // then
    while (!failed_ && !is_word(peek(), "end")) {
      if (at_end()) return fail(keyword, "rule \"" + rule.name + "\" has no 'end'");
      parse_statement(rule);
    }
    if (failed_) return;
    take();  // end
    rules.rules.push_back(std::move(rule));
  }

  void parse_attribute(Rule& rule) {
    if (at_end()) return fail(rule.start, "rule \"" + rule.name + "\" has no 'when'");
    if (is_symbol(peek(), ",")) {
      take();
      return;
    }
    if (is_symbol(peek(), "@")) {  // annotation: @name or @name(...)
      take();
      take();
      if (is_symbol(peek(), "(")) skip_parenthesised();
      return;
    }
    if (peek().kind != TokenKind::Identifier) {
      return fail(peek(), "expected a rule attribute or 'when', found " + describe(peek()));
    }
    Attribute attribute;
    attribute.start = peek();
    attribute.name = take().text;
    while (is_symbol(peek(), "-") && peek(1).kind == TokenKind::Identifier &&
           peek().line == attribute.start.line) {  // no-loop, agenda-group, lock-on-active
      take();
      attribute.name += "-" + take().text;
    }
    if (is_symbol(peek(), "-") && peek(1).kind == TokenKind::Number) {
      take();
      attribute.value = "-" + take().text;
    } else if (peek().kind == TokenKind::Number || peek().kind == TokenKind::String ||
               is_word(peek(), "true") || is_word(peek(), "false")) {
      attribute.value = take().text;
    } else if (is_symbol(peek(), "(")) {
      std::vector<Token> inner = skip_parenthesised();
      attribute.value = join_tokens(inner);
    }
    rule.attributes.push_back(std::move(attribute));
  }

  // Consumes a balanced '(' ... ')' and returns the tokens inside.
  std::vector<Token> skip_parenthesised() {
    std::vector<Token> inner;
    Token open = take();
    int depth = 1;
    while (depth > 0) {
      if (at_end()) {
        fail(open, "unbalanced parenthesis");
        return inner;
      }
      if (is_symbol(peek(), "(")) ++depth;
      if (is_symbol(peek(), ")") && --depth == 0) break;
      inner.push_back(take());
    }
    take();
    return inner;
  }

  // ---- conditional elements ----
  ConditionPtr make(Condition::Kind kind, const Token& start) {
    auto c = std::make_shared<Condition>();
    c->kind = kind;
    c->start = start;
    return c;
  }

  // `or` / `||` joins `and` / `&&` groups: `and` binds tighter, as in DRL.
  ConditionPtr parse_or() { return parse_binary(Condition::Kind::Or, "or", "||"); }
  ConditionPtr parse_and() { return parse_binary(Condition::Kind::And, "and", "&&"); }

  ConditionPtr parse_binary(Condition::Kind kind, std::string_view word, std::string_view symbol) {
    auto operand = [&] { return kind == Condition::Kind::Or ? parse_and() : parse_unary(); };
    ConditionPtr first = operand();
    auto at_operator = [&] { return is_word(peek(), word) || is_symbol(peek(), symbol); };
    if (!first || !at_operator()) return first;
    ConditionPtr node = make(kind, first->start);
    node->children.push_back(first);
    while (!failed_ && at_operator()) {
      take();
      if (auto next = operand()) node->children.push_back(next);
    }
    return failed_ ? nullptr : node;
  }

  ConditionPtr parse_unary() {
    const Token start = peek();
    if (is_word(start, "not") || is_word(start, "exists")) {
      take();
      ConditionPtr node =
          make(is_word(start, "not") ? Condition::Kind::Not : Condition::Kind::Exists, start);
      ConditionPtr target = parse_target();
      if (!target) return nullptr;
      node->children.push_back(target);
      return node;
    }
    if (is_word(start, "eval")) {
      take();
      if (!is_symbol(peek(), "(")) return fail(peek(), "expected '(' after 'eval'"), nullptr;
      ConditionPtr node = make(Condition::Kind::Eval, start);
      node->text = "eval(" + join_tokens(skip_parenthesised()) + ")";
      return failed_ ? nullptr : node;
    }
    for (std::string_view unsupported : {"forall", "accumulate", "collect", "from", "over"}) {
      if (is_word(start, unsupported)) {
        fail(start,
             "'" + start.text + "' is not in the supported DRL subset (docs/drools-import.md)");
        return nullptr;
      }
    }
    return parse_target();
  }

  // A parenthesised group (infix or prefix `(or A B)`) or a pattern.
  ConditionPtr parse_target() {
    const Token start = peek();
    if (is_symbol(start, "(")) {
      take();
      Nesting nesting(depth_);
      if (depth_ > kMaxDrlNesting) {
        fail(start, "nesting too deep (limit " + std::to_string(kMaxDrlNesting) + ")",
             codes::kDrlTooDeep);
        return nullptr;
      }
      if ((is_word(peek(), "or") || is_word(peek(), "and")) && !is_symbol(peek(1), "(")) {
        return parse_prefix_group(start);
      }
      ConditionPtr inner = parse_or();
      if (!inner || !expect_symbol(")", "to close the group")) return nullptr;
      return inner;
    }
    return parse_pattern();
  }

  ConditionPtr parse_prefix_group(const Token& start) {
    ConditionPtr node =
        make(is_word(peek(), "or") ? Condition::Kind::Or : Condition::Kind::And, start);
    take();
    while (!failed_ && !is_symbol(peek(), ")")) {
      if (at_end()) return fail(start, "unclosed '('"), nullptr;
      if (auto child = parse_unary()) node->children.push_back(child);
    }
    take();
    if (node->children.empty()) return fail(start, "empty group"), nullptr;
    if (node->children.size() == 1) return node->children[0];
    return failed_ ? nullptr : node;
  }

  ConditionPtr parse_pattern() {
    ConditionPtr node = make(Condition::Kind::Pattern, peek());
    Pattern& pattern = node->pattern;
    if (peek().kind == TokenKind::Variable) {
      pattern.binding_token = take();
      pattern.binding = pattern.binding_token.text;
      if (!expect_symbol(":", "after the variable " + pattern.binding)) return nullptr;
    }
    static constexpr std::string_view kKeywords[] = {"then", "end", "when", "not", "exists",
                                                     "and",  "or",  "eval", "rule"};
    bool keyword =
        std::find(std::begin(kKeywords), std::end(kKeywords), peek().text) != std::end(kKeywords);
    if (peek().kind != TokenKind::Identifier || keyword) {
      fail(peek(), "expected a pattern such as 'Robot()', found " + describe(peek()));
      return nullptr;
    }
    pattern.class_token = take();
    pattern.class_name = pattern.class_token.text;
    while (is_symbol(peek(), ".") && peek(1).kind == TokenKind::Identifier) {  // qualified name
      take();
      pattern.class_name = take().text;
    }
    if (!is_symbol(peek(), "(")) {
      fail(peek(), "expected '(' after the pattern class " + pattern.class_name + ", found " +
                       describe(peek()));
      return nullptr;
    }
    for (auto& part : split_constraints(skip_parenthesised())) {
      pattern.constraints.push_back(classify_constraint(part));
    }
    if (is_word(peek(), "from") || is_word(peek(), "over")) {
      fail(peek(),
           "'" + peek().text + "' is not in the supported DRL subset (docs/drools-import.md)");
      return nullptr;
    }
    return failed_ ? nullptr : node;
  }

  static std::vector<std::vector<Token>> split_constraints(const std::vector<Token>& inner) {
    std::vector<std::vector<Token>> parts;
    if (inner.empty()) return parts;
    parts.emplace_back();
    int depth = 0;
    for (const Token& t : inner) {
      if (t.kind == TokenKind::Symbol && (t.text == "(" || t.text == "[")) ++depth;
      if (t.kind == TokenKind::Symbol && (t.text == ")" || t.text == "]")) --depth;
      if (depth == 0 && t.kind == TokenKind::Symbol && t.text == ",") {
        parts.emplace_back();
      } else {
        parts.back().push_back(t);
      }
    }
    return parts;
  }

  Constraint classify_constraint(const std::vector<Token>& part) const {
    Constraint c;
    c.start = part.empty() ? peek() : part.front();
    c.text = join_tokens(part);
    auto ident = [&](size_t i) { return i < part.size() && part[i].kind == TokenKind::Identifier; };
    auto boolean = [&](size_t i) { return is_word(part[i], "true") || is_word(part[i], "false"); };
    if (part.size() == 1 && ident(0)) {
      c.kind = Constraint::Kind::Boolean;
      c.field = part[0].text;
    } else if (part.size() == 2 && is_symbol(part[0], "!") && ident(1)) {
      c.kind = Constraint::Kind::Boolean;
      c.field = part[1].text;
      c.value = false;
    } else if (part.size() == 3 && ident(0) &&
               (is_symbol(part[1], "==") || is_symbol(part[1], "!="))) {
      bool equal = is_symbol(part[1], "==");
      if (boolean(2)) {
        c.kind = Constraint::Kind::Boolean;
        c.field = part[0].text;
        c.value = is_word(part[2], "true") == equal;
      } else if (part[2].kind == TokenKind::Variable && equal) {
        c.kind = Constraint::Kind::Variable;
        c.field = part[0].text;
        c.variable = part[2].text;
        c.variable_token = part[2];
      }
    }
    if (c.kind == Constraint::Kind::Other) c.field = ident(0) ? part[0].text : "";
    return c;
  }

  // ---- consequences ----
  void parse_statement(Rule& rule) {
    std::vector<Token> tokens;
    int depth = 0;
    while (!at_end()) {
      if (depth == 0 && is_word(peek(), "end")) break;
      Token t = take();
      if (t.kind == TokenKind::Symbol && (t.text == "(" || t.text == "{" || t.text == "[")) ++depth;
      if (t.kind == TokenKind::Symbol && (t.text == ")" || t.text == "}" || t.text == "]")) --depth;
      if (depth == 0 && is_symbol(t, ";")) break;
      tokens.push_back(t);
      if (depth == 0 && is_symbol(t, "}")) break;
    }
    if (depth != 0)
      return fail(tokens.empty() ? rule.start : tokens.front(),
                  "unbalanced brackets in the consequence");
    if (!tokens.empty()) rule.consequence.push_back(classify_statement(tokens));
  }

  // Reads `new Type(args)` starting at tokens[i]; returns false if it is not that form.
  static bool read_new(const std::vector<Token>& tokens, size_t i, size_t end, Statement& s) {
    if (i + 3 > end || tokens[i].text != "new" || tokens[i + 1].kind != TokenKind::Identifier ||
        tokens[i + 2].text != "(" || tokens[end - 1].text != ")") {
      return false;
    }
    s.type = tokens[i + 1].text;
    s.type_token = tokens[i + 1];
    bool expect_argument = true;
    for (size_t k = i + 3; k + 1 < end; ++k) {
      if (tokens[k].text == ",") {
        expect_argument = true;
      } else if (expect_argument) {
        s.arguments.push_back(tokens[k]);
        expect_argument = false;
      } else {
        return false;  // an argument of several tokens: not a plain decision constructor
      }
    }
    return true;
  }

  Statement classify_statement(const std::vector<Token>& t) const {
    Statement s;
    s.start = t.front();
    s.text = join_tokens(t);
    size_t n = t.size();
    size_t first = (n > 0 && t[0].text == "final") ? 1 : 0;
    // Type name = new Type(args)
    if (n >= first + 6 && t[first].kind == TokenKind::Identifier &&
        t[first + 1].kind == TokenKind::Identifier && t[first + 2].text == "=" &&
        read_new(t, first + 3, n, s)) {
      s.kind = Statement::Kind::Declare;
      s.name = t[first + 1].text;
      s.name_token = t[first + 1];
      return s;
    }
    s.arguments.clear();
    bool insert = n >= 4 && (t[0].text == "insert" || t[0].text == "insertLogical") &&
                  t[1].text == "(" && t[n - 1].text == ")";
    if (insert && n == 4 && t[2].kind == TokenKind::Identifier) {
      s.kind = Statement::Kind::Insert;
      s.name = t[2].text;
      s.name_token = t[2];
      return s;
    }
    if (insert && read_new(t, 2, n - 1, s)) {
      s.kind = Statement::Kind::InsertNew;
      return s;
    }
    s.arguments.clear();
    s.kind = Statement::Kind::Other;
    return s;
  }

  std::vector<Token> tokens_;
  const std::string& file_;
  size_t pos_ = 0;
  int depth_ = 0;  // open '(' groups around the current condition
  bool failed_ = false;
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace

Result<RuleFile> parse_drl(std::string_view text, const std::string& file) {
  Result<RuleFile> result;
  auto tokens = lex_drl(text, file);
  if (!tokens.ok()) {
    result.diagnostics = std::move(tokens.diagnostics);
    return result;
  }
  return Parser(std::move(*tokens.value), file).run();
}

}  // namespace pdbt::logic::drl
