#pragma once
// Source positions inside JSON text. nlohmann-json reports only a byte offset for syntax errors
// and nothing for values, so this scanner indexes where every value and key starts, by JSON
// pointer ("/bindings/MoveTowardsLocation/performs"), to locate semantic errors.
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::bt::detail {

/// 1-based line and column of byte `offset` in `text` (clamped to the text).
logic::SourceLocation location_at(std::string_view text, std::size_t offset,
                                  const std::string& file);

class JsonLocator {
 public:
  JsonLocator(std::string_view text, std::string file);
  /// Where the value at `pointer` starts; for object members, `key` = true gives the key's
  /// position. Falls back to the closest enclosing value that was indexed, then to 1:1.
  logic::SourceLocation value(const std::string& pointer) const;
  logic::SourceLocation key(const std::string& pointer) const;
  const std::string& file() const { return file_; }

 private:
  void scan_value(const std::string& pointer);
  void skip_ws();
  void scan_string();
  std::string read_string();
  logic::SourceLocation find(const std::unordered_map<std::string, std::size_t>& map,
                             const std::string& pointer) const;

  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::unordered_map<std::string, std::size_t> values_;
  std::unordered_map<std::string, std::size_t> keys_;
};

/// Parses JSON text; a syntax error becomes a diagnostic at its line:col and nullopt.
std::optional<nlohmann::json> parse_located(std::string_view text, const std::string& file,
                                            std::vector<logic::Diagnostic>& diagnostics);

/// "~" and "/" escaped as JSON pointers require.
std::string pointer_escape(std::string_view token);

}  // namespace pdbt::bt::detail
