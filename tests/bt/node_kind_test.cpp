// The node-kind catalogue against what is written and drawn about it: docs/bt-semantics.md has
// one row per kind in its "Node kinds" table, and lint and DOT handle a tree of every kind.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "pdbt/bt/dot.hpp"
#include "pdbt/bt/lint.hpp"
#include "pdbt/bt/node_kind.hpp"
#include "pdbt/bt/tree.hpp"

namespace pdbt::bt {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The first cell of every row of the table under the "## Node kinds" heading, counted.
std::map<std::string, int> kind_table_rows(const std::string& doc) {
  std::map<std::string, int> rows;
  auto start = doc.find("\n## Node kinds\n");
  if (start == std::string::npos) return rows;
  auto end = doc.find("\n## ", start + 1);
  std::istringstream section(doc.substr(start, end - start));
  std::string line;
  bool header = true;
  while (std::getline(section, line)) {
    if (line.rfind("|", 0) != 0) continue;
    if (line.rfind("|---", 0) == 0) {  // the rule under the column names: rows follow
      header = false;
      continue;
    }
    if (header) continue;  // the column names
    auto cell_end = line.find(" |", 2);
    ++rows[line.substr(2, cell_end - 2)];
  }
  return rows;
}

TEST(NodeKindCatalogue, BtSemanticsDocHasOneTableRowPerKind) {
  auto rows = kind_table_rows(read_file(PDBT_SOURCE_DIR "/docs/bt-semantics.md"));
  for (NodeKind kind : kAllNodeKinds) {
    const char* name = kind_info(kind).name;
    EXPECT_EQ(rows[name], 1) << name << " needs exactly one row in the Node kinds table";
    rows.erase(name);
  }
  for (const auto& [name, count] : rows) ADD_FAILURE() << "row for no kind: " << name;
}

TEST(NodeKindCatalogue, KindInfoDescribesEveryKindInOrder) {
  for (NodeKind kind : kAllNodeKinds) EXPECT_EQ(kind_info(kind).kind, kind);
}

// A tree whose root has `kind` and the fewest children it takes, all AlwaysSuccess, with the
// parameters of a plain instance (no script, one cycle, no delay).
Tree tree_of(NodeKind kind) {
  Tree tree;
  Node root;
  root.kind = kind;
  root.id = kind_info(kind).name;
  root.path = root.id;
  root.tree = "T";
  if (has_script_param(kind)) root.params[0] = -1;
  if (kind == NodeKind::Repeat || kind == NodeKind::RetryUntilSuccessful) root.params[0] = 1;
  if (kind == NodeKind::BlackboardCheck) root.params[2] = static_cast<int>(Status::Failure);
  if (is_queue_loop(kind)) {  // a one-element literal queue, if_empty SUCCESS
    tree.loops.push_back({{ScriptValue::integer(1)}, -1, -1});
    root.params = {0, static_cast<int>(Status::Success), 1};
  }
  if (kind == NodeKind::SetBlackboard) {
    tree.keys = {"x"};
    tree.key_init = {0};
  }
  const int children = std::max(kind_info(kind).min_children, 0);
  root.child_count = children;
  tree.nodes.push_back(root);
  for (int i = 0; i < children; ++i) {
    Node leaf;
    leaf.kind = NodeKind::AlwaysSuccess;
    leaf.id = "AlwaysSuccess";
    leaf.path = root.path + "/AlwaysSuccess[" + std::to_string(i) + "]";
    leaf.tree = "T";
    leaf.parent = 0;
    tree.child_ids.push_back(static_cast<int>(tree.nodes.size()));
    tree.nodes.push_back(leaf);
  }
  tree.status_words = static_cast<int>(tree.nodes.size());
  return tree;
}

const char* expected_shape(NodeKind kind) {
  if (kind == NodeKind::OpaqueControl) return "shape=box, style=\"dashed\"";
  if (kind == NodeKind::SubTree) return "shape=tab, style=\"dashed\"";  // no tree included
  switch (kind_info(kind).category) {
    case NodeCategory::Control:
      return "shape=box";
    case NodeCategory::Decorator:
      return "shape=hexagon";
    case NodeCategory::SubTree:
      return "shape=tab";
    case NodeCategory::Condition:
      return "shape=ellipse";
    case NodeCategory::Action:
      break;
  }
  return "shape=box, style=\"rounded\"";
}

TEST(NodeKindCatalogue, DotDrawsEveryKindWithItsCategoryShape) {
  for (NodeKind kind : kAllNodeKinds) {
    std::string dot = to_dot(tree_of(kind));
    std::string root = dot.substr(dot.find("  n0 ["));
    root = root.substr(0, root.find('\n'));
    EXPECT_NE(root.find(kind_info(kind).name), std::string::npos) << root;
    EXPECT_NE(root.find(std::string("\", ") + expected_shape(kind) + ", tooltip"),
              std::string::npos)
        << kind_info(kind).name << ": " << root;
  }
}

TEST(NodeKindCatalogue, LintFindsNothingInAPlainTreeOfEveryKind) {
  Document doc;
  for (NodeKind kind : kAllNodeKinds) {
    auto findings = lint_tree(doc, tree_of(kind), {});
    for (const auto& f : findings) {
      // A lone SetBlackboard writes an entry nobody reads: that finding is right.
      if (kind == NodeKind::SetBlackboard && f.rule == "unread-key") continue;
      ADD_FAILURE() << kind_info(kind).name << ": " << f.rule << ": " << f.diagnostic.message;
    }
  }
}

}  // namespace
}  // namespace pdbt::bt
