// The renderings of a check: the JSON report's fields, SARIF 2.1.0 shape, conflicts in words.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pdbt/logic/parser.hpp"
#include "pdbt/policy/report.hpp"

using namespace pdbt;
using nlohmann::json;

namespace {
logic::PolicySet parse(const std::string& text) {
  auto r = logic::parse_policy_text(text, "t.policy");
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : logic::format(r.diagnostics[0]));
  return r.ok() ? *r.value : logic::PolicySet{};
}

const char* kSet =
    "ontology { Object > Boobytrap; }\n"
    "atoms { operatorSaysMove, doorClosed }\n"
    "actions { move }\n"
    "levels { operator < safety }\n"
    "policy Go: operatorSaysMove -> O move;\n"
    "policy Stay: !operatorSaysMove -> F move;\n"
    "policy Trap at safety: Boobytrap -> F move;\n"
    "policy Hold: doorClosed -> F move;\n"
    "policy Wait: operatorSaysMove & Boobytrap -> P move;\n";
}  // namespace

TEST(Report, JsonHasTheFieldsOfTheIssue) {
  auto set = parse(kSet);
  auto result = policy::check(set);
  json j = json::parse(policy::to_json(set, result));
  EXPECT_EQ(j["status"], "conflicting");
  ASSERT_TRUE(j["conflicts"].is_array());
  bool saw_unresolved = false, saw_override = false;
  for (const auto& c : j["conflicts"]) {
    EXPECT_TRUE(c.contains("actions") && c.contains("policies") && c.contains("kind") &&
                c.contains("witness") && c.contains("core") && c.contains("winner"));
    if (c["resolution"] == "unresolved") {
      saw_unresolved = true;
      EXPECT_TRUE(c["winner"].is_null());
    } else {
      saw_override = true;
      EXPECT_EQ(c["resolution"], "overridden");
      EXPECT_EQ(c["winner"], "Trap");
    }
    for (const auto& item : c["core"]) EXPECT_GT(item["line"].get<int>(), 0);
  }
  EXPECT_TRUE(saw_unresolved);
  EXPECT_TRUE(saw_override);
  bool go_hold = false;
  for (const auto& c : j["conflicts"]) {
    if (c["policies"] == json{"Go", "Hold"}) {
      go_hold = true;
      EXPECT_EQ(c["kind"], "obligation-prohibition");
      EXPECT_EQ(c["actions"], json{"move"});
      EXPECT_EQ(c["witness"],
                (json{{"Boobytrap", false}, {"operatorSaysMove", true}, {"doorClosed", true}}));
    }
  }
  EXPECT_TRUE(go_hold);
}

TEST(Report, SarifIsVersion210WithAnErrorPerUnresolvedConflict) {
  auto set = parse(kSet);
  auto result = policy::check(set);
  json j = json::parse(policy::to_sarif(set, result));
  EXPECT_EQ(j["version"], "2.1.0");
  ASSERT_EQ(j["runs"].size(), 1u);
  std::size_t errors = 0;
  for (const auto& r : j["runs"][0]["results"]) {
    if (r["level"] == "error") ++errors;
    const auto& region = r["locations"][0]["physicalLocation"]["region"];
    EXPECT_GE(region["startLine"].get<int>(), 5);
  }
  EXPECT_EQ(errors, result.unresolved_count());
}

TEST(Report, TextExplainsTheConflictInWords) {
  auto set = parse(kSet);
  auto result = policy::check(set);
  std::string text = policy::to_text(set, result);
  EXPECT_NE(
      text.find("t.policy:5:8: error: unresolved conflict on move: when no Boobytrap is present, "
                "operatorSaysMove is true and doorClosed is true, Go (line 5, level operator) "
                "obliges move and Hold (line 8, level operator) forbids it."),
      std::string::npos)
      << text;
  EXPECT_NE(
      text.find(
          "Trap (line 7, level safety) forbids move and overrides Go (line 5, level operator), "
          "which obliges it."),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("t.policy: conflicting ("), std::string::npos) << text;
}
