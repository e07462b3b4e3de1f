#pragma once
// Name resolution: turns the syntax tree into a PolicySet (declarations, ontology axioms, levels),
// reporting unknown or duplicate names with suggestions.
#include <vector>

#include "pdbt/logic/policy_set.hpp"
#include "syntax.hpp"

namespace pdbt::logic::detail {

/// Resolves `raw` into a PolicySet named after `file`; errors are appended to `diagnostics`.
PolicySet resolve_file(const RawFile& raw, const std::string& file,
                       std::vector<Diagnostic>& diagnostics);

/// Resolves an expression's names against the atoms of `symbols`.
std::optional<Expr> resolve_expression(const RawExpr& raw, const PolicySet& symbols,
                                       std::vector<Diagnostic>& diagnostics);

}  // namespace pdbt::logic::detail
