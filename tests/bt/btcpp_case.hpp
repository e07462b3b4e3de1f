#pragma once
// One BehaviorTree.CPP 4.10 conformance case (format `btcpp-conformance-case/1`, described in
// shared/conformance/btcpp-4.10/README.md): a tree, a script of leaf outcomes per tick, and
// what BT.CPP itself returned on every tick. Header-only: tests/bt builds only *_test.cpp.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pdbt/bt/status.hpp"

namespace pdbt::bt::test {

/// What BT.CPP did on one tick.
struct RecordedTick {
  std::optional<Status> root;                   // nullopt when the tick threw
  std::vector<std::pair<int, Status>> returns;  // [pre-order index, status], in order
  std::vector<int> halted;                      // scripted actions halted while RUNNING
  std::string error;                            // the exception message, empty if none
};

struct BtcppCase {
  std::string name;  // "GROUP/TREE.sK"
  std::string group;
  bool tick_once = false;   // Tree::tickOnce() instead of tickExactlyOnce()
  bool load_error = false;  // BT.CPP refuses to load the tree
  std::string tree_xml;
  std::string main_tree;
  std::vector<std::string> node_ids;  // registration ID per pre-order index
  std::vector<int> scripted;          // pre-order indices of the scripted leaves
  std::vector<int> scripted_actions;  // those of them that are actions
  std::vector<std::string> script;    // one row per tick, one character per pre-order index
  std::vector<RecordedTick> expected;
};

/// The case's tree name: "GROUP/TREE" of "GROUP/TREE.sK".
inline std::string tree_of(const std::string& case_name) {
  const auto dot = case_name.rfind(".s");
  return dot == std::string::npos ? case_name : case_name.substr(0, dot);
}

namespace detail {

inline Status recorded_status(const nlohmann::json& text) {
  // parse_status knows all five spellings the recorder writes.
  return parse_status(text.get<std::string>()).value_or(Status::Idle);
}

inline RecordedTick recorded_tick(const nlohmann::json& j) {
  RecordedTick t;
  if (!j.at("root").is_null()) t.root = recorded_status(j.at("root"));
  for (const auto& r : j.at("returns"))
    t.returns.emplace_back(r.at(0).get<int>(), recorded_status(r.at(1)));
  for (const auto& h : j.at("halted")) t.halted.push_back(h.get<int>());
  if (!j.at("error").is_null()) t.error = j.at("error").get<std::string>();
  return t;
}

}  // namespace detail

/// Parses one case file; throws nlohmann::json's exceptions on a malformed file.
inline BtcppCase load_btcpp_case(const std::filesystem::path& file) {
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  BtcppCase c;
  c.name = j.at("name").get<std::string>();
  c.group = j.at("group").get<std::string>();
  c.tree_xml = j.at("tree_xml").get<std::string>();
  c.load_error = j.contains("btcpp_load_error");
  if (c.load_error) return c;
  c.tick_once = j.at("tick_mode").get<std::string>() == "tickOnce";
  c.main_tree = j.at("main_tree").get<std::string>();
  for (const auto& n : j.at("nodes")) c.node_ids.push_back(n.at(0).get<std::string>());
  for (const auto& leaf : j.at("leaves")) {
    const int index = leaf.at("preorder").get<int>();
    c.scripted.push_back(index);
    if (leaf.at("kind").get<std::string>() == "action") c.scripted_actions.push_back(index);
  }
  c.script = j.at("script").get<std::vector<std::string>>();
  for (const auto& t : j.at("expected")) c.expected.push_back(detail::recorded_tick(t));
  return c;
}

/// Every case of one group folder, sorted by file name.
inline std::vector<BtcppCase> load_btcpp_group(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<BtcppCase> cases;
  for (const auto& f : files) cases.push_back(load_btcpp_case(f));
  return cases;
}

}  // namespace pdbt::bt::test
