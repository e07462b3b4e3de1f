#pragma once
// The located reader of mission.json sections, shared by the files that read them: every
// error is reported at the offending key or value (file:line:col).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/json_document.hpp"

namespace pdbt::bt::detail {

using nlohmann::json;

struct Reader {
  logic::JsonContext& context;
  std::vector<logic::Diagnostic>& diags = context.diagnostics;

  logic::SourceLocation value(const std::string& pointer) const {
    return context.document->locate(pointer);
  }
  logic::SourceLocation key(const std::string& pointer) const {
    return context.document->locate(pointer, true);
  }

  void error_at(const char* code, const logic::SourceLocation& at, std::string message,
                std::string suggestion = {}) {
    diags.push_back({logic::Severity::Error, at, std::move(message), std::move(suggestion), code});
  }
  void error(const char* code, const std::string& pointer, std::string message,
             std::string suggestion = {}) {
    error_at(code, value(pointer), std::move(message), std::move(suggestion));
  }
  // A key the mission format does not have (the message names it, the suggestion a near key).
  void key_error(const std::string& pointer, std::string message, std::string suggestion = {}) {
    error_at(codes::kMissionUnknownKey, key(pointer), std::move(message), std::move(suggestion));
  }
  // A string's first character (inside the quotes), for formulas parsed later.
  logic::SourceLocation inside(const std::string& pointer) {
    auto loc = value(pointer);
    ++loc.column;
    return loc;
  }
  bool string(const json& j, const std::string& pointer, std::string& out) {
    if (!j.is_string()) {
      error(codes::kMissionShape, pointer, "expected a string");
      return false;
    }
    out = j.get<std::string>();
    return true;
  }
  bool integer(const json& j, const std::string& pointer, int& out, int min) {
    if (!j.is_number_integer() || j.get<long long>() < min || j.get<long long>() > 1000000000) {
      error(codes::kMissionShape, pointer, "expected an integer >= " + std::to_string(min));
      return false;
    }
    out = j.get<int>();
    return true;
  }
};

}  // namespace pdbt::bt::detail
