#include "pdbt/logic/parser.hpp"

#include <fstream>
#include <sstream>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "resolve.hpp"
#include "syntax.hpp"

namespace pdbt::logic {

Result<PolicySet> parse_policy_text(std::string_view text, const std::string& file) {
  Result<PolicySet> result;
  detail::RawFile raw = detail::parse_file_syntax(text, file, result.diagnostics);
  if (has_errors(result.diagnostics)) return result;  // resolving a broken tree only adds noise
  PolicySet set = detail::resolve_file(raw, file, result.diagnostics);
  if (!has_errors(result.diagnostics)) result.value = std::move(set);
  return result;
}

Result<PolicySet> parse_policy_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    Result<PolicySet> result;
    result.diagnostics.push_back(
        {Severity::Error, {path, 0, 0}, "cannot read the file", {}, codes::kIoCannotRead});
    return result;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_policy_text(buffer.str(), path);
}

Result<Expr> parse_expression(std::string_view text, const PolicySet& symbols,
                              const SourceLocation& start) {
  Result<Expr> result;
  auto raw = detail::parse_expression_syntax(text, start, result.diagnostics);
  if (!raw) return result;
  result.value = detail::resolve_expression(*raw, symbols, result.diagnostics);
  return result;
}

}  // namespace pdbt::logic
