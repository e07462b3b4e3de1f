#pragma once
// The codes of the diagnostics the logic layer produces (Diagnostic::code). A code names a kind
// of problem, "area/kebab-case"; tools decide rules and exit codes by it, so a code never
// changes once published. docs/diagnostics.md lists every code; a test keeps the two in step.

namespace pdbt::logic::codes {

// Reading any input file (read_input_file).
inline constexpr char kIoCannotRead[] = "io/cannot-read";
inline constexpr char kIoNotAFile[] = "io/not-a-file";
inline constexpr char kIoTooLarge[] = "io/too-large";
// A file named by an input lies outside the input's folder (confine.hpp).
inline constexpr char kIoOutsideFolder[] = "io/outside-folder";

// JSON documents (json_document.hpp).
inline constexpr char kJsonSyntax[] = "json/syntax";
inline constexpr char kJsonTooDeep[] = "json/too-deep";
inline constexpr char kJsonType[] = "json/type";
inline constexpr char kJsonUnknownKey[] = "json/unknown-key";
inline constexpr char kJsonMissingKey[] = "json/missing-key";
inline constexpr char kJsonNumberRange[] = "json/number-range";

// The policy language (parser.hpp).
inline constexpr char kPolicySyntax[] = "policy/syntax";
inline constexpr char kPolicyTooDeep[] = "policy/too-deep";
inline constexpr char kPolicyReservedName[] = "policy/reserved-name";
inline constexpr char kPolicyDuplicate[] = "policy/duplicate";
inline constexpr char kPolicyHierarchyCycle[] = "policy/hierarchy-cycle";
inline constexpr char kPolicyUnknownName[] = "policy/unknown-name";
inline constexpr char kPolicyUnknownLevel[] = "policy/unknown-level";
// Numbers in the policy language (`numbers { ... }` and comparisons).
inline constexpr char kPolicyNonLinear[] = "policy/non-linear";
inline constexpr char kPolicyUnitMismatch[] = "policy/unit-mismatch";
inline constexpr char kPolicyBadRange[] = "policy/bad-range";
inline constexpr char kPolicyNumberRange[] = "policy/number-range";

// Drools import (drl.hpp).
inline constexpr char kDrlSyntax[] = "drl/syntax";
inline constexpr char kDrlTooDeep[] = "drl/too-deep";
inline constexpr char kDrlNeedsOntology[] = "drl/needs-ontology";
inline constexpr char kDrlUnknownName[] = "drl/unknown-name";
inline constexpr char kDrlAddedToOntology[] = "drl/added-to-ontology";
inline constexpr char kDrlBadName[] = "drl/bad-name";
inline constexpr char kDrlVariable[] = "drl/variable";
inline constexpr char kDrlNotUnderstood[] = "drl/not-understood";
inline constexpr char kDrlIgnored[] = "drl/ignored";
inline constexpr char kDrlReading[] = "drl/reading";
inline constexpr char kDrlMappingSyntax[] = "drl/mapping-syntax";
inline constexpr char kDrlMappingUnused[] = "drl/mapping-unused";

}  // namespace pdbt::logic::codes
