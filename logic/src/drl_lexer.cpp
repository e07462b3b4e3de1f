// DRL tokens: identifiers, $variables, strings, numbers and Java/DRL symbols; comments skipped.
#include <cctype>

#include "drl_syntax.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"

namespace pdbt::logic::drl {
namespace {

bool is_identifier_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_' ||
         static_cast<unsigned char>(c) >= 0x80;  // Java allows Unicode letters
}
bool is_identifier_char(char c) {
  return is_identifier_start(c) || std::isdigit(static_cast<unsigned char>(c));
}

constexpr std::string_view kTwoCharSymbols[] = {"==", "!=", "<=", ">=", "&&", "||",
                                                "->", "++", "--", "+=", "-=", "::"};
constexpr std::string_view kOneCharSymbols = "(){}[],:;.!<>=+-*/%&|^~?@";

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  Result<std::vector<Token>> run() {
    Result<std::vector<Token>> result;
    std::vector<Token> tokens;
    while (skip_space_and_comments(result.diagnostics)) {
      Token token{TokenKind::End, "", line_, column_};
      if (!read_token(token, result.diagnostics)) return result;
      tokens.push_back(std::move(token));
    }
    if (has_errors(result.diagnostics)) return result;
    tokens.push_back(Token{TokenKind::End, "", line_, column_});
    result.value = std::move(tokens);
    return result;
  }

 private:
  char peek(size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  // "\n", "\r\n" and a lone "\r" all end a line; "\r\n" counts once.
  static bool is_line_end(char c) { return c == '\n' || c == '\r'; }
  void advance() {
    if (is_line_end(text_[pos_])) {
      if (!(text_[pos_] == '\n' && pos_ > 0 && text_[pos_ - 1] == '\r')) ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }
  void error(std::vector<Diagnostic>& out, int line, int column, std::string message) {
    out.push_back(
        {Severity::Error, {file_, line, column}, std::move(message), "", codes::kDrlSyntax});
  }

  // Returns false at the end of input (or after an unterminated comment, with an error).
  bool skip_space_and_comments(std::vector<Diagnostic>& out) {
    while (pos_ < text_.size()) {
      char c = peek();
      if (std::isspace(static_cast<unsigned char>(c))) {
        advance();
      } else if (c == '/' && peek(1) == '/') {
        while (pos_ < text_.size() && !is_line_end(peek())) advance();
      } else if (c == '/' && peek(1) == '*') {
        int line = line_, column = column_;
        advance();
        advance();
        while (pos_ < text_.size() && !(peek() == '*' && peek(1) == '/')) advance();
        if (pos_ >= text_.size()) {
          error(out, line, column, "unterminated comment");
          return false;
        }
        advance();
        advance();
      } else {
        return true;
      }
    }
    return false;
  }

  bool read_token(Token& token, std::vector<Diagnostic>& out) {
    char c = peek();
    if (c == '$' || is_identifier_start(c)) {
      token.kind = c == '$' ? TokenKind::Variable : TokenKind::Identifier;
      do {
        token.text += peek();
        advance();
      } while (is_identifier_char(peek()));
      if (token.text == "$") {
        error(out, token.line, token.column, "'$' must start a variable name such as '$robot'");
        return false;
      }
      return true;
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      token.kind = TokenKind::Number;
      while (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '.') {
        token.text += peek();
        advance();
      }
      return true;
    }
    if (c == '"' || c == '\'') return read_string(token, out);
    token.kind = TokenKind::Symbol;
    for (std::string_view symbol : kTwoCharSymbols) {
      if (c == symbol[0] && peek(1) == symbol[1]) {
        token.text = symbol;
        advance();
        advance();
        return true;
      }
    }
    if (kOneCharSymbols.find(c) != std::string_view::npos) {
      token.text = std::string(1, c);
      advance();
      return true;
    }
    error(out, token.line, token.column, std::string("unexpected character '") + c + "'");
    return false;
  }

  bool read_string(Token& token, std::vector<Diagnostic>& out) {
    char quote = peek();
    token.kind = TokenKind::String;
    advance();
    while (pos_ < text_.size() && peek() != quote && !is_line_end(peek())) {
      if (peek() == '\\' && pos_ + 1 < text_.size()) advance();
      token.text += peek();
      advance();
    }
    if (peek() != quote) {
      error(out, token.line, token.column, "unterminated string");
      return false;
    }
    advance();
    return true;
  }

  std::string_view text_;
  const std::string& file_;
  size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

Result<std::vector<Token>> lex_drl(std::string_view text, const std::string& file) {
  return Lexer(text, file).run();
}

}  // namespace pdbt::logic::drl
