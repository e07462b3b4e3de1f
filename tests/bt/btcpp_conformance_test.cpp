// pdbt's executor against the ticks BehaviorTree.CPP 4.10.0 itself recorded
// (shared/conformance/btcpp-4.10, see its README.md). Every case either agrees on every tick or
// is listed below with the reason it cannot yet: a listed case that starts agreeing fails the
// test as much as an unlisted case that differs.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include "btcpp_replay.hpp"

namespace pdbt::bt::test {
namespace {

const std::filesystem::path kCases = PDBT_SOURCE_DIR "/../shared/conformance/btcpp-4.10";

// Why a case cannot agree yet, keyed by case ("group/tree.sK"), tree ("group/tree": all its
// scripts) or kind ("group/Kind" for the trees "group/Kind__*"). (a) pdbt rejects the tree or
// lacks a built-in, (b) pdbt's semantics differ. Every case a key covers must differ.
const std::map<std::string, std::string>& expected_failures() {
  static const std::map<std::string, std::string> list = {};
  return list;
}

// "group/Kind" of "group/Kind__tree.sK"; the tree name when it has no "__".
std::string kind_of(const std::string& case_name) {
  const std::string tree = tree_of(case_name);
  const auto sep = tree.find("__");
  return sep == std::string::npos ? tree : tree.substr(0, sep);
}

const std::string* listed_reason(const std::string& case_name) {
  const auto& list = expected_failures();
  for (const std::string& key : {case_name, tree_of(case_name), kind_of(case_name)}) {
    if (auto it = list.find(key); it != list.end()) return &it->second;
  }
  return nullptr;
}

// A load_error case agrees when pdbt refuses the tree too.
bool agrees(const BtcppCase& c, const CaseReport& r) {
  return c.load_error ? !r.loaded : r.agrees();
}

std::string outcome_text(const BtcppCase& c, const CaseReport& r) {
  if (c.load_error) return r.loaded ? "pdbt loads a tree BT.CPP refuses" : "refused by both";
  if (!r.loaded) return "does not load: " + r.load_message;
  if (r.first_difference == 0) return "agrees";
  return "tick " + std::to_string(r.first_difference) + ": " + r.difference;
}

void check_group(const std::string& group) {
  if (!std::filesystem::is_directory(kCases / group))
    GTEST_SKIP() << "no conformance cases at " << (kCases / group).string();
  const std::vector<BtcppCase> cases = load_btcpp_group(kCases / group);
  int loaded = 0, agreeing = 0;
  std::string summary;
  for (const BtcppCase& c : cases) {
    const CaseReport r = replay_btcpp_case(c);
    loaded += r.loaded;
    const bool ok = agrees(c, r);
    agreeing += ok;
    const std::string* reason = listed_reason(c.name);
    if (!ok) summary += "  " + c.name + ": " + outcome_text(c, r) + "\n";
    if (ok && reason)
      ADD_FAILURE() << c.name << " now agrees with BT.CPP: remove it from the expected failures ("
                    << *reason << ")";
    if (!ok && !reason) ADD_FAILURE() << c.name << " differs from BT.CPP: " << outcome_text(c, r);
  }
  std::cout << group << ": " << cases.size() << " cases, " << loaded << " loaded, " << agreeing
            << " agree on every tick\n"
            << summary;
}

TEST(BtcppConformance, HandTreesAgreeWithBtcpp) {
  check_group("hand");
}
TEST(BtcppConformance, EdgeSettingsAgreeWithBtcpp) {
  check_group("edge");
}
TEST(BtcppConformance, ScriptLanguageAgreesWithBtcpp) {
  check_group("scripts");
}
TEST(BtcppConformance, RandomDepth4TreesAgreeWithBtcpp) {
  check_group("random_d4");
}
TEST(BtcppConformance, BuiltinsAgreeWithBtcpp) {
  check_group("builtins");
}
TEST(BtcppConformance, TickOnceAgreesWithBtcpp) {
  check_group("tickonce");
}

}  // namespace
}  // namespace pdbt::bt::test
