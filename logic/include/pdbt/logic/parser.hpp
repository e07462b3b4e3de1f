#pragma once
// The policy language parser (docs/policy-language.md). Returns diagnostics; never prints.
#include <string>
#include <string_view>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::logic {

/// How deeply parentheses may nest in a policy expression; deeper input is a located
/// `policy/too-deep` error. Chains of one operator (`a & b & ...`, `a -> b -> ...`, `!!...`)
/// do not nest, so the parsed formula is at most a few nodes deeper per parenthesis.
inline constexpr int kMaxPolicyNesting = 256;

/// Parses and resolves a whole policy file's text. On any error the value is empty and the
/// diagnostics say where and why (unknown names carry a suggestion). `file` names the input in
/// locations.
Result<PolicySet> parse_policy_text(std::string_view text, const std::string& file);

/// Reads `path` and parses it; an unreadable file is an error located at `path`.
Result<PolicySet> parse_policy_file(const std::string& path);

/// Parses a full expression (`expr` of the grammar) over the atoms of `symbols`, e.g. a mission
/// property or a tree condition. `start` is where the text begins, so locations point into the
/// enclosing file.
Result<Expr> parse_expression(std::string_view text, const PolicySet& symbols,
                              const SourceLocation& start);

/// The atom of one comparison of numbers written outside the policy file (`battery < 25` in a
/// tree condition or a mission property): the file's atom when it states the same comparison
/// (as comparison atoms are named: normalised spacing), else a new Comparison atom appended to
/// `set` (after every other atom, so existing indices stay). Located errors for anything but
/// one comparison, unknown names, non-linear terms, unit mismatches, and constants only.
Result<int> add_comparison_atom(PolicySet& set, std::string_view text, const SourceLocation& start);

}  // namespace pdbt::logic
