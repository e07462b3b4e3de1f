#pragma once
// The probabilistic parts of mission.json (docs/verification.md, "Probabilistic model
// checking"): the "probabilities" section, weighted leaf outcomes in bindings, and the
// probabilistic property forms. Errors are located at the offending key or value.
#include <string>

#include "mission_reader.hpp"
#include "pdbt/bt/mission.hpp"

namespace pdbt::bt::detail {

/// `"outcomes": { "RUNNING": 0.8, "SUCCESS": 0.2 }`: sets the binding's outcome mask (the keys)
/// and weights; the weights must lie in [0, 1] and sum to 1.
void read_outcome_weights(Reader& r, const json& j, const std::string& ptr, BindingSpec& b);

/// `"probabilities": { "atoms": { "A": 0.1 } }` (atom names are checked by load_mission).
void read_probabilities(Reader& r, const json& j, const std::string& ptr, Mission& m);

/// Whether a property object has one of the probabilistic forms.
bool is_probabilistic_property(const json& j);
/// Reads one probabilistic property into m.probabilistic_properties.
void read_probabilistic_property(Reader& r, const json& j, const std::string& ptr, Mission& m);

}  // namespace pdbt::bt::detail
