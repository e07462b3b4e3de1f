#pragma once
// Turns a parsed comparison into a linear comparison over the declared numbers, checking that
// it is linear and that its units agree.
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/numbers.hpp"
#include "syntax.hpp"

namespace pdbt::logic::detail {

/// What a term may name: the declared numbers, looked up by name; `atom_names` only words the
/// error when a term names an atom.
struct NumberScope {
  const std::vector<NumberVar>& numbers;
  std::function<std::optional<int>(const std::string&)> find;
  std::function<bool(const std::string&)> is_atom;
  std::function<std::string(const std::string&)> suggest;  // closest number name, or ""
};

/// The normalised comparison, or a bool when no variable is left (`2 < 3`), or nothing after a
/// located error (unknown name, non-linear term, unit mismatch, number too large).
using Linearised = std::variant<LinearComparison, bool>;
std::optional<Linearised> linearise(const RawComparison& raw, const NumberScope& scope,
                                    std::vector<Diagnostic>& diagnostics);

/// The value of a range bound (a number, possibly negated); nothing when too large.
std::optional<Rational> bound_value(const RawTerm& bound);

}  // namespace pdbt::logic::detail
