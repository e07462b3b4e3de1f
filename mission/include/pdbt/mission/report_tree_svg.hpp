#pragma once
// The behavior tree as an SVG diagram for reports, drawn by pdbt itself (no Graphviz needed):
// an indented tree, one row per node, shaped by kind, gated action nodes marked with their
// policy action, nodes never ticked in any run shaded.
#include <string>
#include <vector>

#include "pdbt/bt/tree.hpp"

namespace pdbt::mission {

struct TreeSvgOptions {
  std::vector<std::string> action_names;  // policy actions, for the gate labels
  /// Per node: ticked at least once in some run. Empty: no coverage known (nothing shaded).
  std::vector<bool> ticked;
};

std::string render_tree_svg(const bt::Tree& tree, const TreeSvgOptions& options);

}  // namespace pdbt::mission
