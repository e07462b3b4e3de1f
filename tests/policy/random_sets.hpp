#pragma once
// Random small policy sets for solver-vs-brute-force tests: up to 12 atoms with ontology-like
// implication axioms, constraints, several levels, overlapping exclusive groups.
#include <random>

#include "pdbt/logic/policy_set.hpp"

namespace pdbt::reference {

struct RandomSetOptions {
  int max_atoms = 12;
  int max_policies = 8;
  int max_levels = 3;
  int max_actions = 4;
  int max_constraints = 2;
};

logic::PolicySet random_policy_set(std::mt19937& rng, const RandomSetOptions& options = {});

}  // namespace pdbt::reference
