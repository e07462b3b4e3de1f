// Compiler of BT.CPP's script language to pdbt's stack code (script.hpp); script_eval.cpp runs it.
#include "pdbt/bt/script.hpp"

#include <cctype>
#include <charconv>
#include <system_error>

#include "pdbt/bt/diagnostic_codes.hpp"
namespace pdbt::bt {
namespace {

enum class Tok { End, Int, Real, Str, Ident, Op, Bad };

struct Token {
  Tok kind = Tok::End;
  std::string text;
  std::int64_t value = 0;
  double real = 0;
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
    if (first) emit_const(ScriptValue::integer(0));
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
  // BT.CPP's number tokens: 0x1F, 42, 3.14, 1e3, 2.5e-1; an integer beyond int64 is an error
  // there too (from_chars fails), and a dot not followed by a digit is malformed.
  void lex_number() {
    std::size_t start = pos_;
    auto digit = [&](std::size_t i) {
      return i < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i]));
    };
    auto ident_char = [&](std::size_t i) {
      return i < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[i])) || text_[i] == '_');
    };
    bool hex = text_.substr(pos_, 2) == "0x" || text_.substr(pos_, 2) == "0X";
    bool real = false;
    if (hex) {
      pos_ += 2;
      while (pos_ < text_.size() && std::isxdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    } else {
      while (digit(pos_)) ++pos_;
      if (pos_ < text_.size() && text_[pos_] == '.' && digit(pos_ + 1)) {
        real = true;
        for (++pos_; digit(pos_);) ++pos_;
      }
      if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
        std::size_t e = pos_ + 1;
        if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) ++e;
        if (digit(e)) {
          real = true;
          for (pos_ = e; digit(pos_);) ++pos_;
        }
      }
    }
    bool garbage = ident_char(pos_) ||
                   (pos_ < text_.size() && text_[pos_] == '.' && text_.substr(pos_, 2) != "..");
    while (ident_char(pos_) || (pos_ < text_.size() && text_[pos_] == '.')) ++pos_;
    std::string digits(text_.substr(start, pos_ - start));
    if (garbage || (hex && digits.size() == 2)) return fail("malformed number '" + digits + "'");
    if (real) {
      double v = 0;
      auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
      if (r.ec != std::errc()) return fail("malformed number '" + digits + "'");
      tok_ = {Tok::Real, digits, 0, v};
      return;
    }
    std::int64_t v = 0;
    const char* first = digits.data() + (hex ? 2 : 0);
    auto r = std::from_chars(first, digits.data() + digits.size(), v, hex ? 16 : 10);
    if (r.ec != std::errc()) return fail("integer '" + digits + "' out of range (64-bit)");
    tok_ = {Tok::Int, digits, v, 0};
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
    using Op = ScriptOpCode;
    switch (code) {
      case Op::Const:
      case Op::Load:
      case Op::LoadFact:
        ++depth_;
        break;
      case Op::Pop:
      case Op::Add:
      case Op::Sub:
      case Op::Mul:
      case Op::Div:
      case Op::And:
      case Op::Or:
      case Op::Eq:
      case Op::Ne:
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
        --depth_;
        break;
      default:
        break;
    }
    if (depth_ > script_.max_stack) script_.max_stack = depth_;
  }
  void emit_const(const ScriptValue& v) {
    script_.constants.push_back(v);
    emit(ScriptOpCode::Const, static_cast<std::int32_t>(script_.constants.size() - 1));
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

  // BT.CPP checks (or creates) the entry before it evaluates the right side.
  void assignment(const std::string& name, std::string_view op) {
    ScriptSymbol sym;
    std::string why;
    if (!env_.resolve(name, sym, why)) return fail(why);
    if (sym.kind != ScriptSymbol::Key)
      return fail("cannot assign to '" + name + "': it is not a blackboard key");
    advance();
    emit(op == ":=" ? ScriptOpCode::Declare : ScriptOpCode::Require, sym.value);
    expression();
    using Op = ScriptOpCode;
    Op store = op == "+="   ? Op::AddStore
               : op == "-=" ? Op::SubStore
               : op == "*=" ? Op::MulStore
               : op == "/=" ? Op::DivStore
                            : Op::Store;
    emit(store, sym.value);
    script_.writes.push_back(sym.value);
  }

  void expression() { logical_or(); }

  template <class Next>
  void left_assoc(const char* op, ScriptOpCode code, Next next) {
    (this->*next)();
    while (ok_ && is_op(op)) {
      advance();
      (this->*next)();
      emit(code);
    }
  }
  void logical_or() { left_assoc("||", ScriptOpCode::Or, &Compiler::logical_and); }
  void logical_and() { left_assoc("&&", ScriptOpCode::And, &Compiler::comparison); }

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
        emit_const(ScriptValue::integer(tok_.value));
        advance();
        return;
      case Tok::Real:
        emit_const(ScriptValue::real(tok_.real));
        advance();
        return;
      case Tok::Str:
        emit_const(ScriptValue::string(env_.intern(tok_.text)));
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
    // BT.CPP's true/false and enum names are doubles.
    if (name == "true" || name == "false")
      return emit_const(ScriptValue::real(name == "true" ? 1.0 : 0.0));
    ScriptSymbol sym;
    std::string why;
    if (!env_.resolve(name, sym, why)) return fail(why);
    switch (sym.kind) {
      case ScriptSymbol::Constant:
        emit_const(ScriptValue::real(sym.value));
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

}  // namespace pdbt::bt
