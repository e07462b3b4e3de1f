#pragma once
// Builds the parts of the mission report (report_html.hpp documents the document) from the
// layers' own results. Each function is one section; `pdbt mission` calls them in order.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::mission {

/// { levels, items: [ {name, level, text, line} ] } (the check result is added by the caller).
nlohmann::json policies_json(const logic::PolicySet& set);
/// The class tree: roots are classes without a superclass; attributes by their short name.
nlohmann::json ontology_json(const logic::PolicySet& set);
/// { svg, nodes, gated, never_ticked } with `ticked` per node (empty: coverage unknown).
nlohmann::json tree_json(const bt::Tree& tree, const logic::PolicySet& set,
                         const std::vector<bool>& ticked);

}  // namespace pdbt::mission
