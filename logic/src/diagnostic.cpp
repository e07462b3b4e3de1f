#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::logic {

namespace {
const char* severity_word(Severity severity) {
  switch (severity) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    case Severity::Note:
      return "note";
  }
  return "error";
}
}  // namespace

std::string format(const Diagnostic& diagnostic) {
  std::string out = diagnostic.location.file.empty() ? "<input>" : diagnostic.location.file;
  if (diagnostic.location.line > 0) {
    out += ":" + std::to_string(diagnostic.location.line);
    if (diagnostic.location.column > 0) out += ":" + std::to_string(diagnostic.location.column);
  }
  out += ": ";
  out += severity_word(diagnostic.severity);
  out += ": " + diagnostic.message;
  if (!diagnostic.suggestion.empty()) out += " (did you mean '" + diagnostic.suggestion + "'?)";
  return out;
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) {
    if (d.severity == Severity::Error) return true;
  }
  return false;
}

}  // namespace pdbt::logic
