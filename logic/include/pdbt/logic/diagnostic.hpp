#pragma once
// Located diagnostics. Parsers and loaders return these; only the CLI prints them.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pdbt::logic {

/// A position in an input file. Lines and columns count from 1; 0 means "unknown".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLocation location;
  std::string message;
  /// A replacement the user probably meant (shown as "did you mean 'X'?"), empty if none.
  std::string suggestion;
  /// The kind of problem, "area/kebab-case" (see diagnostic_codes.hpp and docs/diagnostics.md).
  /// Tools classify a diagnostic by this, never by its message; format() does not print it.
  std::string code = {};
};

/// "file:line:col: error: message (did you mean 'X'?)" — the one format every tool prints, on
/// one line: control characters in the file name, message and suggestion (names from inputs)
/// are written as printable() does, so an input cannot forge or hide lines of the output.
std::string format(const Diagnostic& diagnostic);

/// `text` with control characters escaped: \n, \t, \r and \xNN for the rest (and DEL).
std::string printable(std::string_view text);

/// True when any diagnostic is an error.
bool has_errors(const std::vector<Diagnostic>& diagnostics);

/// A value or the reason it could not be made. `value` is empty exactly when `diagnostics`
/// holds an error; warnings may accompany a value.
template <class T>
struct Result {
  std::optional<T> value;
  std::vector<Diagnostic> diagnostics;

  bool ok() const { return value.has_value(); }
};

}  // namespace pdbt::logic
