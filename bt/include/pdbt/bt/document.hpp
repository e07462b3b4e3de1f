#pragma once
// A behavior-tree file as written: BT.CPP's <root> with its <BehaviorTree> definitions and
// <TreeNodesModel>, before node kinds are resolved. The XML and JSON forms load into and write
// from this model, so XML -> JSON -> XML keeps every element, attribute and its order.
#include <string>
#include <utility>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::bt {

/// One XML element of a tree: `<Sequence name="x">...</Sequence>`.
struct Element {
  std::string tag;  // "Sequence", "Action" (with an ID attribute), "SubTree", "MoveTowardsLocation"
  std::vector<std::pair<std::string, std::string>> attributes;  // in file order
  std::vector<Element> children;
  logic::SourceLocation location;  // of the '<' of the start tag

  /// The attribute's value, or nullptr when absent.
  const std::string* attribute(const std::string& name) const;
};

enum class PortDirection { Input, Output, InOut };
const char* to_string(PortDirection direction);  // "input_port", "output_port", "inout_port"

struct PortModel {
  std::string name;
  PortDirection direction = PortDirection::Input;
  std::string type;           // the `type` attribute, empty when absent
  bool has_default = false;   // the `default` attribute is present
  std::string default_value;  // its value
  std::string description;    // the element's text
};

/// A <TreeNodesModel> entry: `<Action ID="MoveTowardsLocation"><input_port name="target"/>...`.
struct NodeModel {
  std::string category;  // "Action", "Condition", "Control", "Decorator", "SubTree"
  std::string id;
  std::vector<PortModel> ports;
  logic::SourceLocation location;
};

/// One <BehaviorTree ID="..."> and the single root element it holds.
struct TreeDefinition {
  std::string id;
  std::vector<std::pair<std::string, std::string>> attributes;  // other than ID
  Element root;
  std::string origin;  // the file that defined it (differs from Document::file for includes)
  logic::SourceLocation location;
};

struct Document {
  std::string file;                   // the file it was read from ("" for text)
  int format = 4;                     // BTCPP_format, 3 or 4
  bool format_declared = false;       // false: inferred from the content
  std::string main_tree;              // main_tree_to_execute, may be empty
  std::vector<std::string> includes;  // <include path="..."/> as written, in order
  std::vector<TreeDefinition> trees;  // including those of included files
  std::vector<NodeModel> models;      // TreeNodesModel entries, including included files'

  const TreeDefinition* find_tree(const std::string& id) const;
  const NodeModel* find_model(const std::string& id) const;
  /// The tree to execute, as BT.CPP 4.10 chooses it: main_tree_to_execute, else the only tree
  /// of the top-level file, else the only tree of its includes; nullptr when there are several.
  const TreeDefinition* main() const;
};

}  // namespace pdbt::bt
