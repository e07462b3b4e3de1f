#pragma once
// Renderings of a CheckResult for `pdbt check` (docs/cli.md): compiler-style text that explains
// each conflict in words, the JSON report, and SARIF 2.1.0. Pure functions: no output.
#include <string>

#include "pdbt/policy/checker.hpp"

namespace pdbt::policy {

/// One line per conflict / override / finding ("file:line:col: error: ..."), each conflict
/// followed by its witness and core, then a summary line.
std::string to_text(const logic::PolicySet& set, const CheckResult& result);

/// {"status", "conflicts": [...], "findings": [...]} as docs/cli.md specifies (pretty-printed).
std::string to_json(const logic::PolicySet& set, const CheckResult& result);

/// SARIF 2.1.0: an error result per unresolved conflict, a note per override, a warning per
/// finding, located at the policies' lines.
std::string to_sarif(const logic::PolicySet& set, const CheckResult& result);

/// "when a Boobytrap is present and operatorSaysMove is false" ("in every situation" if empty).
std::string describe_witness(const logic::PolicySet& set,
                             const std::vector<WitnessLiteral>& witness);

/// "Boobytrap (line 14) forbids move and ObligateMove (line 20) obliges it".
std::string describe_clash(const logic::PolicySet& set, const Conflict& conflict);

}  // namespace pdbt::policy
