#include "json_document.hpp"

#include <algorithm>

#include "pdbt/logic/diagnostic_codes.hpp"
namespace pdbt::sim::detail {

std::string pointer_escape(std::string_view key) {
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

JsonDocument::JsonDocument(std::string text, std::string file)
    : text_(std::move(text)), file_(std::move(file)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
  try {
    root_ = nlohmann::json::parse(text_);
    parsed_ = true;
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's byte is 1-based and points just past the offending character.
    std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    auto colon = what.find(": ", what.find("column"));
    syntax_error_.code = logic::codes::kJsonSyntax;
    syntax_error_.location = at_offset(std::min(offset, text_.size()));
    syntax_error_.message =
        "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2));
    return;
  }
  scan_value(0, "");
}

logic::SourceLocation JsonDocument::at_offset(std::size_t offset) const {
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  auto line = static_cast<int>(it - line_starts_.begin());
  auto column = static_cast<int>(offset - line_starts_[line - 1]) + 1;
  return {file_, line, column};
}

logic::SourceLocation JsonDocument::locate(const std::string& pointer, bool key) const {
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

// The text is valid JSON here (nlohmann parsed it), so the scan only follows the structure.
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
        child += pointer_escape(std::string_view(text_).substr(pos + 1, key_end - pos - 2));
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

}  // namespace pdbt::sim::detail
