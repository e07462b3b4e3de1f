// The checker on small hand-written sets: conflicts, overrides, witnesses, cores, findings,
// timeouts, and the bundled specs.
#include <gtest/gtest.h>

#include "pdbt/logic/parser.hpp"
#include "pdbt/policy/checker.hpp"

using namespace pdbt;
using policy::CheckResult;
using policy::Finding;

namespace {
logic::PolicySet parse(const std::string& text) {
  auto r = logic::parse_policy_text(text, "t.policy");
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : logic::format(r.diagnostics[0]));
  return r.ok() ? *r.value : logic::PolicySet{};
}

logic::PolicySet parse_file(const std::string& path) {
  auto r = logic::parse_policy_file(std::string(PDBT_SOURCE_DIR) + "/" + path);
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : logic::format(r.diagnostics[0]));
  return r.ok() ? *r.value : logic::PolicySet{};
}

// The witness as "name=value" words, for readable expectations.
std::vector<std::string> witness(const logic::PolicySet& set, const policy::Conflict& c) {
  std::vector<std::string> out;
  for (const auto& w : c.witness) {
    out.push_back(set.atoms[static_cast<std::size_t>(w.atom)].name + (w.value ? "=1" : "=0"));
  }
  return out;
}

std::vector<std::string> core(const policy::Conflict& c) {
  std::vector<std::string> out;
  for (const auto& item : c.core)
    out.push_back(std::string(to_string(item.kind)) + " " + item.name);
  return out;
}

std::vector<std::string> findings(const logic::PolicySet& set, const CheckResult& r) {
  std::vector<std::string> out;
  for (const auto& f : r.findings) {
    out.push_back(set.policies[static_cast<std::size_t>(f.policy)].name + " " + to_string(f.kind));
  }
  return out;
}

using V = std::vector<std::string>;
}  // namespace

TEST(Checker, SameLevelClashIsAnUnresolvedConflictWithMinimalWitness) {
  auto set = parse(
      "atoms { a, b, c } actions { move } policy A: a & c -> O move; policy B: b | c -> F move;");
  CheckResult r = policy::check(set);
  ASSERT_FALSE(r.internal_error);
  EXPECT_EQ(r.status, policy::Status::Conflicting);
  ASSERT_EQ(r.conflicts.size(), 1u);
  const auto& c = r.conflicts[0];
  EXPECT_FALSE(c.overridden);
  EXPECT_EQ(c.kind, logic::ClashKind::ObligationProhibition);
  EXPECT_EQ(witness(set, c), (V{"a=1", "c=1"}));  // b is not needed: c alone fires B
  EXPECT_EQ(core(c), (V{"policy A", "policy B"}));
}

TEST(Checker, HigherLevelClashIsAnOverrideNamingTheWinner) {
  auto set = parse(
      "atoms { order, trap } actions { move } levels { operator < safety }"
      " policy Go: order -> O move; policy Stop at safety: trap -> F move;");
  CheckResult r = policy::check(set);
  EXPECT_EQ(r.status, policy::Status::Consistent);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_TRUE(r.conflicts[0].overridden);
  EXPECT_EQ(r.conflicts[0].winner, 1);
  EXPECT_EQ(witness(set, r.conflicts[0]), (V{"order=1", "trap=1"}));
}

TEST(Checker, DefeatedLiteralsDoNotConflict) {
  // Go and Hold clash at operator level, but only where Stop (safety) defeats Go's literal.
  auto set = parse(
      "atoms { trap } actions { move } levels { operator < safety }"
      " policy Go: trap -> O move; policy Hold: trap -> F move; policy Stop at safety: trap -> F "
      "move;");
  CheckResult r = policy::check(set);
  EXPECT_EQ(r.status, policy::Status::Consistent);
  EXPECT_EQ(r.unresolved_count(), 0u);
}

TEST(Checker, WitnessIsMinimalModuloAxiomsAndTheCoreNamesThem) {
  auto set = parse(
      "ontology { DangerousObject > Bomb, Fire; } actions { move }"
      " policy Flee: DangerousObject -> O move; policy Freeze: Bomb -> F move;");
  CheckResult r = policy::check(set);
  ASSERT_EQ(r.conflicts.size(), 1u);
  // Bomb alone implies DangerousObject by the axiom, so the witness is just Bomb.
  EXPECT_EQ(witness(set, r.conflicts[0]), (V{"Bomb=1"}));
  EXPECT_EQ(core(r.conflicts[0]),
            (V{"axiom Bomb -> DangerousObject", "policy Flee", "policy Freeze"}));
}

TEST(Checker, ExclusiveObligationsClashAndTheCoreNamesTheConstraint) {
  auto set = parse_file("examples/policies/exclusive.policy");
  CheckResult r = policy::check(set);
  ASSERT_EQ(r.conflicts.size(), 1u);
  const auto& c = r.conflicts[0];
  EXPECT_EQ(c.kind, logic::ClashKind::Exclusive);
  EXPECT_EQ(c.actions.size(), 2u);
  EXPECT_EQ(witness(set, c), (V{"victimHeard=1"}));
  EXPECT_EQ(core(c), (V{"constraint victimHeard -> batteryLow", "policy SearchForVictim",
                        "policy ReturnToCharge"}));
}

TEST(Checker, HeadClashingWithItselfIsAConflictOfOnePolicy) {
  auto set = parse("atoms { a } actions { move } policy Confused: a -> O move & P !move;");
  CheckResult r = policy::check(set);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_EQ(r.conflicts[0].first_policy, 0);
  EXPECT_EQ(r.conflicts[0].second_policy, 0);
  EXPECT_EQ(r.conflicts[0].kind, logic::ClashKind::PermissionProhibition);
}

TEST(Checker, ReportsVacuousShadowedAndRedundantPolicies) {
  auto set = parse_file("examples/policies/findings.policy");
  CheckResult r = policy::check(set);
  EXPECT_EQ(r.status, policy::Status::Consistent);
  EXPECT_EQ(findings(set, r), (V{"NightMove vacuous", "MoveToBomb shadowed", "MoveToBomb redundant",
                                 "TalkWhenOrdered redundant"}));
}

TEST(Checker, ShadowedPolicyThatStillDefeatsOthersIsNotRedundant) {
  // Mid is always defeated by Top, yet it defeats Low's O move: without Mid, move would be
  // obliged instead of permitted. Low (lowest, always defeated) adds nothing.
  auto set = parse(
      "atoms { a } actions { move } levels { low < mid < top }"
      " policy Low: a -> O move; policy Mid at mid: a -> F move; policy Top at top: a -> P move;");
  CheckResult r = policy::check(set);
  EXPECT_EQ(findings(set, r), (V{"Low shadowed", "Low redundant", "Mid shadowed"}));
}

TEST(Checker, NoSituationMakesEveryPolicyVacuous) {
  auto set =
      parse("atoms { a } actions { move } constraint a; constraint !a; policy A: a -> O move;");
  CheckResult r = policy::check(set);
  EXPECT_TRUE(r.no_situation);
  EXPECT_EQ(r.status, policy::Status::Consistent);
  EXPECT_EQ(findings(set, r), (V{"A vacuous"}));
}

TEST(Checker, RunningOutOfTimeIsUnknownNeverConsistent) {
  std::string text = "atoms {";
  for (int i = 0; i < 200; ++i) text += (i ? ", a" : " a") + std::to_string(i);
  text += " } actions { move }";
  for (int i = 0; i < 1500; ++i) {
    text += " policy P" + std::to_string(i) + ": a" + std::to_string(i % 200) + " & !a" +
            std::to_string((i * 7 + 3) % 200) + " -> " + (i % 2 ? "O" : "P") + " move;";
  }
  auto set = parse(text);
  policy::CheckOptions options;
  options.timeout_ms = 1;
  CheckResult r = policy::check(set, options);
  EXPECT_EQ(r.status, policy::Status::Unknown);
}

TEST(Checker, HouseSearchPoliciesAreConsistent) {
  // The thesis's formulas (4.1.3) guard each operator policy with the negation of the safety
  // condition that would overrule it, so no clashing pair ever fires together.
  auto set = parse_file("specs/house_search/policies.policy");
  CheckResult r = policy::check(set);
  ASSERT_FALSE(r.internal_error);
  EXPECT_EQ(r.status, policy::Status::Consistent);
  EXPECT_EQ(r.unresolved_count(), 0u);
}
