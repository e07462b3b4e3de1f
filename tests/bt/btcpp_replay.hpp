#pragma once
// Replays a BT.CPP 4.10 conformance case (btcpp_case.hpp) on pdbt's executor and reports the
// first tick on which pdbt and BT.CPP differ. The leaf at pre-order index i returns
// script[t][i] on tick t; pdbt numbers nodes in pre-order with a SubTree as a node whose only
// child is the root of the tree it includes, as BT.CPP does, so the indices are the node ids.
// Header-only: tests/bt builds only *_test.cpp.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "btcpp_case.hpp"
#include "pdbt/bt/executor.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/bt/xml.hpp"

namespace pdbt::bt::test {

/// What pdbt did on one tick, in the terms of RecordedTick.
struct ObservedTick {
  Status root = Status::Idle;
  std::vector<TickEvent> returns;
  std::vector<int> halted;  // scripted actions only, as BT.CPP's recorder logs them
  std::string error;        // non-empty: BT.CPP would have thrown
};

struct CaseReport {
  bool loaded = false;
  std::string load_message;  // pdbt's first error when it does not load the tree
  int first_difference = 0;  // 1-based tick, 0 when every tick agrees
  std::string difference;    // what differs on that tick
  bool agrees() const { return loaded && first_difference == 0; }
};

/// The scripted leaves answer from the case's script row of the current tick.
class ScriptOracle : public Oracle {
 public:
  ScriptOracle(const BtcppCase& c, const Tree& tree) : case_(&c), tree_(&tree) {}
  void set_tick(int t) { row_ = &case_->script[static_cast<std::size_t>(t)]; }
  /// Non-empty when pdbt asked about a node the script has no outcome for.
  const std::string& problem() const { return problem_; }

  Status leaf_outcome(int node, StatusMask allowed) override {
    const char ch =
        static_cast<std::size_t>(node) < row_->size() ? (*row_)[std::size_t(node)] : '-';
    const Status s = ch == 'R' ? Status::Running : ch == 'S' ? Status::Success : Status::Failure;
    if ((ch != 'R' && ch != 'S' && ch != 'F') || !contains(allowed, s)) {
      if (problem_.empty()) problem_ = unscripted_question(node, ch);
      return contains(allowed, Status::Success) ? Status::Success : Status::Failure;
    }
    return s;
  }
  bool gate_open(int) override { return true; }  // no Nav2 gate in BT.CPP's own cases

 private:
  std::string unscripted_question(int node, char ch) const {
    const Node& n = tree_->nodes[static_cast<std::size_t>(node)];
    // A BT.CPP built-in leaf pdbt does not know loads as an undeclared opaque action.
    if (!n.declared && ch == '-')
      return "pdbt does not know the built-in leaf '" + n.id + "' (loaded as an opaque action)";
    return "pdbt asks node " + std::to_string(node) + " for an outcome the script gives as '" +
           std::string(1, ch) + "'";
  }

  const BtcppCase* case_;
  const Tree* tree_;
  const std::string* row_ = nullptr;
  std::string problem_;
};

namespace detail {

inline std::string status_letter(Status s) {
  switch (s) {
    case Status::Running:
      return "R";
    case Status::Success:
      return "S";
    case Status::Failure:
      return "F";
    case Status::Skipped:
      return "K";
    default:
      return "I";
  }
}

template <typename Returns, typename Node, typename Stat>
std::string returns_text(const Returns& returns, Node node, Stat stat) {
  std::string text = "[";
  for (const auto& r : returns) {
    if (text.size() > 1) text += ' ';
    text += std::to_string(node(r)) + status_letter(stat(r));
  }
  return text + "]";
}

inline std::string ints_text(const std::vector<int>& v) {
  std::string text = "[";
  for (int i : v) text += (text.size() > 1 ? " " : "") + std::to_string(i);
  return text + "]";
}

/// pdbt's node list against BT.CPP's pre-order registration IDs; empty when they match.
inline std::string numbering_difference(const Tree& tree, const BtcppCase& c) {
  if (tree.nodes.size() != c.node_ids.size())
    return "pdbt has " + std::to_string(tree.nodes.size()) + " nodes, BT.CPP " +
           std::to_string(c.node_ids.size());
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const Node& n = tree.nodes[i];
    const bool same =
        n.kind == NodeKind::SubTree ? c.node_ids[i] == "SubTree" : n.id == c.node_ids[i];
    if (!same)
      return "node " + std::to_string(i) + " is " + n.id + " in pdbt, " + c.node_ids[i] +
             " in BT.CPP";
  }
  return {};
}

}  // namespace detail

/// Loads the case's tree with pdbt's BT.CPP XML loader; nullopt and the first error otherwise.
inline std::optional<Tree> load_case_tree(const BtcppCase& c, std::string& message) {
  auto doc = load_xml_text(c.tree_xml, c.name + ".xml");
  std::optional<Tree> tree;
  if (doc.ok()) {
    auto built = build_tree(*doc.value);
    if (built.ok()) tree = std::move(*built.value);
    doc.diagnostics.insert(doc.diagnostics.end(), built.diagnostics.begin(),
                           built.diagnostics.end());
  }
  for (const auto& d : doc.diagnostics) {
    if (d.severity == logic::Severity::Error && message.empty()) message = logic::format(d);
  }
  return tree;
}

/// Ticks a loaded case tick by tick, as the recorder's driver does.
class CaseRunner {
 public:
  CaseRunner(const BtcppCase& c, const Tree& tree)
      : case_(c), executor_(tree), state_(initial_state(tree)), oracle_(c, tree) {}

  /// Tick t (0-based): one tick of the executor in the tree's tick mode (tickExactlyOnce() or
  /// tickOnce(), whose inner ticks the executor runs).
  ObservedTick tick(int t) {
    oracle_.set_tick(t);
    ObservedTick seen;
    TickInput in{nullptr, nullptr, &oracle_};
    executor_.tick(state_, in, result_);
    seen.returns = result_.events;
    for (int h : result_.halted) {
      if (std::count(case_.scripted_actions.begin(), case_.scripted_actions.end(), h))
        seen.halted.push_back(h);
    }
    seen.root = result_.root;
    seen.error = result_.error;
    if (seen.error.empty() && seen.root == Status::Idle) seen.error = "root returned IDLE";
    // Tree::tickRoot resets the root's status once it completed; the next tick starts it anew.
    if (is_completed(seen.root)) state_.words[0] = static_cast<std::int32_t>(Status::Idle);
    return seen;
  }
  const ScriptOracle& oracle() const { return oracle_; }

 private:
  const BtcppCase& case_;
  Executor executor_;
  TreeState state_;
  ScriptOracle oracle_;
  TickResult result_;
};

namespace detail {

inline std::string returns_difference(const ObservedTick& seen,
                                      const std::vector<std::pair<int, Status>>& want) {
  auto node_of = [](const auto& r) { return static_cast<int>(r.first); };
  auto stat_of = [](const auto& r) { return r.second; };
  return "returns pdbt " +
         returns_text(
             seen.returns, [](const TickEvent& e) { return e.node; },
             [](const TickEvent& e) { return e.status; }) +
         " BT.CPP " + returns_text(want, node_of, stat_of);
}

inline bool same_return(const TickEvent& a, const std::pair<int, Status>& b) {
  return a.node == b.first && a.status == b.second;
}

/// A tick that threw in both: BT.CPP's returns before the throw (less the IDLE returns of the
/// nodes the exception unwound) must begin pdbt's returns, which go on to the tick's end.
inline std::string throw_difference(const ObservedTick& seen, const RecordedTick& want) {
  if (want.error.empty()) return "pdbt fails (" + seen.error + "), BT.CPP does not throw";
  if (seen.error.empty()) return "BT.CPP throws (" + want.error.substr(0, 90) + "), pdbt does not";
  std::vector<std::pair<int, Status>> before;
  for (const auto& r : want.returns) {
    if (r.second != Status::Idle) before.push_back(r);
  }
  const bool prefix =
      before.size() <= seen.returns.size() &&
      std::equal(before.begin(), before.end(), seen.returns.begin(),
                 [](const auto& b, const TickEvent& a) { return same_return(a, b); });
  return prefix ? std::string() : "both throw, " + returns_difference(seen, before);
}

}  // namespace detail

/// What differs between pdbt's and BT.CPP's tick; empty when they agree.
inline std::string tick_difference(const ObservedTick& seen, const RecordedTick& want) {
  if (!want.error.empty() || !seen.error.empty()) return detail::throw_difference(seen, want);
  if (!std::equal(seen.returns.begin(), seen.returns.end(), want.returns.begin(),
                  want.returns.end(), detail::same_return))
    return detail::returns_difference(seen, want.returns);
  if (want.root && seen.root != *want.root)
    return std::string("root pdbt ") + to_string(seen.root) + " BT.CPP " + to_string(*want.root);
  if (seen.halted != want.halted)
    return "halted pdbt " + detail::ints_text(seen.halted) + " BT.CPP " +
           detail::ints_text(want.halted);
  return {};
}

/// Loads and replays one case; stops at the first tick that differs.
inline CaseReport replay_btcpp_case(const BtcppCase& c) {
  CaseReport report;
  std::optional<Tree> tree = load_case_tree(c, report.load_message);
  report.loaded = tree.has_value();
  if (!tree || c.load_error) return report;
  if (std::string diff = detail::numbering_difference(*tree, c); !diff.empty()) {
    report.first_difference = 1;
    report.difference = "numbering: " + diff;
    return report;
  }
  // The executor's own tick modes: the cases record tickExactlyOnce() unless they say tickOnce().
  set_tick_mode(*tree, c.tick_once ? TickMode::Once : TickMode::ExactlyOnce);
  CaseRunner runner(c, *tree);
  for (std::size_t t = 0; t < c.expected.size(); ++t) {
    const ObservedTick seen = runner.tick(static_cast<int>(t));
    // An outcome the script does not give is the cause of whatever differs after it.
    std::string diff = runner.oracle().problem();
    if (diff.empty()) diff = tick_difference(seen, c.expected[t]);
    if (!diff.empty()) {
      report.first_difference = static_cast<int>(t) + 1;
      report.difference = std::move(diff);
      return report;
    }
  }
  return report;
}

}  // namespace pdbt::bt::test
