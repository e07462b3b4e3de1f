#include "json_reader.hpp"

#include <sstream>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::sim::detail {

void JsonContext::error(const char* code, const std::string& pointer, std::string message,
                        std::string suggestion, bool at_key) {
  logic::Diagnostic d;
  d.code = code;
  d.location = document->locate(pointer, at_key);
  d.message = std::move(message);
  d.suggestion = std::move(suggestion);
  diagnostics.push_back(std::move(d));
}

std::string Range::describe() const {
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

logic::SourceLocation JsonValue::location() const {
  return context_->document->locate(pointer_);
}

static const char* type_name(const nlohmann::json& j) {
  return j.type_name();
}

bool JsonValue::expect_object(std::initializer_list<const char*> allowed) const {
  if (!json_->is_object()) {
    error(logic::codes::kJsonType, std::string("expected an object, got ") + type_name(*json_));
    return false;
  }
  std::vector<std::string> names(allowed.begin(), allowed.end());
  for (const auto& [key, value] : json_->items()) {
    if (std::find(names.begin(), names.end(), key) != names.end()) continue;
    context_->error(logic::codes::kJsonUnknownKey, pointer_ + "/" + pointer_escape(key),
                    "unknown field '" + key + "'", logic::closest_name(key, names), true);
  }
  return true;
}

std::vector<JsonValue> JsonValue::elements() const {
  std::vector<JsonValue> out;
  if (!json_->is_array()) {
    error(logic::codes::kJsonType, std::string("expected an array, got ") + type_name(*json_));
    return out;
  }
  for (std::size_t i = 0; i < json_->size(); ++i) {
    out.emplace_back((*json_)[i], pointer_ + "/" + std::to_string(i), *context_);
  }
  return out;
}

bool JsonValue::has(const char* key) const {
  return json_->is_object() && json_->contains(key);
}

std::optional<JsonValue> JsonValue::member(const char* key) const {
  if (!has(key)) return std::nullopt;
  return JsonValue((*json_)[key], pointer_ + "/" + pointer_escape(key), *context_);
}

std::optional<JsonValue> JsonValue::require(const char* key) const {
  auto m = member(key);
  if (!m && json_->is_object())
    error(logic::codes::kJsonMissingKey, std::string("missing required field '") + key + "'");
  return m;
}

std::optional<std::string> JsonValue::as_string() const {
  if (json_->is_string()) return json_->get<std::string>();
  error(logic::codes::kJsonType, std::string("expected a string, got ") + type_name(*json_));
  return std::nullopt;
}

std::optional<double> JsonValue::as_number(const Range& range) const {
  if (!json_->is_number()) {
    error(logic::codes::kJsonType, std::string("expected a number, got ") + type_name(*json_));
    return std::nullopt;
  }
  double v = json_->get<double>();
  if (!range.contains(v)) {
    std::ostringstream out;
    out << "value " << v << " out of range: must be " << range.describe();
    error(logic::codes::kJsonNumberRange, out.str());
    return std::nullopt;
  }
  return v;
}

std::optional<bool> JsonValue::as_bool() const {
  if (json_->is_boolean()) return json_->get<bool>();
  error(logic::codes::kJsonType, std::string("expected true or false, got ") + type_name(*json_));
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

double JsonValue::number_or(const char* key, double fallback, const Range& range) const {
  auto m = member(key);
  if (!m) return fallback;
  return m->as_number(range).value_or(fallback);
}

bool JsonValue::bool_or(const char* key, bool fallback) const {
  auto m = member(key);
  if (!m) return fallback;
  return m->as_bool().value_or(fallback);
}

}  // namespace pdbt::sim::detail
