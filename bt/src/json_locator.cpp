#include "json_locator.hpp"

#include <algorithm>

#include "pdbt/logic/diagnostic_codes.hpp"
namespace pdbt::bt::detail {

logic::SourceLocation location_at(std::string_view text, std::size_t offset,
                                  const std::string& file) {
  offset = std::min(offset, text.size());
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {file, line, static_cast<int>(offset - line_start) + 1};
}

std::optional<nlohmann::json> parse_located(std::string_view text, const std::string& file,
                                            std::vector<logic::Diagnostic>& diagnostics) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    diagnostics.push_back({logic::Severity::Error,
                           location_at(text, e.byte > 0 ? e.byte - 1 : 0, file),
                           std::string("JSON: ") + e.what(),
                           {},
                           logic::codes::kJsonSyntax});
    return std::nullopt;
  }
}

std::string pointer_escape(std::string_view token) {
  std::string out;
  for (char c : token) {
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

JsonLocator::JsonLocator(std::string_view text, std::string file)
    : text_(text), file_(std::move(file)) {
  skip_ws();
  scan_value("");
}

void JsonLocator::skip_ws() {
  while (pos_ < text_.size() &&
         (text_[pos_] == ' ' || text_[pos_] == '\n' || text_[pos_] == '\r' || text_[pos_] == '\t'))
    ++pos_;
}

void JsonLocator::scan_string() {
  ++pos_;  // opening quote
  while (pos_ < text_.size() && text_[pos_] != '"') {
    pos_ += text_[pos_] == '\\' ? 2 : 1;
  }
  ++pos_;
}

std::string JsonLocator::read_string() {
  std::size_t start = pos_ + 1;
  scan_string();
  std::size_t end = std::min(pos_ - 1, text_.size());
  // Keys with escapes are rare in our files; the raw text is good enough to index them.
  return std::string(text_.substr(start, end > start ? end - start : 0));
}

// Best effort: the text was already accepted by nlohmann, so the scanner can be simple; on
// anything unexpected it stops indexing instead of failing.
void JsonLocator::scan_value(const std::string& pointer) {
  if (pos_ >= text_.size() || ++depth_ > 256) return;
  values_.emplace(pointer, pos_);
  char c = text_[pos_];
  if (c == '{') {
    ++pos_;
    skip_ws();
    while (pos_ < text_.size() && text_[pos_] == '"') {
      std::size_t key_pos = pos_;
      std::string member = pointer + "/" + pointer_escape(read_string());
      keys_.emplace(member, key_pos);
      skip_ws();
      if (pos_ >= text_.size() || text_[pos_] != ':') break;
      ++pos_;
      skip_ws();
      scan_value(member);
      skip_ws();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        skip_ws();
      }
    }
    if (pos_ < text_.size() && text_[pos_] == '}') ++pos_;
  } else if (c == '[') {
    ++pos_;
    skip_ws();
    for (int index = 0; pos_ < text_.size() && text_[pos_] != ']'; ++index) {
      std::size_t before = pos_;
      scan_value(pointer + "/" + std::to_string(index));
      skip_ws();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        skip_ws();
      }
      if (pos_ == before) break;
    }
    if (pos_ < text_.size()) ++pos_;
  } else if (c == '"') {
    scan_string();
  } else {
    while (pos_ < text_.size() &&
           std::string_view(",]} \n\r\t").find(text_[pos_]) == std::string_view::npos)
      ++pos_;
  }
  --depth_;
}

logic::SourceLocation JsonLocator::find(const std::unordered_map<std::string, std::size_t>& map,
                                        const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    auto it = map.find(p);
    if (it != map.end()) return location_at(text_, it->second, file_);
    auto it2 = values_.find(p);
    if (it2 != values_.end()) return location_at(text_, it2->second, file_);
    auto slash = p.rfind('/');
    if (slash == std::string::npos) return {file_, 1, 1};
    p.resize(slash);
  }
}

logic::SourceLocation JsonLocator::value(const std::string& pointer) const {
  return find(values_, pointer);
}

logic::SourceLocation JsonLocator::key(const std::string& pointer) const {
  return find(keys_, pointer);
}

}  // namespace pdbt::bt::detail
