#include "pdbt/bt/document.hpp"

namespace pdbt::bt {

const std::string* Element::attribute(const std::string& name) const {
  for (const auto& [key, value] : attributes) {
    if (key == name) return &value;
  }
  return nullptr;
}

const char* to_string(PortDirection direction) {
  switch (direction) {
    case PortDirection::Input:
      return "input_port";
    case PortDirection::Output:
      return "output_port";
    case PortDirection::InOut:
      return "inout_port";
  }
  return "?";
}

const TreeDefinition* Document::find_tree(const std::string& id) const {
  for (const auto& tree : trees) {
    if (tree.id == id) return &tree;
  }
  return nullptr;
}

const NodeModel* Document::find_model(const std::string& id) const {
  for (const auto& model : models) {
    if (model.id == id) return &model;
  }
  return nullptr;
}

const TreeDefinition* Document::main() const {
  if (!main_tree.empty()) return find_tree(main_tree);
  if (trees.empty()) return nullptr;
  // BT.CPP: without main_tree_to_execute, a file with a single tree executes it; with several,
  // the first one defined in the top-level file.
  for (const auto& tree : trees) {
    if (tree.origin == file) return &tree;
  }
  return &trees.front();
}

}  // namespace pdbt::bt
