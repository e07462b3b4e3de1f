#include "pdbt/logic/parser.hpp"

#include "pdbt/logic/input_file.hpp"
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
  std::vector<Diagnostic> diagnostics;
  auto text = read_input_file(path, diagnostics);
  if (!text) return {std::nullopt, std::move(diagnostics)};
  return parse_policy_text(*text, path);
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
