// A comparison written outside the policy file (a tree condition, a mission property) as an
// atom of the policies (parser.hpp, add_comparison_atom).
#include "linear.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/suggest.hpp"
#include "syntax.hpp"

namespace pdbt::logic {

namespace {
std::optional<int> index_of(const std::vector<NumberVar>& numbers, const std::string& name) {
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    if (numbers[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}
}  // namespace

Result<int> add_comparison_atom(PolicySet& set, std::string_view text,
                                const SourceLocation& start) {
  Result<int> result;
  auto& diags = result.diagnostics;
  auto raw = detail::parse_expression_syntax(text, start, diags);
  if (!raw) return result;
  if (raw->op != Op::Atom || !raw->comparison) {
    diags.push_back({Severity::Error,
                     start,
                     "expected one comparison of numbers, as 'battery < 25'",
                     {},
                     codes::kPolicyUnknownName});
    return result;
  }
  const std::string name = detail::comparison_name(*raw->comparison);
  if (auto atom = set.find_atom(name)) {
    result.value = *atom;
    return result;
  }
  std::vector<std::string> number_names;
  for (const auto& v : set.numbers) number_names.push_back(v.name);
  detail::NumberScope scope{set.numbers,
                            [&](const std::string& n) { return index_of(set.numbers, n); },
                            [&](const std::string& n) { return set.find_atom(n).has_value(); },
                            [&](const std::string& n) { return closest_name(n, number_names); }};
  auto linear = detail::linearise(*raw->comparison, scope, diags);
  if (!linear) return result;
  const auto* comparison = std::get_if<LinearComparison>(&*linear);
  if (!comparison) {
    diags.push_back({Severity::Error,
                     raw->location,
                     "'" + name + "' compares constants only: it names no number",
                     {},
                     codes::kPolicyUnknownName});
    return result;
  }
  const int atom = static_cast<int>(set.atoms.size());
  set.atoms.push_back({name, AtomKind::Comparison, raw->location});
  set.comparisons.push_back({atom, *comparison});
  result.value = atom;
  return result;
}

}  // namespace pdbt::logic
