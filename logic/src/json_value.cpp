// JsonValue: typed, located reading of a JsonDocument's values.
#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/json_document.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::logic {

void JsonContext::error(const char* code, const std::string& pointer, std::string message,
                        std::string suggestion, bool at_key) {
  Diagnostic d;
  d.code = code;
  d.location = document->locate(pointer, at_key);
  d.message = std::move(message);
  d.suggestion = std::move(suggestion);
  diagnostics.push_back(std::move(d));
}

std::string JsonRange::describe() const {
  std::ostringstream out;
  if (min > -1e299 && max < 1e299) {
    out << "in " << (min_open ? "(" : "[") << min << ", " << max << "]";
  } else if (min > -1e299) {
    out << (min_open ? "> " : ">= ") << min;
  } else {
    out << "<= " << max;
  }
  return out.str();
}

JsonValue JsonValue::root_of(JsonContext& context) {
  return JsonValue(context.document->root(), "", context);
}

SourceLocation JsonValue::location() const {
  return context_->document->locate(pointer_);
}

SourceLocation JsonValue::key_location() const {
  return context_->document->locate(pointer_, true);
}

bool JsonValue::expect_object(std::initializer_list<const char*> allowed) const {
  if (!json_->is_object()) {
    error(codes::kJsonType, std::string("expected an object, got ") + json_->type_name());
    return false;
  }
  std::vector<std::string> names(allowed.begin(), allowed.end());
  for (const auto& [key, value] : json_->items()) {
    if (std::find(names.begin(), names.end(), key) != names.end()) continue;
    context_->error(codes::kJsonUnknownKey, pointer_ + "/" + json_pointer_escape(key),
                    "unknown field '" + key + "'", closest_name(key, names), true);
  }
  return true;
}

std::vector<JsonValue> JsonValue::elements() const {
  std::vector<JsonValue> out;
  if (!json_->is_array()) {
    error(codes::kJsonType, std::string("expected an array, got ") + json_->type_name());
    return out;
  }
  for (std::size_t i = 0; i < json_->size(); ++i) {
    out.emplace_back((*json_)[i], pointer_ + "/" + std::to_string(i), *context_);
  }
  return out;
}

std::vector<std::pair<std::string, JsonValue>> JsonValue::members() const {
  std::vector<std::pair<std::string, JsonValue>> out;
  if (!json_->is_object()) {
    error(codes::kJsonType, std::string("expected an object, got ") + json_->type_name());
    return out;
  }
  for (const auto& [key, value] : json_->items()) {
    out.emplace_back(key, JsonValue(value, pointer_ + "/" + json_pointer_escape(key), *context_));
  }
  return out;
}

bool JsonValue::has(const char* key) const {
  return json_->is_object() && json_->contains(key);
}

std::optional<JsonValue> JsonValue::member(const char* key) const {
  if (!has(key)) return std::nullopt;
  return JsonValue((*json_)[key], pointer_ + "/" + json_pointer_escape(key), *context_);
}

std::optional<JsonValue> JsonValue::require(const char* key) const {
  auto m = member(key);
  if (!m && json_->is_object())
    error(codes::kJsonMissingKey, std::string("missing required field '") + key + "'");
  return m;
}

std::optional<std::string> JsonValue::as_string() const {
  if (json_->is_string()) return json_->get<std::string>();
  error(codes::kJsonType, std::string("expected a string, got ") + json_->type_name());
  return std::nullopt;
}

std::optional<double> JsonValue::as_number(const JsonRange& range) const {
  if (!json_->is_number()) {
    error(codes::kJsonType, std::string("expected a number, got ") + json_->type_name());
    return std::nullopt;
  }
  double v = json_->get<double>();
  if (!range.contains(v)) {
    std::ostringstream out;
    out << "value " << v << " out of range: must be " << range.describe();
    error(codes::kJsonNumberRange, out.str());
    return std::nullopt;
  }
  return v;
}

// The integer a JSON number stands for, if it is one that fits in 64 bits; compared in the
// type nlohmann holds it in, so that 2^64 or 1e30 is never wrapped into range first.
static std::optional<std::int64_t> exact_integer(const nlohmann::json& j) {
  if (j.is_number_unsigned()) {
    auto u = j.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(INT64_MAX)) return std::nullopt;
    return static_cast<std::int64_t>(u);
  }
  if (j.is_number_integer()) return j.get<std::int64_t>();
  double d = j.get<double>();
  if (d < -9.2e18 || d > 9.2e18) return std::nullopt;
  return static_cast<std::int64_t>(d);
}

std::optional<std::int64_t> JsonValue::as_integer(std::int64_t min, std::int64_t max) const {
  bool fraction =
      json_->is_number_float() && std::trunc(json_->get<double>()) != json_->get<double>();
  if (!json_->is_number() || fraction) {
    error(codes::kJsonType, std::string("expected an integer, got ") +
                                (fraction ? "a fraction" : json_->type_name()));
    return std::nullopt;
  }
  auto v = exact_integer(*json_);
  if (!v || *v < min || *v > max) {
    error(codes::kJsonNumberRange, "value " + json_->dump() + " out of range: must be in [" +
                                       std::to_string(min) + ", " + std::to_string(max) + "]");
    return std::nullopt;
  }
  return v;
}

std::optional<bool> JsonValue::as_bool() const {
  if (json_->is_boolean()) return json_->get<bool>();
  error(codes::kJsonType, std::string("expected true or false, got ") + json_->type_name());
  return std::nullopt;
}

std::string JsonValue::string_or(const char* key, std::string fallback) const {
  auto m = member(key);
  if (!m) return fallback;
  return m->as_string().value_or(fallback);
}

std::optional<std::string> JsonValue::required_string(const char* key) const {
  auto m = require(key);
  if (!m) return std::nullopt;
  return m->as_string();
}

double JsonValue::number_or(const char* key, double fallback, const JsonRange& range) const {
  auto m = member(key);
  if (!m) return fallback;
  return m->as_number(range).value_or(fallback);
}

std::int64_t JsonValue::integer_or(const char* key, std::int64_t fallback, std::int64_t min,
                                   std::int64_t max) const {
  auto m = member(key);
  if (!m) return fallback;
  return m->as_integer(min, max).value_or(fallback);
}

bool JsonValue::bool_or(const char* key, bool fallback) const {
  auto m = member(key);
  if (!m) return fallback;
  return m->as_bool().value_or(fallback);
}

}  // namespace pdbt::logic
