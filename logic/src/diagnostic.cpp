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

std::string printable(std::string_view text) {
  static const char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (byte < 0x20 || byte == 0x7f) {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

std::string format(const Diagnostic& diagnostic) {
  std::string out =
      diagnostic.location.file.empty() ? "<input>" : printable(diagnostic.location.file);
  if (diagnostic.location.line > 0) {
    out += ":" + std::to_string(diagnostic.location.line);
    if (diagnostic.location.column > 0) out += ":" + std::to_string(diagnostic.location.column);
  }
  out += ": ";
  out += severity_word(diagnostic.severity);
  out += ": " + printable(diagnostic.message);
  if (!diagnostic.suggestion.empty())
    out += " (did you mean '" + printable(diagnostic.suggestion) + "'?)";
  return out;
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) {
    if (d.severity == Severity::Error) return true;
  }
  return false;
}

}  // namespace pdbt::logic
