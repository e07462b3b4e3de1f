#pragma once
// Test harness: a tree from inline XML whose leaves return what the test sets, by name.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/bt/xml.hpp"

namespace pdbt::bt::test {

inline Tree tree_from(const std::string& xml, BuildOptions options = {}) {
  auto doc = load_xml_text(xml, "test.xml");
  if (!doc.ok()) {
    for (auto& d : doc.diagnostics) ADD_FAILURE() << logic::format(d);
    return {};
  }
  auto tree = build_tree(*doc.value, options);
  for (auto& d : tree.diagnostics) {
    if (d.severity == logic::Severity::Error) ADD_FAILURE() << logic::format(d);
  }
  return tree.ok() ? *tree.value : Tree{};
}

/// One tick of `tree` from its initial state, with no facts and no oracle.
inline TickResult tick_once(const Tree& tree) {
  Executor executor(tree, 0);
  TreeState state = initial_state(tree);
  TickInput in;
  TickResult result;
  executor.tick(state, in, result);
  return result;
}

/// Leaves answer from a table keyed by their name attribute (default SUCCESS); gates are open
/// unless closed.
class TableOracle : public Oracle {
 public:
  std::map<std::string, Status> outcome;
  std::map<std::string, bool> gate;
  const Tree* tree = nullptr;

  Status leaf_outcome(int node, StatusMask) override {
    auto it = outcome.find(tree->nodes[static_cast<std::size_t>(node)].name);
    return it == outcome.end() ? Status::Success : it->second;
  }
  bool gate_open(int node) override {
    auto it = gate.find(tree->nodes[static_cast<std::size_t>(node)].name);
    return it == gate.end() || it->second;
  }
};

struct Harness {
  explicit Harness(const std::string& body, int format = 4, BuildOptions options = {})
      : tree(tree_from("<root BTCPP_format=\"" + std::to_string(format) +
                           "\"><BehaviorTree ID=\"T\">" + body + "</BehaviorTree></root>",
                       options)),
        executor(tree, 3),
        state(initial_state(tree)) {
    oracle.tree = &tree;
  }

  Status tick() {
    TickInput in{facts.empty() ? nullptr : &facts, statuses.empty() ? nullptr : &statuses, &oracle};
    executor.tick(state, in, result);
    EXPECT_TRUE(result.ok()) << result.error;
    return result.root;
  }
  Harness& set(const std::string& name, Status s) {
    oracle.outcome[name] = s;
    return *this;
  }
  int id(const std::string& name) const {
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
      if (tree.nodes[i].name == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no node named " << name;
    return 0;
  }
  /// How many times the node returned in the last tick.
  int ticks(const std::string& name) const {
    int n = 0, node = id(name);
    for (const auto& e : result.events) n += e.node == node;
    return n;
  }
  Status returned(const std::string& name) const {
    return result.returned[static_cast<std::size_t>(id(name))];
  }
  Status stored(const std::string& name) const { return stored_status(state, id(name)); }
  bool halted(const std::string& name) const {
    int node = id(name);
    for (int h : result.halted) {
      if (h == node) return true;
    }
    return false;
  }

  Tree tree;
  Executor executor;
  TreeState state;
  TableOracle oracle;
  TickResult result;
  logic::Valuation facts;
  std::vector<logic::ActionStatus> statuses;
};

constexpr Status S = Status::Success;
constexpr Status F = Status::Failure;
constexpr Status R = Status::Running;

}  // namespace pdbt::bt::test
