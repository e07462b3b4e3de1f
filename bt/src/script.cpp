// Compiler and interpreter of the script subset (script.hpp).
#include "pdbt/bt/script.hpp"

#include <cctype>
#include <limits>

#include "pdbt/bt/diagnostic_codes.hpp"
namespace pdbt::bt {
namespace {

enum class Tok { End, Int, Str, Ident, Op, Bad };

struct Token {
  Tok kind = Tok::End;
  std::string text;
  std::int64_t value = 0;
};

class Compiler {
 public:
  Compiler(std::string_view text, const logic::SourceLocation& start, const ScriptEnvironment& env)
      : text_(text), start_(start), env_(env) {
    advance();
  }

  logic::Result<Script> run() {
    logic::Result<Script> result;
    script_.text = std::string(text_);
    script_.location = start_;
    bool first = true;
    while (ok_ && tok_.kind != Tok::End) {
      if (!first) emit(ScriptOpCode::Pop);
      first = false;
      statement();
      if (!ok_) break;
      if (is_op(";")) {
        advance();
      } else if (tok_.kind != Tok::End) {
        fail("expected ';' or the end of the script, found '" + tok_.text + "'");
      }
    }
    if (first) emit(ScriptOpCode::Const, 0);
    if (ok_ && script_.max_stack > 48) fail("expression nested too deeply");
    if (!ok_) {
      result.diagnostics.push_back({logic::Severity::Error, start_, error_, {}, error_code_});
      return result;
    }
    result.value = std::move(script_);
    return result;
  }

 private:
  void fail(std::string message, const char* code = codes::kTreeScript) {
    if (!ok_) return;
    ok_ = false;
    error_code_ = code;
    error_ = "script '" + std::string(text_) + "': " + std::move(message);
  }
  bool is_op(std::string_view op) const { return tok_.kind == Tok::Op && tok_.text == op; }

  void advance() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    tok_ = Token{};
    if (pos_ >= text_.size()) return;
    char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c))) return lex_number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '@') return lex_ident();
    if (c == '\'' || c == '"') return lex_string(c);
    static const char* ops[] = {":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&",
                                "||", "=",  "<",  ">",  "!",  "+",  "-",  "*",  "/",  "(",
                                ")",  ";",  "?",  ":",  "&",  "|",  "^",  "~",  "%",  ","};
    for (const char* op : ops) {
      std::string_view o(op);
      if (text_.substr(pos_, o.size()) == o) {
        tok_ = {Tok::Op, std::string(o), 0};
        pos_ += o.size();
        return;
      }
    }
    tok_ = {Tok::Bad, std::string(1, c), 0};
    ++pos_;
  }
  void lex_number() {
    std::size_t start = pos_;
    while (pos_ < text_.size() && std::isalnum(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '.') {
      while (pos_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.'))
        ++pos_;
      tok_ = {Tok::Bad, std::string(text_.substr(start, pos_ - start)), 0};
      return fail("floating-point literal '" + tok_.text + "' is outside pdbt's integer subset");
    }
    std::string digits(text_.substr(start, pos_ - start));
    std::int64_t v = 0;
    bool hex = digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X');
    for (std::size_t i = hex ? 2 : 0; i < digits.size(); ++i) {
      int d = std::isdigit(static_cast<unsigned char>(digits[i])) ? digits[i] - '0'
              : hex && std::isxdigit(static_cast<unsigned char>(digits[i]))
                  ? std::tolower(digits[i]) - 'a' + 10
                  : -1;
      if (d < 0) return fail("malformed number '" + digits + "'");
      v = v * (hex ? 16 : 10) + d;
      if (v > std::numeric_limits<std::int32_t>::max())
        return fail("integer '" + digits + "' out of range");
    }
    tok_ = {Tok::Int, digits, v};
  }
  void lex_ident() {
    std::size_t start = pos_++;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) ||
                                   text_[pos_] == '_' || text_[pos_] == '.'))
      ++pos_;
    tok_ = {Tok::Ident, std::string(text_.substr(start, pos_ - start)), 0};
  }
  void lex_string(char quote) {
    std::size_t start = ++pos_;
    while (pos_ < text_.size() && text_[pos_] != quote) ++pos_;
    if (pos_ >= text_.size()) return fail("unterminated string literal");
    tok_ = {Tok::Str, std::string(text_.substr(start, pos_ - start)), 0};
    ++pos_;
  }

  void emit(ScriptOpCode code, std::int32_t arg = 0) {
    script_.code.push_back({code, arg});
    switch (code) {
      case ScriptOpCode::Const:
      case ScriptOpCode::Load:
      case ScriptOpCode::LoadFact:
        ++depth_;
        break;
      case ScriptOpCode::Pop:
      case ScriptOpCode::Add:
      case ScriptOpCode::Sub:
      case ScriptOpCode::Mul:
      case ScriptOpCode::Div:
      case ScriptOpCode::Eq:
      case ScriptOpCode::Ne:
      case ScriptOpCode::Lt:
      case ScriptOpCode::Le:
      case ScriptOpCode::Gt:
      case ScriptOpCode::Ge:
        --depth_;
        break;
      default:
        break;
    }
    if (depth_ > script_.max_stack) script_.max_stack = depth_;
  }

  void statement() {
    if (tok_.kind == Tok::Ident) {
      // Look ahead for an assignment operator without consuming the identifier.
      std::size_t save_pos = pos_;
      Token ident = tok_;
      advance();
      static const char* assigns[] = {":=", "=", "+=", "-=", "*=", "/="};
      for (const char* a : assigns) {
        if (is_op(a)) return assignment(ident.text, a);
      }
      pos_ = save_pos;
      tok_ = ident;
    }
    expression();
  }

  void assignment(const std::string& name, std::string_view op) {
    ScriptSymbol sym;
    std::string why;
    if (!env_.resolve(name, sym, why)) return fail(why);
    if (sym.kind != ScriptSymbol::Key)
      return fail("cannot assign to '" + name + "': it is not a blackboard key");
    advance();
    if (op != ":=" && op != "=") emit(ScriptOpCode::Load, sym.value);
    expression();
    if (op == "+=") emit(ScriptOpCode::Add);
    if (op == "-=") emit(ScriptOpCode::Sub);
    if (op == "*=") emit(ScriptOpCode::Mul);
    if (op == "/=") emit(ScriptOpCode::Div);
    emit(ScriptOpCode::Store, sym.value);
    script_.writes.push_back(sym.value);
  }

  void expression() { logical_or(); }

  template <class Next>
  void short_circuit(const char* op, ScriptOpCode jump, Next next) {
    (this->*next)();
    while (ok_ && is_op(op)) {
      advance();
      std::size_t at = script_.code.size();
      emit(jump);
      --depth_;  // the jump pops when it falls through
      (this->*next)();
      script_.code[at].arg = static_cast<std::int32_t>(script_.code.size());
    }
  }
  void logical_or() { short_circuit("||", ScriptOpCode::OrJump, &Compiler::logical_and); }
  void logical_and() { short_circuit("&&", ScriptOpCode::AndJump, &Compiler::comparison); }

  void comparison() {
    additive();
    struct Pair {
      const char* op;
      ScriptOpCode code;
    };
    static const Pair pairs[] = {{"==", ScriptOpCode::Eq}, {"!=", ScriptOpCode::Ne},
                                 {"<=", ScriptOpCode::Le}, {">=", ScriptOpCode::Ge},
                                 {"<", ScriptOpCode::Lt},  {">", ScriptOpCode::Gt}};
    for (const auto& p : pairs) {
      if (ok_ && is_op(p.op)) {
        advance();
        additive();
        emit(p.code);
        for (const auto& q : pairs) {
          if (is_op(q.op))
            return fail("chained comparison '" + tok_.text + "' is outside pdbt's subset");
        }
        return;
      }
    }
  }
  void additive() {
    multiplicative();
    while (ok_ && (is_op("+") || is_op("-"))) {
      bool plus = is_op("+");
      advance();
      multiplicative();
      emit(plus ? ScriptOpCode::Add : ScriptOpCode::Sub);
    }
  }
  void multiplicative() {
    unary();
    while (ok_ && (is_op("*") || is_op("/"))) {
      bool times = is_op("*");
      advance();
      unary();
      emit(times ? ScriptOpCode::Mul : ScriptOpCode::Div);
    }
  }
  // A run of prefix operators is read in a loop, so only parentheses nest the compiler.
  void unary() {
    std::vector<ScriptOpCode> prefix;
    while (is_op("!") || is_op("-")) {
      prefix.push_back(is_op("!") ? ScriptOpCode::Not : ScriptOpCode::Neg);
      advance();
    }
    primary();
    for (auto op = prefix.rbegin(); op != prefix.rend(); ++op) emit(*op);
  }
  void primary() {
    if (!ok_) return;
    switch (tok_.kind) {
      case Tok::Int:
        emit(ScriptOpCode::Const, static_cast<std::int32_t>(tok_.value));
        advance();
        return;
      case Tok::Str:
        emit(ScriptOpCode::Const, env_.intern(tok_.text));
        advance();
        return;
      case Tok::Ident:
        return identifier();
      case Tok::Op:
        if (is_op("(")) {
          if (++nesting_ > kMaxScriptNesting) {
            return fail("nesting too deep (limit " + std::to_string(kMaxScriptNesting) +
                            ") at the '(' at character " + std::to_string(pos_),
                        codes::kTreeScriptTooDeep);
          }
          advance();
          expression();
          if (!is_op(")")) return fail("expected ')'");
          advance();
          --nesting_;
          return;
        }
        return fail("operator '" + tok_.text + "' is outside pdbt's script subset");
      case Tok::Bad:
        return fail("unexpected character '" + tok_.text + "'");
      case Tok::End:
        return fail("unexpected end of script");
    }
  }
  void identifier() {
    std::string name = tok_.text;
    advance();
    if (is_op("("))
      return fail("function call '" + name + "(...)' is outside pdbt's script subset");
    if (name == "true" || name == "false") return emit(ScriptOpCode::Const, name == "true" ? 1 : 0);
    ScriptSymbol sym;
    std::string why;
    if (!env_.resolve(name, sym, why)) return fail(why);
    switch (sym.kind) {
      case ScriptSymbol::Constant:
        emit(ScriptOpCode::Const, sym.value);
        break;
      case ScriptSymbol::Fact:
        emit(ScriptOpCode::LoadFact, sym.value);
        break;
      case ScriptSymbol::Key:
        emit(ScriptOpCode::Load, sym.value);
        script_.reads.push_back(sym.value);
        break;
    }
  }

  std::string_view text_;
  logic::SourceLocation start_;
  const ScriptEnvironment& env_;
  std::size_t pos_ = 0;
  Token tok_;
  Script script_;
  int depth_ = 0;    // values on the run-time stack
  int nesting_ = 0;  // open parentheses
  bool ok_ = true;
  std::string error_;
  const char* error_code_ = codes::kTreeScript;
};

}  // namespace

logic::Result<Script> compile_script(std::string_view text, const logic::SourceLocation& start,
                                     const ScriptEnvironment& env) {
  return Compiler(text, start, env).run();
}

std::int32_t run_script(const Script& script, std::int32_t* blackboard,
                        const std::vector<bool>& facts) {
  constexpr int kMaxStack = 64;
  std::int32_t stack[kMaxStack];
  int sp = 0;
  const auto& code = script.code;
  for (std::size_t pc = 0; pc < code.size(); ++pc) {
    const ScriptOp op = code[pc];
    switch (op.code) {
      case ScriptOpCode::Const:
        stack[sp++] = op.arg;
        break;
      case ScriptOpCode::Load:
        stack[sp++] = blackboard[op.arg];
        break;
      case ScriptOpCode::LoadFact:
        stack[sp++] = static_cast<std::size_t>(op.arg) < facts.size() &&
                      facts[static_cast<std::size_t>(op.arg)];
        break;
      case ScriptOpCode::Store:
        blackboard[op.arg] = stack[sp - 1];
        break;
      case ScriptOpCode::Pop:
        --sp;
        break;
      case ScriptOpCode::Not:
        stack[sp - 1] = !stack[sp - 1];
        break;
      case ScriptOpCode::Neg:
        stack[sp - 1] = static_cast<std::int32_t>(0u - static_cast<std::uint32_t>(stack[sp - 1]));
        break;
#define PDBT_BINARY(CODE, EXPR)                      \
  case ScriptOpCode::CODE: {                         \
    std::int32_t b = stack[--sp];                    \
    std::int32_t a = stack[sp - 1];                  \
    stack[sp - 1] = static_cast<std::int32_t>(EXPR); \
    break;                                           \
  }
        PDBT_BINARY(Add, static_cast<std::uint32_t>(a) + static_cast<std::uint32_t>(b))
        PDBT_BINARY(Sub, static_cast<std::uint32_t>(a) - static_cast<std::uint32_t>(b))
        PDBT_BINARY(Mul, static_cast<std::int64_t>(a) * b)
        PDBT_BINARY(
            Div, b == 0 || (a == std::numeric_limits<std::int32_t>::min() && b == -1) ? 0 : a / b)
        PDBT_BINARY(Eq, a == b)
        PDBT_BINARY(Ne, a != b)
        PDBT_BINARY(Lt, a < b)
        PDBT_BINARY(Le, a <= b)
        PDBT_BINARY(Gt, a > b)
        PDBT_BINARY(Ge, a >= b)
#undef PDBT_BINARY
      case ScriptOpCode::AndJump:
        if (stack[sp - 1] == 0) {
          pc = static_cast<std::size_t>(op.arg) - 1;
        } else {
          --sp;
        }
        break;
      case ScriptOpCode::OrJump:
        if (stack[sp - 1] != 0) {
          pc = static_cast<std::size_t>(op.arg) - 1;
        } else {
          --sp;
        }
        break;
    }
  }
  return sp > 0 ? stack[sp - 1] : 0;
}

}  // namespace pdbt::bt
