// JsonDocument: the checks that make a text safe to hand to nlohmann, the parse, and the index
// of where every value stands.
#include "pdbt/logic/json_document.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/input_file.hpp"

namespace pdbt::logic {
namespace {

// The length of the UTF-8 sequence starting at text[pos], or 0 when it is not valid UTF-8
// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t utf8_length(std::string_view text, std::size_t pos) {
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  unsigned char lead = byte(pos);
  if (lead < 0x80) return 1;
  std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
  if (length == 0 || lead > 0xF4 || lead == 0xC0 || lead == 0xC1) return 0;
  if (pos + length > text.size()) return 0;
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(pos + i) & 0xC0) != 0x80) return 0;
  }
  unsigned char second = byte(pos + 1);
  if (lead == 0xE0 && second < 0xA0) return 0;  // overlong
  if (lead == 0xED && second > 0x9F) return 0;  // surrogate
  if (lead == 0xF0 && second < 0x90) return 0;  // overlong
  if (lead == 0xF4 && second > 0x8F) return 0;  // above U+10FFFF
  return length;
}

bool starts_number(char c) {
  return c == '-' || (c >= '0' && c <= '9');
}

bool in_number(char c) {
  return starts_number(c) || c == '+' || c == '.' || c == 'e' || c == 'E';
}

}  // namespace

std::string json_pointer_escape(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::shared_ptr<const JsonDocument> read_json_file(const std::string& path,
                                                   std::vector<Diagnostic>& diagnostics) {
  auto text = read_input_file(path, diagnostics);
  if (!text) return nullptr;
  auto document = std::make_shared<const JsonDocument>(std::move(*text), path);
  if (document->ok()) return document;
  diagnostics.push_back(document->error());
  return nullptr;
}

JsonDocument::JsonDocument(std::string text, std::string file)
    : text_(std::move(text)), file_(std::move(file)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
  if (!check_text()) return;
  try {
    root_ = nlohmann::json::parse(text_);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's byte is 1-based and points just past the offending character.
    std::string what = e.what();
    auto colon = what.find(": ", what.find("column"));
    fail(codes::kJsonSyntax, e.byte > 0 ? e.byte - 1 : 0,
         "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
    return;
  } catch (const nlohmann::json::exception& e) {
    // check_text() leaves nothing else to fail; should nlohmann still refuse, say so.
    fail(codes::kJsonSyntax, 0, std::string("invalid JSON: ") + e.what());
    return;
  }
  parsed_ = true;
  scan_value(0, "");
}

// One linear pass before nlohmann sees the text: nesting depth, UTF-8 and number overflow,
// the three things nlohmann handles by recursing without bound, by an unlocated message or by
// an out_of_range exception.
bool JsonDocument::check_text() {
  int depth = 0;
  bool in_string = false;
  for (std::size_t pos = 0; pos < text_.size();) {
    char c = text_[pos];
    std::size_t length = utf8_length(text_, pos);
    if (length == 0) {
      fail(codes::kJsonSyntax, pos, "invalid UTF-8");
      return false;
    }
    if (in_string) {
      // An escape's second byte is ASCII in valid JSON; anything else is left to nlohmann.
      bool ascii_next = pos + 1 < text_.size() && static_cast<unsigned char>(text_[pos + 1]) < 0x80;
      if (c == '\\' && ascii_next) length = 2;
      if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        fail(codes::kJsonTooDeep, pos,
             "nesting too deep (limit " + std::to_string(kMaxJsonDepth) + ")");
        return false;
      }
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (starts_number(c)) {
      length = 0;
      while (pos + length < text_.size() && in_number(text_[pos + length])) ++length;
      std::string token = text_.substr(pos, length);
      errno = 0;
      double value = std::strtod(token.c_str(), nullptr);
      if (errno == ERANGE && std::isinf(value)) {
        fail(codes::kJsonNumberRange, pos, "number " + token + " is out of range");
        return false;
      }
    }
    pos += length;
  }
  return true;
}

void JsonDocument::fail(const char* code, std::size_t offset, std::string message) {
  error_.code = code;
  error_.location = at_offset(offset);
  error_.message = std::move(message);
}

SourceLocation JsonDocument::at_offset(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  auto line = static_cast<int>(it - line_starts_.begin());
  auto column = static_cast<int>(offset - line_starts_[static_cast<std::size_t>(line) - 1]) + 1;
  return {file_, line, column};
}

SourceLocation JsonDocument::locate(const std::string& pointer, bool key) const {
  std::string p = pointer;
  if (key) {
    if (auto it = key_offset_.find(p); it != key_offset_.end()) return at_offset(it->second);
  }
  while (true) {
    if (auto it = value_offset_.find(p); it != value_offset_.end()) return at_offset(it->second);
    if (p.empty()) return {file_, 1, 1};
    p.erase(p.rfind('/'));
  }
}

std::size_t JsonDocument::skip_space(std::size_t pos) const {
  while (pos < text_.size() &&
         (text_[pos] == ' ' || text_[pos] == '\t' || text_[pos] == '\n' || text_[pos] == '\r')) {
    ++pos;
  }
  return pos;
}

// `pos` is at the opening quote; returns the position after the closing quote.
std::size_t JsonDocument::skip_string(std::size_t pos) const {
  for (++pos; pos < text_.size() && text_[pos] != '"'; ++pos) {
    if (text_[pos] == '\\') ++pos;
  }
  return pos + 1;
}

// The text is valid JSON nested at most kMaxJsonDepth deep here (nlohmann parsed it), so the
// scan only follows the structure and its recursion is bounded.
std::size_t JsonDocument::scan_value(std::size_t pos, const std::string& pointer) {
  pos = skip_space(pos);
  value_offset_.emplace(pointer, pos);
  if (pos >= text_.size()) return pos;
  char c = text_[pos];
  if (c == '"') return skip_string(pos);
  if (c == '{' || c == '[') {
    bool object = c == '{';
    int index = 0;
    pos = skip_space(pos + 1);
    while (pos < text_.size() && text_[pos] != (object ? '}' : ']')) {
      std::string child = pointer + "/";
      if (object) {
        std::size_t key_end = skip_string(pos);
        // Keys with escapes are rare in our files; the raw text is good enough to index them.
        child += json_pointer_escape(std::string_view(text_).substr(pos + 1, key_end - pos - 2));
        key_offset_.emplace(child, pos);
        pos = skip_space(key_end) + 1;  // past ':'
      } else {
        child += std::to_string(index++);
      }
      pos = skip_space(scan_value(pos, child));
      if (pos < text_.size() && text_[pos] == ',') pos = skip_space(pos + 1);
    }
    return pos + 1;
  }
  while (pos < text_.size() &&
         std::string_view(",]} \t\r\n").find(text_[pos]) == std::string_view::npos) {
    ++pos;
  }
  return pos;
}

}  // namespace pdbt::logic
