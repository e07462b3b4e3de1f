// The concrete evaluator: firing, clashes, defeat by higher levels, effective statuses.
#include <gtest/gtest.h>

#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/parser.hpp"

using namespace pdbt::logic;

namespace {
PolicySet parse_ok(const std::string& text) {
  auto result = parse_policy_text(text, "e.policy");
  EXPECT_TRUE(result.ok()) << (result.diagnostics.empty() ? "" : format(result.diagnostics[0]));
  return result.ok() ? *result.value : PolicySet{};
}

Valuation valuation(const PolicySet& set, std::initializer_list<const char*> true_atoms) {
  Valuation v(set.atoms.size(), false);
  for (const char* name : true_atoms) v[static_cast<std::size_t>(*set.find_atom(name))] = true;
  return v;
}

ActionStatus status(const PolicySet& set, const Evaluation& e, const char* action) {
  return e.status[static_cast<std::size_t>(*set.find_action(action))];
}

const char* kLevels =
    "atoms { a, b } actions { move, talk, dig } levels { low < high } exclusive talk, dig; ";
}  // namespace

TEST(Evaluator, PolicyFiresWhenItsConditionHolds) {
  PolicySet set = parse_ok(std::string(kLevels) + "policy A: a & !b -> O move;");
  Evaluator ev(set);
  EXPECT_TRUE(ev.evaluate(valuation(set, {"a"})).fired[0]);
  EXPECT_FALSE(ev.evaluate(valuation(set, {"a", "b"})).fired[0]);
}

TEST(Evaluator, StatusesFromSingleLiterals) {
  PolicySet set = parse_ok(std::string(kLevels) + "policy A: a -> O move & F talk & P dig;");
  Evaluator ev(set);
  Evaluation e = ev.evaluate(valuation(set, {"a"}));
  EXPECT_EQ(status(set, e, "move"), ActionStatus::Obliged);
  EXPECT_EQ(status(set, e, "talk"), ActionStatus::Forbidden);
  EXPECT_EQ(status(set, e, "dig"), ActionStatus::Permitted);
  e = ev.evaluate(valuation(set, {}));
  EXPECT_EQ(status(set, e, "move"), ActionStatus::Unregulated);
}

TEST(Evaluator, PermissionOfTheNegationAloneLeavesActionUnregulated) {
  PolicySet set = parse_ok(std::string(kLevels) + "policy A: a -> P !move;");
  EXPECT_EQ(status(set, Evaluator(set).evaluate(valuation(set, {"a"})), "move"),
            ActionStatus::Unregulated);
}

TEST(Evaluator, ObligationAndPermissionTogetherAreObliged) {
  PolicySet set = parse_ok(std::string(kLevels) + "policy A: a -> O move & P move;");
  EXPECT_EQ(status(set, Evaluator(set).evaluate(valuation(set, {"a"})), "move"),
            ActionStatus::Obliged);
}

TEST(Evaluator, SameLevelClashIsAnUnresolvedConflict) {
  PolicySet set = parse_ok(std::string(kLevels) + "policy A: a -> O move; policy B: b -> F move;");
  Evaluation e = Evaluator(set).evaluate(valuation(set, {"a", "b"}));
  EXPECT_EQ(status(set, e, "move"), ActionStatus::Conflict);
  ASSERT_EQ(e.unresolved.size(), 1u);
  EXPECT_EQ(e.unresolved[0], (std::pair<int, int>{0, 1}));
}

TEST(Evaluator, HigherLevelDefeatsClashingLowerLiteral) {
  PolicySet set = parse_ok(std::string(kLevels) +
                           "policy Op: a -> O move & O talk; policy Safe at high: b -> F move;");
  Evaluation e = Evaluator(set).evaluate(valuation(set, {"a", "b"}));
  EXPECT_TRUE(e.defeated[0][0]);   // O move defeated
  EXPECT_FALSE(e.defeated[0][1]);  // O talk untouched
  EXPECT_FALSE(e.defeated[1][0]);
  EXPECT_EQ(status(set, e, "move"), ActionStatus::Forbidden);
  EXPECT_EQ(status(set, e, "talk"), ActionStatus::Obliged);
  EXPECT_TRUE(e.unresolved.empty());
}

TEST(Evaluator, PermissionProhibitionClashes) {
  PolicySet set = parse_ok(std::string(kLevels) + "policy A: a -> P move; policy B: a -> F move;");
  Evaluation e = Evaluator(set).evaluate(valuation(set, {"a"}));
  EXPECT_EQ(status(set, e, "move"), ActionStatus::Conflict);
  EXPECT_EQ(e.unresolved.size(), 1u);
}

TEST(Evaluator, PermissionOfNegationClashesWithObligation) {
  PolicySet set = parse_ok(std::string(kLevels) + "policy A: a -> P !move; policy B: a -> O move;");
  EXPECT_EQ(Evaluator(set).evaluate(valuation(set, {"a"})).unresolved.size(), 1u);
}

TEST(Evaluator, TwoPermissionsNeverClash) {
  PolicySet set = parse_ok(std::string(kLevels) + "policy A: a -> P !move; policy B: a -> P move;");
  Evaluation e = Evaluator(set).evaluate(valuation(set, {"a"}));
  EXPECT_TRUE(e.unresolved.empty());
  EXPECT_EQ(status(set, e, "move"), ActionStatus::Permitted);
}

TEST(Evaluator, ExclusiveObligationsClash) {
  PolicySet set = parse_ok(std::string(kLevels) + "policy A: a -> O talk; policy B: a -> O dig;");
  Evaluation e = Evaluator(set).evaluate(valuation(set, {"a"}));
  EXPECT_EQ(status(set, e, "talk"), ActionStatus::Conflict);
  EXPECT_EQ(status(set, e, "dig"), ActionStatus::Conflict);
  EXPECT_EQ(e.unresolved.size(), 1u);
}

TEST(Evaluator, SelfClashingHeadIsAConflictWithItself) {
  PolicySet set = parse_ok(std::string(kLevels) + "policy A: a -> O move & F move;");
  Evaluation e = Evaluator(set).evaluate(valuation(set, {"a"}));
  ASSERT_EQ(e.unresolved.size(), 1u);
  EXPECT_EQ(e.unresolved[0], (std::pair<int, int>{0, 0}));
}

TEST(Evaluator, DefeatNeedsAStrictlyHigherLevelNotJustAnyLevel) {
  PolicySet set = parse_ok(std::string(kLevels) +
                           "policy A at high: a -> O move; policy B at high: a -> F move;"
                           "policy C: a -> O move;");
  Evaluation e = Evaluator(set).evaluate(valuation(set, {"a"}));
  EXPECT_TRUE(e.defeated[2][0]);       // C's O move is defeated by B's F move at high
  EXPECT_FALSE(e.defeated[0][0]);      // A and B are at the same level: neither defeats
  EXPECT_EQ(e.unresolved.size(), 1u);  // only (A, B)
  EXPECT_EQ(e.unresolved[0], (std::pair<int, int>{0, 1}));
}

TEST(Evaluator, HouseSearchBoobytrapForbidsMoveAndSearchAndObligesCommunication) {
  auto result =
      parse_policy_file(std::string(PDBT_SOURCE_DIR) + "/specs/house_search/policies.policy");
  ASSERT_TRUE(result.ok());
  const PolicySet& set = *result.value;
  Evaluation e = Evaluator(set).evaluate(valuation(
      set, {"Boobytrap", "DangerousObject", "Object", "operatorSaysMove", "operatorSaysSearch"}));
  EXPECT_EQ(status(set, e, "move"), ActionStatus::Forbidden);
  EXPECT_EQ(status(set, e, "search"), ActionStatus::Forbidden);
  EXPECT_EQ(status(set, e, "communicate"), ActionStatus::Obliged);
  EXPECT_TRUE(e.unresolved.empty());
}

// n/2 obligations and n/2 prohibitions of one action, all firing, give (n/2)^2 unresolved
// pairs, each listed once. Listing them scanned the list for every pair (cubic): 1,500 such
// policies, as the diff's re-check meets them, took minutes.
TEST(Evaluator, ManyPairwiseClashingPoliciesAreEachListedOnceAndQuickly) {
  const int n = 1500;
  std::string text = "atoms { a } actions { move }\n";
  for (int p = 0; p < n; ++p)
    text += "policy P" + std::to_string(p) + ": a -> " + (p % 2 ? "F" : "O") + " move;\n";
  PolicySet set = parse_ok(text);
  Evaluation e = Evaluator(set).evaluate(valuation(set, {"a"}));
  EXPECT_EQ(e.unresolved.size(), static_cast<std::size_t>(n / 2) * (n / 2));
  EXPECT_EQ(e.unresolved.front(), (std::pair<int, int>{0, 1}));
}
