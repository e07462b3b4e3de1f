#pragma once
// How a Switch compares its `variable` with a case, on pdbt's values. BT.CPP reads both ports
// as strings and calls details::CheckStringEquality (switch_node.cpp): equal texts match; else
// both parsed as integers (an enum name counts as its value) match when equal; else both parsed
// as reals match when they differ by at most float's epsilon. A pdbt value is an int32, or an
// interned string (Tree::strings); its text is the string, or the integer in decimal, as
// BT.CPP's getInput<std::string> prints an integer entry.
//
// The symbolic engines need the comparison as a finite formula: `values_matching` gives every
// value a literal case matches, `unequal_matches` every pair of different values that match.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pdbt/bt/tree.hpp"

namespace pdbt::bt {

/// BT.CPP's details::CheckStringEquality with `tree.enums` as the enum registry.
bool switch_texts_match(const Tree& tree, std::string_view a, std::string_view b);
/// The text BT.CPP's getInput<std::string> reads for a value.
std::string switch_value_text(const Tree& tree, std::int32_t value);
/// Whether the values `a` and `b` match.
bool switch_values_match(const Tree& tree, std::int32_t a, std::int32_t b);
/// Whether `value` matches the literal `text`.
bool switch_value_matches_text(const Tree& tree, std::int32_t value, std::string_view text);
/// Every value (an integer or an interned string) that matches the literal `text`, ascending.
std::vector<std::int32_t> values_matching(const Tree& tree, std::string_view text);
/// Every ordered pair of different values that match, e.g. the string "1" and the integer 1.
std::vector<std::pair<std::int32_t, std::int32_t>> unequal_matches(const Tree& tree);

}  // namespace pdbt::bt
