#pragma once
// A parsed JSON file that remembers where each value stands, so loaders can give located
// diagnostics (file:line:col) for semantic errors, which nlohmann::json alone cannot locate.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::sim::detail {

/// The text of a JSON file, parsed, with the byte offset of every value and member key by
/// JSON pointer ("/floors/0/walls/3"). A syntax error leaves `ok()` false and one diagnostic.
class JsonDocument {
 public:
  JsonDocument(std::string text, std::string file);

  bool ok() const { return parsed_; }
  const nlohmann::json& root() const { return root_; }
  const std::string& file() const { return file_; }
  /// The syntax error, when !ok().
  const logic::Diagnostic& syntax_error() const { return syntax_error_; }

  /// Where the value at `pointer` starts (its key when `key` is true and it is a member);
  /// the closest enclosing value when the pointer is unknown.
  logic::SourceLocation locate(const std::string& pointer, bool key = false) const;

 private:
  logic::SourceLocation at_offset(std::size_t offset) const;
  std::size_t scan_value(std::size_t pos, const std::string& pointer);
  std::size_t skip_space(std::size_t pos) const;
  std::size_t skip_string(std::size_t pos) const;

  std::string text_;
  std::string file_;
  nlohmann::json root_;
  bool parsed_ = false;
  logic::Diagnostic syntax_error_;
  std::vector<std::size_t> line_starts_;
  std::unordered_map<std::string, std::size_t> value_offset_;
  std::unordered_map<std::string, std::size_t> key_offset_;
};

/// Escapes a member name for use in a JSON pointer (RFC 6901: ~ -> ~0, / -> ~1).
std::string pointer_escape(std::string_view key);

}  // namespace pdbt::sim::detail
