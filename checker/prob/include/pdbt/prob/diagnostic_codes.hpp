#pragma once
// The codes of the diagnostics probabilistic model checking produces (Diagnostic::code),
// "area/kebab-case". docs/diagnostics.md lists every code; a test keeps the two in step.

namespace pdbt::prob::codes {

inline constexpr char kProperty[] = "prob/property";  // a probabilistic property is unusable
inline constexpr char kModel[] = "prob/model";  // the model has a tick without a valid valuation
inline constexpr char kLimit[] = "prob/limit";  // a cap, the deadline, or a too wide state
inline constexpr char kInternal[] = "prob/internal";  // the builder contradicted itself (a bug)

}  // namespace pdbt::prob::codes
