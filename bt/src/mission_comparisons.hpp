#pragma once
// Comparisons of numbers that the mission writes outside the policy file: a binding's
// `"reads": "battery < 25"` and a property's `battery < 10`. They become comparison atoms of
// the mission's policies (logic::add_comparison_atom) before the tree is built, so that every
// layer sees one atom list and the model checker's regions include their constants.
#include <vector>

#include "pdbt/bt/mission.hpp"
#include "property_lexer.hpp"

namespace pdbt::bt::detail {

/// The comparison `tokens[i] op [-]constant` of a property, when tokens[i] names a declared
/// number, as the text add_comparison_atom reads ("battery < 10"); nullopt otherwise.
std::optional<std::string> property_comparison(const std::vector<PToken>& tokens, std::size_t i,
                                               const logic::PolicySet& policies);

/// Whether a binding's `reads` text is a comparison rather than an atom's name.
bool reads_a_comparison(const std::string& text);

/// Adds the comparisons of `mission`'s literal `reads` and of its (also probabilistic)
/// property formulas to `policies`; errors in the reads are appended to `diagnostics` (a
/// property's own errors are its compiler's to report).
void add_mission_comparisons(const Mission& mission, logic::PolicySet& policies,
                             std::vector<logic::Diagnostic>& diagnostics);

}  // namespace pdbt::bt::detail
