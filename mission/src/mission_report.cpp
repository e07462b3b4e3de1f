#include "pdbt/mission/mission_report.hpp"

#include "pdbt/mission/report_tree_svg.hpp"

namespace pdbt::mission {

using nlohmann::json;

json policies_json(const logic::PolicySet& set) {
  json levels = json::array();
  for (const auto& level : set.levels) levels.push_back(level.name);
  json items = json::array();
  for (const auto& p : set.policies) {
    items.push_back({{"name", p.name},
                     {"level", set.levels[static_cast<std::size_t>(p.level)].name},
                     {"text", p.source_text},
                     {"line", p.location.line}});
  }
  return {{"levels", levels}, {"items", items}};
}

namespace {
json class_json(const logic::PolicySet& set, int index) {
  const auto& c = set.classes[static_cast<std::size_t>(index)];
  json attributes = json::array();
  for (int atom : c.attributes) {
    const std::string& full = set.atoms[static_cast<std::size_t>(atom)].name;
    attributes.push_back(full.substr(full.find('.') + 1));
  }
  json children = json::array();
  for (int sub : c.subclasses) {
    // Show a class under its first superclass only, so the tree stays a tree.
    if (set.classes[static_cast<std::size_t>(sub)].parent == index) {
      children.push_back(class_json(set, sub));
    }
  }
  return {{"name", c.name}, {"attributes", attributes}, {"children", children}};
}
}  // namespace

json ontology_json(const logic::PolicySet& set) {
  json roots = json::array();
  for (std::size_t i = 0; i < set.classes.size(); ++i) {
    if (!set.classes[i].parent) roots.push_back(class_json(set, static_cast<int>(i)));
  }
  return roots;
}

json tree_json(const bt::Tree& tree, const logic::PolicySet& set, const std::vector<bool>& ticked) {
  int gated = 0;
  json never = json::array();
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const auto& n = tree.nodes[i];
    if (n.leaf.performs >= 0 && n.leaf.gated) ++gated;
    if (!ticked.empty() && !ticked[i]) never.push_back(n.path);
  }
  TreeSvgOptions options{set.action_names(), ticked};
  return {{"svg", render_tree_svg(tree, options)},
          {"nodes", tree.nodes.size()},
          {"gated", gated},
          {"never_ticked", never}};
}

}  // namespace pdbt::mission
