#pragma once
// Typed, located reading of a JsonDocument: every wrong type, missing field, out-of-range number
// or unknown key becomes a diagnostic at the offending value, and reading goes on so that one
// load reports every error.
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "json_document.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/sim/diagnostic_codes.hpp"

namespace pdbt::sim::detail {

struct JsonContext {
  const JsonDocument* document = nullptr;
  std::vector<logic::Diagnostic> diagnostics;

  /// `code` names the kind of problem (logic::codes, sim::codes).
  void error(const char* code, const std::string& pointer, std::string message,
             std::string suggestion = "", bool at_key = false);
};

/// Bounds for numbers; both inclusive unless `open` says otherwise.
struct Range {
  double min = -1e300;
  double max = 1e300;
  bool min_open = false;  // min itself is not allowed

  static Range positive() { return {0.0, 1e300, true}; }
  static Range non_negative() { return {0.0, 1e300, false}; }
  static Range unit() { return {0.0, 1.0, false}; }
  bool contains(double v) const { return (min_open ? v > min : v >= min) && v <= max; }
  std::string describe() const;
};

/// One value of the document with its JSON pointer.
class JsonValue {
 public:
  JsonValue(const nlohmann::json& json, std::string pointer, JsonContext& context)
      : json_(&json), pointer_(std::move(pointer)), context_(&context) {}

  const nlohmann::json& json() const { return *json_; }
  const std::string& pointer() const { return pointer_; }
  logic::SourceLocation location() const;
  void error(const char* code, std::string message) const {
    context_->error(code, pointer_, std::move(message));
  }

  /// Errors unless this is an object whose keys are all in `allowed` (misspelt keys get a
  /// suggestion). Returns false when it is not an object.
  bool expect_object(std::initializer_list<const char*> allowed) const;
  /// The elements of an array (errors and returns none when it is not one).
  std::vector<JsonValue> elements() const;

  bool has(const char* key) const;
  std::optional<JsonValue> member(const char* key) const;
  /// A required member; a missing one is an error at this object.
  std::optional<JsonValue> require(const char* key) const;

  std::optional<std::string> as_string() const;
  std::optional<double> as_number(const Range& range = {}) const;
  std::optional<bool> as_bool() const;

  std::string string_or(const char* key, std::string fallback) const;
  std::optional<std::string> required_string(const char* key) const;
  double number_or(const char* key, double fallback, const Range& range = {}) const;
  bool bool_or(const char* key, bool fallback) const;

 private:
  const nlohmann::json* json_;
  std::string pointer_;
  JsonContext* context_;
};

}  // namespace pdbt::sim::detail
