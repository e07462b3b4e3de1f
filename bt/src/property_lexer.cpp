#include "property_lexer.hpp"

#include <cctype>

namespace pdbt::bt::detail {

namespace {
struct Symbol {
  std::string_view spelling;
  PTok kind;
};

// Longest spellings first: "<->" before "<=" before "<", "!=" before "!", "=>" before "=".
constexpr Symbol kSymbols[] = {
    {"<->", PTok::Iff},    {"\u2194", PTok::Iff},     {"->", PTok::Implies},
    {"=>", PTok::Implies}, {"\u2192", PTok::Implies}, {"\u2283", PTok::Implies},
    {"<=", PTok::Le},      {">=", PTok::Ge},          {"==", PTok::Eq},
    {"!=", PTok::Ne},      {"\u2264", PTok::Le},      {"\u2265", PTok::Ge},
    {"\u2260", PTok::Ne},  {"&&", PTok::And},         {"||", PTok::Or},
    {"\u00ac", PTok::Not}, {"\u2227", PTok::And},     {"\u2228", PTok::Or},
    {"!", PTok::Not},      {"&", PTok::And},          {"|", PTok::Or},
    {"(", PTok::LParen},   {")", PTok::RParen},       {",", PTok::Comma},
    {"<", PTok::Lt},       {">", PTok::Gt},           {"=", PTok::Eq},
    {"-", PTok::Minus},
};

bool name_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

PTok keyword(const std::string& word) {
  if (word == "not") return PTok::Not;
  if (word == "and") return PTok::And;
  if (word == "or") return PTok::Or;
  return PTok::Name;
}

std::size_t utf8_length(unsigned char lead) {
  return lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
}
}  // namespace

std::vector<PToken> tokenize_property(std::string_view text, const logic::SourceLocation& start) {
  std::vector<PToken> out;
  int line = start.line > 0 ? start.line : 1;
  int col = start.column > 0 ? start.column : 1;
  std::size_t pos = 0;
  auto advance = [&](std::size_t bytes) {
    for (std::size_t i = 0; i < bytes && pos < text.size(); ++i, ++pos) {
      unsigned char c = static_cast<unsigned char>(text[pos]);
      if (c == '\n' || c == '\r') {  // "\r\n" ends one line, a lone "\r" too
        if (!(c == '\n' && pos > 0 && text[pos - 1] == '\r')) ++line;
        col = 1;
      } else if ((c & 0xC0) != 0x80) {
        ++col;
      }
    }
  };
  auto here = [&] { return logic::SourceLocation{start.file, line, col}; };
  while (true) {
    while (pos < text.size()) {
      char c = text[pos];
      if (std::isspace(static_cast<unsigned char>(c))) {
        advance(1);
      } else if (c == '#' || text.substr(pos, 2) == "//") {
        while (pos < text.size() && text[pos] != '\n' && text[pos] != '\r') advance(1);
      } else {
        break;
      }
    }
    if (pos >= text.size()) break;
    logic::SourceLocation at = here();
    std::size_t end = pos;
    if (name_start(text[pos])) {
      while (end < text.size() &&
             (name_char(text[end]) ||
              (text[end] == '.' && end + 1 < text.size() && name_start(text[end + 1])))) {
        ++end;
      }
      std::string word(text.substr(pos, end - pos));
      advance(end - pos);
      out.push_back({keyword(word), word, at});
      continue;
    }
    if (digit(text[pos])) {
      while (end < text.size() && digit(text[end])) ++end;
      // A decimal (`1.5`), for comparisons of real numbers.
      if (end + 1 < text.size() && text[end] == '.' && digit(text[end + 1])) {
        ++end;
        while (end < text.size() && digit(text[end])) ++end;
      }
      std::string number(text.substr(pos, end - pos));
      advance(end - pos);
      out.push_back({PTok::Number, number, at});
      continue;
    }
    bool matched = false;
    for (const auto& symbol : kSymbols) {
      if (text.substr(pos, symbol.spelling.size()) == symbol.spelling) {
        advance(symbol.spelling.size());
        out.push_back({symbol.kind, std::string(symbol.spelling), at});
        matched = true;
        break;
      }
    }
    if (matched) continue;
    std::size_t len = utf8_length(static_cast<unsigned char>(text[pos]));
    std::string bad(text.substr(pos, len));
    advance(len);
    out.push_back({PTok::Invalid, bad, at});
  }
  out.push_back({PTok::End, "end of input", here()});
  return out;
}

}  // namespace pdbt::bt::detail
