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
  // BT.CPP 4.10's createTreeFromFile: without main_tree_to_execute, the only <BehaviorTree> of
  // the top-level file, else the only tree the load added (from its includes); with several it
  // throws "[main_tree_to_execute] was not specified correctly".
  const TreeDefinition* only = nullptr;
  int in_file = 0;
  for (const auto& tree : trees) {
    if (tree.origin == file) {
      only = &tree;
      ++in_file;
    }
  }
  if (in_file == 1) return only;
  if (in_file == 0 && trees.size() == 1) return &trees.front();
  return nullptr;
}

}  // namespace pdbt::bt
