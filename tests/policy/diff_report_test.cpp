// The diff's verdicts at the edges (one-sided names, bounds, no situation) and its renderings:
// text wording, the JSON of the issue, SARIF 2.1.0, change kinds.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pdbt/logic/parser.hpp"
#include "pdbt/policy/diff.hpp"

using namespace pdbt;
using logic::ActionStatus;

namespace {

logic::PolicySet parse(const std::string& text, const std::string& file) {
  auto result = logic::parse_policy_text(text, file);
  std::string messages;
  for (const auto& d : result.diagnostics) messages += logic::format(d) + "\n";
  EXPECT_TRUE(result.ok()) << messages;
  return result.ok() ? *result.value : logic::PolicySet{};
}

const char* kOld = R"(ontology { Hazard > Fire; }
atoms { order }
actions { move, talk }
policy Go: order & !Hazard -> O move;
policy Stop: Fire -> F move;
)";

const char* kNew = R"(ontology { Hazard > Fire; }
atoms { order, quiet }
actions { move, beep }
policy Go: order -> O move;
policy Stop: Fire -> F move;
policy Beep: quiet -> O beep;
)";

}  // namespace

TEST(Diff, FindsTheRegionsOfAnEditWithMinimalWitnesses) {
  policy::DiffResult r = policy::diff(parse(kOld, "old.policy"), parse(kNew, "new.policy"));
  ASSERT_FALSE(r.internal_error);
  EXPECT_EQ(r.status, policy::DiffStatus::Different);
  EXPECT_TRUE(r.complete);
  // move: OLD needs !Hazard; NEW obliges on order alone, so with a Hazard that is no Fire NEW
  // newly obliges, and with a Fire NEW has a conflict. beep: NEW obliges when quiet.
  std::vector<std::string> got;
  for (const auto& d : r.differences) {
    std::string w;
    for (const auto& l : d.witness) w += (l.value ? " " : " !") + l.atom;
    got.push_back(d.action + ":" + w + " " + logic::to_string(d.old_status) + "->" +
                  logic::to_string(d.new_status));
  }
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<std::string>{"beep: quiet unregulated->obliged",
                                           "move: !Fire Hazard order unregulated->obliged",
                                           "move: Fire order forbidden->conflict"}));
  EXPECT_EQ(r.only_old.atoms, std::vector<std::string>{});
  EXPECT_EQ(r.only_new.atoms, std::vector<std::string>{"quiet"});
  EXPECT_EQ(r.only_old.actions, std::vector<std::string>{"talk"});
  EXPECT_EQ(r.only_new.actions, std::vector<std::string>{"beep"});
}

TEST(Diff, TextSaysBothStatusesInWords) {
  policy::DiffResult r = policy::diff(parse(kOld, "old.policy"), parse(kNew, "new.policy"));
  std::string text = policy::diff_text(r, "old.policy", "new.policy");
  EXPECT_NE(text.find("OLD old.policy, NEW new.policy: different (3 differences)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("move: when a Fire and order: OLD forbids move, NEW has a conflict on it "
                      "[lost-prohibition, new-conflict]"),
            std::string::npos)
      << text;
  EXPECT_NE(
      text.find("beep: when quiet: OLD leaves beep unregulated, NEW obliges it [new-obligation]"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("    NEW: Go (new.policy:4), Stop (new.policy:5)"), std::string::npos)
      << text;
  EXPECT_NE(text.find("only in OLD: actions talk"), std::string::npos) << text;
  EXPECT_NE(text.find("only in NEW: atoms quiet"), std::string::npos) << text;
}

TEST(Diff, JsonHasTheIssuesShape) {
  policy::DiffResult r = policy::diff(parse(kOld, "old.policy"), parse(kNew, "new.policy"));
  auto j = nlohmann::json::parse(policy::diff_json(r));
  EXPECT_EQ(j["status"], "different");
  ASSERT_EQ(j["differences"].size(), 3u);
  for (const auto& d : j["differences"]) {
    EXPECT_TRUE(d["action"].is_string());
    EXPECT_TRUE(d["witness"].is_object());
    EXPECT_TRUE(d["old"].is_string());
    EXPECT_TRUE(d["new"].is_string());
    EXPECT_TRUE(d["kinds"].is_array());
  }
  EXPECT_EQ(j["only_old"]["actions"], nlohmann::json::array({"talk"}));
  EXPECT_EQ(j["only_new"]["atoms"], nlohmann::json::array({"quiet"}));
  EXPECT_EQ(j["complete"], true);
  EXPECT_FALSE(j.contains("incomplete_reason"));
}

TEST(Diff, SarifHasOneLocatedResultPerDifference) {
  policy::DiffResult r = policy::diff(parse(kOld, "old.policy"), parse(kNew, "new.policy"));
  auto s = nlohmann::json::parse(policy::diff_sarif(r, "old.policy", "new.policy"));
  EXPECT_EQ(s["version"], "2.1.0");
  const auto& results = s["runs"][0]["results"];
  ASSERT_EQ(results.size(), 3u);
  for (const auto& result : results) {
    EXPECT_EQ(result["ruleId"], "policy-difference");
    const auto& location = result["locations"][0]["physicalLocation"];
    EXPECT_EQ(location["artifactLocation"]["uri"], "new.policy");
    EXPECT_GT(location["region"]["startLine"].get<int>(), 0);
  }
}

TEST(Diff, EquivalentSetsWrittenDifferentlyHaveNoDifference) {
  auto a = parse("atoms { p, q } actions { m } policy A: p & q -> O m;", "a");
  auto b = parse("atoms { p, q } actions { m } policy B: !(!q | !p) -> O m;", "b");
  policy::DiffResult r = policy::diff(a, b);
  EXPECT_EQ(r.status, policy::DiffStatus::Equivalent);
  EXPECT_TRUE(r.differences.empty());
  EXPECT_NE(policy::diff_text(r, "a", "b").find("a, NEW b: equivalent"), std::string::npos);
}

TEST(Diff, ConstraintsOfEitherSideRestrictTheSituations) {
  auto a = parse("atoms { p, q } actions { m } policy A: p -> O m;", "a");
  auto b = parse("atoms { p, q } actions { m } constraint p -> q; policy B: p & q -> O m;", "b");
  EXPECT_EQ(policy::diff(a, b).status, policy::DiffStatus::Equivalent);
  auto contradictory = parse("atoms { p } actions { m } constraint p; constraint !p;", "c");
  EXPECT_TRUE(policy::diff(a, contradictory).no_situation);
}

TEST(Diff, LevelsOfEachSideDecideItsOwnStatus) {
  auto flat =
      parse("atoms { f } actions { m } policy Go: true -> O m; policy Stop: f -> F m;", "a");
  auto leveled = parse(
      "atoms { f } actions { m } levels { low < high }\n"
      "policy Go at low: true -> O m; policy Stop at high: f -> F m;",
      "b");
  policy::DiffResult r = policy::diff(flat, leveled);
  ASSERT_EQ(r.differences.size(), 1u);
  EXPECT_EQ(r.differences[0].old_status, ActionStatus::Conflict);
  EXPECT_EQ(r.differences[0].new_status, ActionStatus::Forbidden);
  EXPECT_EQ(r.differences[0].witness,
            (std::vector<policy::DiffLiteral>{{"f", true, logic::AtomKind::Free}}));
}

// a and c are already in one component (through b), so adding "exclusive a, c" changes no
// policy's description: the difference lies where no edited policy fires.
TEST(Diff, AnExclusiveGroupAddedInsideAComponentIsADifference) {
  const std::string common =
      "atoms { s, t } actions { a, b, c } exclusive a, b; exclusive b, c;\n"
      "policy A: s -> O a; policy C: t -> O c;\n";
  policy::DiffResult r =
      policy::diff(parse(common, "old"), parse(common + "exclusive a, c;", "new"));
  ASSERT_FALSE(r.internal_error) << *r.internal_error;
  ASSERT_EQ(r.differences.size(), 2u);
  const std::vector<policy::DiffLiteral> both{{"s", true, logic::AtomKind::Free},
                                              {"t", true, logic::AtomKind::Free}};
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r.differences[i].action, i == 0 ? "a" : "c");
    EXPECT_EQ(r.differences[i].old_status, ActionStatus::Obliged);
    EXPECT_EQ(r.differences[i].new_status, ActionStatus::Conflict);
    EXPECT_EQ(r.differences[i].witness, both);
  }
}

TEST(Diff, TheBoundStopsTheEnumerationAndSaysSo) {
  policy::DiffOptions options;
  options.max_differences = 1;
  policy::DiffResult r = policy::diff(parse(kOld, "old"), parse(kNew, "new"), options);
  EXPECT_EQ(r.differences.size(), 1u);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.status, policy::DiffStatus::Different);
  EXPECT_EQ(r.incomplete_reason, "stopped after 1 differences");
  EXPECT_NE(policy::diff_json(r).find("\"incomplete_reason\""), std::string::npos);
}

TEST(Diff, ChangeKindsNameWhatWasGainedAndLost) {
  using policy::ChangeKind;
  EXPECT_EQ(policy::change_kinds(ActionStatus::Obliged, ActionStatus::Forbidden),
            (std::vector<ChangeKind>{ChangeKind::LostObligation, ChangeKind::NewProhibition}));
  EXPECT_EQ(policy::change_kinds(ActionStatus::Unregulated, ActionStatus::Conflict),
            (std::vector<ChangeKind>{ChangeKind::NewConflict}));
  EXPECT_EQ(policy::change_kinds(ActionStatus::Permitted, ActionStatus::Unregulated),
            (std::vector<ChangeKind>{ChangeKind::LostPermission}));
  for (auto k : {ChangeKind::NewObligation, ChangeKind::LostProhibition, ChangeKind::NewConflict}) {
    EXPECT_EQ(policy::parse_change_kind(policy::to_string(k)), k);
  }
  EXPECT_FALSE(policy::parse_change_kind("new-obligations"));
}

TEST(Diff, WitnessWords) {
  using L = policy::DiffLiteral;
  EXPECT_EQ(policy::describe_witness({}), "in every situation");
  EXPECT_EQ(policy::describe_witness({L{"Bomb", true, logic::AtomKind::Class},
                                      L{"LargeFire", false, logic::AtomKind::Class},
                                      L{"order", false, logic::AtomKind::Free}}),
            "when a Bomb, no LargeFire and not order");
}
