#include "lexer.hpp"

#include <cctype>

namespace pdbt::logic::detail {

namespace {
struct Symbol {
  std::string_view spelling;
  Tok kind;
};

// Longest spellings first so that "<->" wins over "<=" and "<", "->" over "-", "!=" over "!".
constexpr Symbol kSymbols[] = {
    {"<->", Tok::Iff},        {"\u2194", Tok::Iff},     {"->", Tok::Implies}, {"=>", Tok::Implies},
    {"<=", Tok::LessEq},      {">=", Tok::GreaterEq},   {"==", Tok::EqEq},    {"!=", Tok::NotEq},
    {"\u2192", Tok::Implies}, {"\u2283", Tok::Implies}, {"&&", Tok::And},     {"||", Tok::Or},
    {"\u00ac", Tok::Not},     {"\u2227", Tok::And},     {"\u2228", Tok::Or},  {"!", Tok::Not},
    {"&", Tok::And},          {"|", Tok::Or},           {"{", Tok::LBrace},   {"}", Tok::RBrace},
    {"(", Tok::LParen},       {")", Tok::RParen},       {",", Tok::Comma},    {";", Tok::Semicolon},
    {":", Tok::Colon},        {".", Tok::Dot},          {"<", Tok::Less},     {">", Tok::Greater},
    {"+", Tok::Plus},         {"-", Tok::Minus},        {"*", Tok::Star},     {"%", Tok::Percent},
    {"[", Tok::LBracket},     {"]", Tok::RBracket},
};

bool is_name_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
// "\n", "\r\n" and a lone "\r" (old Mac files) all end a line.
bool is_line_end(char c) {
  return c == '\n' || c == '\r';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

class Scanner {
 public:
  Scanner(std::string_view text, const SourceLocation& start)
      : text_(text),
        line_(start.line > 0 ? start.line : 1),
        col_(start.column > 0 ? start.column : 1),
        file_(start.file) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    while (true) {
      skip_space_and_comments();
      if (pos_ >= text_.size()) break;
      out.push_back(next());
    }
    out.push_back({Tok::End, "end of input", here(), text_.size()});
    return out;
  }

 private:
  SourceLocation here() const { return {file_, line_, col_}; }

  void advance(std::size_t bytes) {
    for (std::size_t i = 0; i < bytes && pos_ < text_.size(); ++i, ++pos_) {
      unsigned char c = static_cast<unsigned char>(text_[pos_]);
      bool crlf_tail = c == '\n' && pos_ > 0 && text_[pos_ - 1] == '\r';
      if (is_line_end(static_cast<char>(c))) {
        if (!crlf_tail) ++line_;  // "\r\n" is one line end
        col_ = 1;
      } else if ((c & 0xC0) != 0x80) {
        ++col_;  // columns count characters, not UTF-8 continuation bytes
      }
    }
  }

  void skip_space_and_comments() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (std::isspace(static_cast<unsigned char>(c))) {
        advance(1);
      } else if (c == '#' || text_.substr(pos_, 2) == "//") {
        while (pos_ < text_.size() && !is_line_end(text_[pos_])) advance(1);
      } else {
        return;
      }
    }
  }

  Token next() {
    SourceLocation at = here();
    std::size_t offset = pos_;
    if (is_name_start(text_[pos_])) {
      std::size_t end = pos_;
      while (end < text_.size() && is_name_char(text_[end])) ++end;
      std::string word(text_.substr(pos_, end - pos_));
      advance(end - pos_);
      return {keyword_kind(word), word, at, offset};
    }
    if (is_digit(text_[pos_])) return number(at, offset);
    if (text_[pos_] == '"') return string(at, offset);
    for (const auto& symbol : kSymbols) {
      if (text_.substr(pos_, symbol.spelling.size()) == symbol.spelling) {
        advance(symbol.spelling.size());
        return {symbol.kind, std::string(symbol.spelling), at, offset};
      }
    }
    std::size_t len = utf8_length(static_cast<unsigned char>(text_[pos_]));
    std::string bad(text_.substr(pos_, len));
    advance(len);
    return {Tok::Invalid, bad, at, offset};
  }

  // digits, optionally '.' and more digits; "1." is the number 1 followed by a '.'.
  Token number(const SourceLocation& at, std::size_t offset) {
    std::size_t end = pos_;
    while (end < text_.size() && is_digit(text_[end])) ++end;
    if (end + 1 < text_.size() && text_[end] == '.' && is_digit(text_[end + 1])) {
      ++end;
      while (end < text_.size() && is_digit(text_[end])) ++end;
    }
    std::string digits(text_.substr(pos_, end - pos_));
    advance(end - pos_);
    return {Tok::Number, digits, at, offset};
  }

  // A string without its quotes; an unclosed one (up to the line end) is Invalid.
  Token string(const SourceLocation& at, std::size_t offset) {
    std::size_t end = pos_ + 1;
    while (end < text_.size() && text_[end] != '"' && !is_line_end(text_[end])) ++end;
    if (end >= text_.size() || text_[end] != '"') {
      advance(1);
      return {Tok::Invalid, "\"", at, offset};
    }
    std::string inner(text_.substr(pos_ + 1, end - pos_ - 1));
    advance(end + 1 - pos_);
    return {Tok::String, inner, at, offset};
  }

  static Tok keyword_kind(const std::string& word) {
    if (word == "not") return Tok::Not;
    if (word == "and") return Tok::And;
    if (word == "or") return Tok::Or;
    return Tok::Name;
  }

  static std::size_t utf8_length(unsigned char lead) {
    if (lead >= 0xF0) return 4;
    if (lead >= 0xE0) return 3;
    if (lead >= 0xC0) return 2;
    return 1;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_;
  int col_;
  std::string file_;
};
}  // namespace

std::vector<Token> tokenize(std::string_view text, const SourceLocation& start) {
  return Scanner(text, start).run();
}

const char* describe(Tok kind) {
  switch (kind) {
    case Tok::Name:
      return "a name";
    case Tok::Not:
      return "'!'";
    case Tok::And:
      return "'&'";
    case Tok::Or:
      return "'|'";
    case Tok::Implies:
      return "'->'";
    case Tok::Iff:
      return "'<->'";
    case Tok::LBrace:
      return "'{'";
    case Tok::RBrace:
      return "'}'";
    case Tok::LParen:
      return "'('";
    case Tok::RParen:
      return "')'";
    case Tok::Comma:
      return "','";
    case Tok::Semicolon:
      return "';'";
    case Tok::Colon:
      return "':'";
    case Tok::Dot:
      return "'.'";
    case Tok::Less:
      return "'<'";
    case Tok::Greater:
      return "'>'";
    case Tok::LessEq:
      return "'<='";
    case Tok::GreaterEq:
      return "'>='";
    case Tok::EqEq:
      return "'=='";
    case Tok::NotEq:
      return "'!='";
    case Tok::Plus:
      return "'+'";
    case Tok::Minus:
      return "'-'";
    case Tok::Star:
      return "'*'";
    case Tok::Percent:
      return "'%'";
    case Tok::LBracket:
      return "'['";
    case Tok::RBracket:
      return "']'";
    case Tok::Number:
      return "a number";
    case Tok::String:
      return "a string";
    case Tok::End:
      return "end of input";
    case Tok::Invalid:
      return "an invalid character";
  }
  return "?";
}

}  // namespace pdbt::logic::detail
