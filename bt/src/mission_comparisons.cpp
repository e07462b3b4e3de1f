#include "mission_comparisons.hpp"

#include "pdbt/logic/parser.hpp"
#include "property_lexer.hpp"

namespace pdbt::bt::detail {

namespace {
const char* spelling(PTok kind) {
  switch (kind) {
    case PTok::Eq:
      return "==";
    case PTok::Ne:
      return "!=";
    case PTok::Lt:
      return "<";
    case PTok::Le:
      return "<=";
    case PTok::Gt:
      return ">";
    default:
      return ">=";
  }
}

// `NUMBER op [-]constant` in a property formula's tokens.
void add_property_comparisons(const Mission& mission, const std::string& text,
                              const logic::SourceLocation& at, logic::PolicySet& policies) {
  if (text.empty()) return;
  const std::vector<PToken> tokens = tokenize_property(text, at);
  for (std::size_t i = 0; i + 2 < tokens.size(); ++i) {
    if (mission.find_variable(tokens[i].text)) continue;  // the property parser reads a variable
    if (auto comparison = property_comparison(tokens, i, policies))
      (void)logic::add_comparison_atom(policies, *comparison, tokens[i].location);
  }
}
}  // namespace

std::optional<std::string> property_comparison(const std::vector<PToken>& tokens, std::size_t i,
                                               const logic::PolicySet& policies) {
  if (tokens[i].kind != PTok::Name || !policies.find_number(tokens[i].text)) return std::nullopt;
  if (i + 2 >= tokens.size()) return std::nullopt;
  const PTok op = tokens[i + 1].kind;
  if (op < PTok::Eq || op > PTok::Ge) return std::nullopt;
  std::size_t at = i + 2;
  const bool negative = tokens[at].kind == PTok::Minus;
  if (negative) ++at;
  if (at >= tokens.size() || tokens[at].kind != PTok::Number) return std::nullopt;
  return tokens[i].text + " " + spelling(op) + " " + (negative ? "-" : "") + tokens[at].text;
}

bool reads_a_comparison(const std::string& text) {
  return !text.empty() && text.front() != '{' && text.find_first_of("<>=!") != std::string::npos;
}

void add_mission_comparisons(const Mission& mission, logic::PolicySet& policies,
                             std::vector<logic::Diagnostic>& diagnostics) {
  for (const BindingSpec& b : mission.bindings) {
    if (!reads_a_comparison(b.reads)) continue;
    auto atom = logic::add_comparison_atom(policies, b.reads, b.reads_location);
    diagnostics.insert(diagnostics.end(), atom.diagnostics.begin(), atom.diagnostics.end());
  }
  for (const PropertySource& p : mission.properties) {
    add_property_comparisons(mission, p.formula, p.formula_location, policies);
    add_property_comparisons(mission, p.response, p.response_location, policies);
  }
  for (const ProbPropertySource& p : mission.probabilistic_properties)
    add_property_comparisons(mission, p.formula, p.formula_location, policies);
}

}  // namespace pdbt::bt::detail
