#pragma once
// The mission's number dynamics checked against the policies' declared numbers
// (number_dynamics.hpp): located errors for an unknown number, a drop or an initial interval
// the number's kind or range cannot take, and a held number without the bounds it needs.
#include <vector>

#include "pdbt/bt/mission.hpp"

namespace pdbt::bt::detail {

/// One entry per policy number, in declaration order; errors are appended to `diagnostics`.
std::vector<NumberDynamics> resolve_number_dynamics(const Mission& mission,
                                                    const logic::PolicySet& policies,
                                                    std::vector<logic::Diagnostic>& diagnostics);

/// The dynamics entry of `number` in the mission, or nullptr when the number is free.
const NumberDynamicsSpec* find_number_dynamics(const Mission& mission, const std::string& number);

}  // namespace pdbt::bt::detail
