#pragma once
// The one JSON reader of every layer: a parsed file that remembers where each value stands, and
// typed reading of its values. Every problem is a located, coded diagnostic (json/* codes in
// diagnostic_codes.hpp); no input makes these functions throw.
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::logic {

/// Deeper nesting is refused before parsing: nlohmann's recursive parser (and every recursive
/// reader of a tree) would otherwise exhaust the stack on hostile input.
inline constexpr int kMaxJsonDepth = 256;

/// The text of a JSON file, parsed, with the byte offset of every value and member key by JSON
/// pointer ("/floors/0/walls/3"). When the text cannot be used, `ok()` is false and `error()`
/// says why, located at the offending byte:
///   json/too-deep      arrays and objects nested deeper than kMaxJsonDepth
///   json/number-range  a number beyond the range of a double (1e400)
///   json/syntax        invalid JSON, including invalid UTF-8 anywhere in the text
class JsonDocument {
 public:
  JsonDocument(std::string text, std::string file);

  bool ok() const { return parsed_; }
  const nlohmann::json& root() const { return root_; }
  const std::string& file() const { return file_; }
  const std::string& text() const { return text_; }
  /// Why the text could not be used, when !ok().
  const Diagnostic& error() const { return error_; }

  /// Where the value at `pointer` starts (its key when `key` is true and it is a member); the
  /// closest enclosing value when the pointer is unknown, 1:1 for the root.
  SourceLocation locate(const std::string& pointer, bool key = false) const;
  /// Where byte `offset` of the text stands (clamped to the text).
  SourceLocation at_offset(std::size_t offset) const;

 private:
  bool check_text();
  void fail(const char* code, std::size_t offset, std::string message);
  std::size_t scan_value(std::size_t pos, const std::string& pointer);
  std::size_t skip_space(std::size_t pos) const;
  std::size_t skip_string(std::size_t pos) const;

  std::string text_;
  std::string file_;
  nlohmann::json root_;
  bool parsed_ = false;
  Diagnostic error_;
  std::vector<std::size_t> line_starts_;
  std::unordered_map<std::string, std::size_t> value_offset_;
  std::unordered_map<std::string, std::size_t> key_offset_;
};

/// Reads (read_input_file) and parses the file at `path`: the document, or nullptr and its one
/// error (io/*, json/*). Shared, so that every layer reading sections of one file reads the
/// same parse.
std::shared_ptr<const JsonDocument> read_json_file(const std::string& path,
                                                   std::vector<Diagnostic>& diagnostics);

/// Escapes a member name for use in a JSON pointer (RFC 6901: ~ -> ~0, / -> ~1).
std::string json_pointer_escape(std::string_view key);

/// Collects the diagnostics of one reading of a document, so one load reports every error.
struct JsonContext {
  const JsonDocument* document = nullptr;
  std::vector<Diagnostic> diagnostics;

  /// `code` names the kind of problem (logic::codes or the reading layer's codes).
  void error(const char* code, const std::string& pointer, std::string message,
             std::string suggestion = "", bool at_key = false);
};

/// Bounds for numbers; both inclusive unless `min_open` says otherwise.
struct JsonRange {
  double min = -1e300;
  double max = 1e300;
  bool min_open = false;  // min itself is not allowed

  static JsonRange positive() { return {0.0, 1e300, true}; }
  static JsonRange non_negative() { return {0.0, 1e300, false}; }
  static JsonRange unit() { return {0.0, 1.0, false}; }
  bool contains(double v) const { return (min_open ? v > min : v >= min) && v <= max; }
  std::string describe() const;
};

/// One value of a document with its JSON pointer. Every typed read of a wrong type or an
/// out-of-range number records an error at the value (json/type, json/number-range) and
/// returns nothing, so the caller goes on reading.
class JsonValue {
 public:
  JsonValue(const nlohmann::json& json, std::string pointer, JsonContext& context)
      : json_(&json), pointer_(std::move(pointer)), context_(&context) {}
  /// The root of the context's document.
  static JsonValue root_of(JsonContext& context);

  const nlohmann::json& json() const { return *json_; }
  const std::string& pointer() const { return pointer_; }
  SourceLocation location() const;
  SourceLocation key_location() const;
  void error(const char* code, std::string message, std::string suggestion = "") const {
    context_->error(code, pointer_, std::move(message), std::move(suggestion));
  }

  /// Errors unless this is an object whose keys are all in `allowed` (misspelt keys get a
  /// suggestion). Returns false when it is not an object.
  bool expect_object(std::initializer_list<const char*> allowed) const;
  /// The elements of an array (errors and returns none when it is not one).
  std::vector<JsonValue> elements() const;
  /// The members of an object, by key (errors and returns none when it is not one).
  std::vector<std::pair<std::string, JsonValue>> members() const;

  bool has(const char* key) const;
  std::optional<JsonValue> member(const char* key) const;
  /// A required member; a missing one is an error at this object.
  std::optional<JsonValue> require(const char* key) const;

  std::optional<std::string> as_string() const;
  std::optional<double> as_number(const JsonRange& range = {}) const;
  /// An integer in [min, max]; a fraction or a number outside the bounds is an error.
  std::optional<std::int64_t> as_integer(std::int64_t min, std::int64_t max) const;
  std::optional<bool> as_bool() const;

  std::string string_or(const char* key, std::string fallback) const;
  std::optional<std::string> required_string(const char* key) const;
  double number_or(const char* key, double fallback, const JsonRange& range = {}) const;
  std::int64_t integer_or(const char* key, std::int64_t fallback, std::int64_t min,
                          std::int64_t max) const;
  bool bool_or(const char* key, bool fallback) const;

 private:
  const nlohmann::json* json_;
  std::string pointer_;
  JsonContext* context_;
};

}  // namespace pdbt::logic
