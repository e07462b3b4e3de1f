#pragma once
// Random small numeric policy sets, written as policy text (so the parser is exercised too), and
// their situations: the valuations that some values of the numbers give, found two ways.
#include <random>
#include <string>
#include <vector>

#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::reference {

/// Up to 2 Boolean atoms, 1-2 numbers (an int in [0, 10], a real in [0, 10]), up to 6 policies
/// over comparisons with constants; with `multi`, also comparisons of two numbers.
std::string random_numeric_policy_text(std::mt19937& rng, bool multi);

/// The situations over a finite grid: every integer of an int's range; for a real, every
/// constant it is compared with and the midpoints between them. Exact when every comparison
/// has one number (each region between thresholds has a grid point).
std::vector<logic::Valuation> grid_situations(const logic::PolicySet& set);

/// The situations by asking Z3 (its own encoding, in real arithmetic with integrality
/// constraints) which valuations of the comparison atoms some numbers realise.
std::vector<logic::Valuation> z3_situations(const logic::PolicySet& set);

}  // namespace pdbt::reference
