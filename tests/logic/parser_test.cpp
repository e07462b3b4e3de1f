// The policy language: every construct and every error (docs/policy-language.md).
#include <gtest/gtest.h>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/parser.hpp"

using namespace pdbt::logic;

namespace {

PolicySet parse_ok(const std::string& text) {
  auto result = parse_policy_text(text, "t.policy");
  std::string messages;
  for (const auto& d : result.diagnostics) messages += format(d) + "\n";
  EXPECT_TRUE(result.ok()) << messages;
  return result.ok() ? *result.value : PolicySet{};
}

Diagnostic first_error(const std::string& text) {
  auto result = parse_policy_text(text, "t.policy");
  EXPECT_FALSE(result.ok());
  for (const auto& d : result.diagnostics) {
    if (d.severity == Severity::Error) return d;
  }
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

const char* kBase = "atoms { a, b, c } actions { move, talk } ";

}  // namespace

TEST(PolicyParser, ParsesAtomsActionsAndOnePolicy) {
  PolicySet set = parse_ok(std::string(kBase) + "policy P1: a & !b -> O move;");
  ASSERT_EQ(set.atoms.size(), 3u);
  ASSERT_EQ(set.actions.size(), 2u);
  ASSERT_EQ(set.policies.size(), 1u);
  EXPECT_EQ(set.policies[0].name, "P1");
  EXPECT_EQ(set.policies[0].level, 0);
  EXPECT_EQ(set.policies[0].source_text, "a & !b -> O move");
  EXPECT_EQ(set.levels.size(), 1u);
  EXPECT_EQ(set.policies[0].location.line, 1);
}

TEST(PolicyParser, ForbiddenIsObligationOfTheNegation) {
  PolicySet set = parse_ok(std::string(kBase) +
                           "policy A: a -> F move & F !talk & O(!move) & P !talk & P(move);");
  const auto& h = set.policies[0].head;
  ASSERT_EQ(h.size(), 5u);
  EXPECT_EQ(h[0].modality, Modality::Obligation);
  EXPECT_FALSE(h[0].positive);
  EXPECT_EQ(h[1].modality, Modality::Obligation);
  EXPECT_TRUE(h[1].positive);  // F !talk = O talk
  EXPECT_FALSE(h[2].positive);
  EXPECT_EQ(h[3].modality, Modality::Permission);
  EXPECT_FALSE(h[3].positive);
  EXPECT_TRUE(h[4].positive);
  EXPECT_EQ(to_string(set, h[0]), "F move");
  EXPECT_EQ(to_string(set, h[3]), "P !talk");
}

TEST(PolicyParser, PrecedenceNotAndOrImpliesIff) {
  PolicySet set = parse_ok(std::string(kBase) + "constraint a | b & !c -> c <-> a;");
  Expr e = set.constraints[0].formula;
  EXPECT_EQ(e.op(), Op::Iff);
  EXPECT_EQ(e.children()[0].op(), Op::Implies);
  EXPECT_EQ(e.children()[0].children()[0].op(), Op::Or);
  EXPECT_EQ(e.children()[0].children()[0].children()[1].op(), Op::And);
  EXPECT_EQ(e.to_string(set.atom_names()), "a | b & !c -> c <-> a");
}

TEST(PolicyParser, ImplicationIsRightAssociative) {
  PolicySet set = parse_ok(std::string(kBase) + "constraint a -> b -> c;");
  Expr e = set.constraints[0].formula;
  // Read as the equivalent (a & b) -> c, so that a long chain is one flat node.
  ASSERT_EQ(e.op(), Op::Implies);
  EXPECT_EQ(e.children()[0].op(), Op::And);
  EXPECT_EQ(e.children()[1].op(), Op::Atom);
  // a=1 b=0 c=0: a -> (b -> c) is true, (a -> b) -> c would be true too; a=0,b=?,c=0 separates.
  EXPECT_TRUE(e.evaluate({false, false, false}));
  EXPECT_TRUE(e.evaluate({true, false, false}));
  EXPECT_FALSE(e.evaluate({true, true, false}));
}

TEST(PolicyParser, AcceptsUnicodeAndWordSynonyms) {
  PolicySet set = parse_ok(std::string(kBase) +
                           "constraint ¬a ∧ b ∨ c → a ↔ b;\n"
                           "constraint not a and b or c;\n"
                           "policy T: (a ∨ b) ∧ ¬c ⊃ O move;\n"
                           "policy U: a => O talk;\n"
                           "constraint a && b || c;");
  EXPECT_EQ(set.constraints.size(), 3u);
  EXPECT_EQ(set.policies.size(), 2u);
  EXPECT_EQ(set.constraints[1].formula.to_string(set.atom_names()), "!a & b | c");
}

TEST(PolicyParser, PastesTheThesisFormula) {
  PolicySet set = parse_ok(
      "ontology { DangerousObject > LargeFire, Bomb, Boobytrap; Bomb.aboutToExplode; }\n"
      "actions { move }\n"
      "policy FireOrBomb: (LargeFire ∨ Bomb.aboutToExplode) ∧ ¬Boobytrap ⊃ O move;");
  EXPECT_EQ(set.policies[0].condition.to_string(set.atom_names()),
            "(LargeFire | Bomb.aboutToExplode) & !Boobytrap");
}

TEST(PolicyParser, CommentsRunToEndOfLine) {
  PolicySet set = parse_ok(
      "# hash comment\natoms { a } // slash comment\nactions { m } # x\n"
      "policy Q: a -> O m; // done");
  EXPECT_EQ(set.policies.size(), 1u);
  EXPECT_EQ(set.policies[0].location.line, 4);
}

TEST(PolicyParser, ExistsMeansTheClassItself) {
  PolicySet set = parse_ok("ontology { Thing; } actions { m } policy Q: exists Thing -> O m;");
  EXPECT_EQ(set.policies[0].condition.op(), Op::Atom);
}

TEST(PolicyParser, LevelsAreLowestFirstAndAtSelectsOne) {
  PolicySet set = parse_ok(std::string(kBase) +
                           "levels { low < mid < high } policy A at high: a -> O move;"
                           "policy B: b -> F move;");
  ASSERT_EQ(set.levels.size(), 3u);
  EXPECT_EQ(set.levels[0].name, "low");
  EXPECT_EQ(set.policies[0].level, 2);
  EXPECT_EQ(set.policies[1].level, 0);  // no 'at': the lowest level
}

TEST(PolicyParser, ExclusiveGroupsNameActions) {
  PolicySet set = parse_ok(std::string(kBase) + "exclusive move, talk;");
  ASSERT_EQ(set.exclusives.size(), 1u);
  EXPECT_EQ(set.exclusives[0].actions, (std::vector<int>{0, 1}));
}

TEST(PolicyParser, TrueAndFalseConstants) {
  PolicySet set =
      parse_ok(std::string(kBase) + "policy A: true -> O move; policy B: false -> O talk;");
  EXPECT_EQ(set.policies[0].condition.op(), Op::True);
  EXPECT_EQ(set.policies[1].condition.op(), Op::False);
}

TEST(PolicyParser, UnknownNameIsLocatedWithSuggestion) {
  Diagnostic d = first_error(
      "ontology { DangerousObject > Boobytrap; }\nactions { move }\n"
      "policy B: BoobyTrap -> F move;");
  EXPECT_EQ(d.location.line, 3);
  EXPECT_EQ(d.location.column, 11);
  EXPECT_EQ(d.code, codes::kPolicyUnknownName);
  EXPECT_NE(d.message.find("unknown name 'BoobyTrap'"), std::string::npos);
  EXPECT_EQ(d.suggestion, "Boobytrap");
  EXPECT_EQ(format(d),
            "t.policy:3:11: error: unknown name 'BoobyTrap' (did you mean 'Boobytrap'?)");
}

TEST(PolicyParser, UnknownActionIsLocatedWithSuggestion) {
  Diagnostic d = first_error(std::string(kBase) + "policy A: a -> O mvoe;");
  EXPECT_EQ(d.code, codes::kPolicyUnknownName);
  EXPECT_NE(d.message.find("unknown action 'mvoe'"), std::string::npos);
  EXPECT_EQ(d.suggestion, "move");
}

TEST(PolicyParser, ActionInConditionIsExplained) {
  Diagnostic d = first_error(std::string(kBase) + "policy A: move -> O move;");
  EXPECT_NE(d.message.find("is an action"), std::string::npos);
}

TEST(PolicyParser, ReservedDeonticOperatorsCannotBeNames) {
  EXPECT_EQ(first_error("atoms { O }").code, codes::kPolicyReservedName);
  EXPECT_EQ(first_error("actions { P }").code, codes::kPolicyReservedName);
  Diagnostic d = first_error(std::string(kBase) + "policy A: F -> O move;");
  EXPECT_EQ(d.code, codes::kPolicySyntax);
  EXPECT_NE(d.message.find("deontic"), std::string::npos);
}

TEST(PolicyParser, DuplicateDeclarationsAreErrors) {
  for (std::string text :
       {std::string("atoms { a, a }"), std::string("actions { m, m }"),
        std::string("ontology { C; } atoms { C }"),
        std::string(kBase) + "policy A: a -> O move; policy A: b -> O move;",
        std::string("levels { a < a }"), std::string("levels { a } levels { b }")})
    EXPECT_EQ(first_error(text).code, codes::kPolicyDuplicate) << text;
}

TEST(PolicyParser, UnknownLevelIsAnError) {
  EXPECT_EQ(first_error(std::string(kBase) + "policy A at top: a -> O move;").code,
            codes::kPolicyUnknownLevel);
  Diagnostic d =
      first_error(std::string(kBase) + "levels { low < safety } policy A at saftey: a -> O move;");
  EXPECT_EQ(d.suggestion, "safety");
}

TEST(PolicyParser, ConditionCannotHoldTopLevelArrow) {
  Diagnostic d = first_error(std::string(kBase) + "policy A: a -> b -> O move;");
  EXPECT_NE(d.message.find("deontic literal"), std::string::npos);
  d = first_error(std::string(kBase) + "policy A: a <-> b -> O move;");
  EXPECT_NE(d.message.find("'<->'"), std::string::npos);
}

TEST(PolicyParser, SyntaxErrorsAreLocated) {
  Diagnostic d = first_error("atoms { a b }");
  EXPECT_EQ(d.location.column, 11);
  EXPECT_NE(d.message.find("expected '}'"), std::string::npos);
  d = first_error(std::string(kBase) + "policy A: a -> O move");
  EXPECT_NE(d.message.find("expected ';'"), std::string::npos);
  d = first_error("atoms { a } @");
  EXPECT_NE(d.message.find("unexpected character '@'"), std::string::npos);
  d = first_error(std::string(kBase) + "constraint (a & b;");
  EXPECT_NE(d.message.find("')'"), std::string::npos);
  d = first_error("frobnicate { }");
  EXPECT_NE(d.message.find("expected 'ontology'"), std::string::npos);
  d = first_error("exclusive a;");
  EXPECT_NE(d.message.find("at least two"), std::string::npos);
  EXPECT_EQ(d.code, codes::kPolicySyntax);
}

TEST(PolicyParser, ReportsSeveralSyntaxErrorsInOneRun) {
  auto result = parse_policy_text("atoms { a b }\nactions { m }\npolicy A: a -> O;\n", "t.policy");
  int errors = 0;
  for (const auto& d : result.diagnostics) errors += d.severity == Severity::Error;
  EXPECT_GE(errors, 2);
}

TEST(PolicyParser, ColumnsCountCharactersNotBytes) {
  Diagnostic d = first_error("atoms { a } actions { m } policy A: ¬¬zz -> O m;");
  EXPECT_EQ(d.location.column, 39);
}

TEST(PolicyParser, UnreadableFileIsAnError) {
  auto result = parse_policy_file("/nonexistent/x.policy");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(format(result.diagnostics[0]), "/nonexistent/x.policy: error: cannot read the file");
}

TEST(PolicyParser, ParsesTheHouseSearchSpec) {
  auto result =
      parse_policy_file(std::string(PDBT_SOURCE_DIR) + "/specs/house_search/policies.policy");
  ASSERT_TRUE(result.ok());
  const PolicySet& set = *result.value;
  EXPECT_EQ(set.policies.size(), 10u);
  EXPECT_EQ(set.numbers.size(), 1u);
  EXPECT_EQ(set.policies[*set.find_policy("ReturnWhenLow")].level, 1);
  EXPECT_EQ(set.levels.size(), 2u);
  EXPECT_EQ(set.policies[*set.find_policy("Boobytrap")].level, 1);
  EXPECT_EQ(set.policies[*set.find_policy("ObligateMove")].level, 0);
}

TEST(ExpressionParser, ResolvesAgainstASymbolTable) {
  PolicySet set = parse_ok(std::string(kBase));
  auto e = parse_expression("a & !c", set, {"m.json", 7, 20});
  ASSERT_TRUE(e.ok());
  EXPECT_TRUE(e.value->evaluate({true, false, false}));
  auto bad = parse_expression("a & cc", set, {"m.json", 7, 20});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.diagnostics[0].location.column, 24);
  EXPECT_EQ(bad.diagnostics[0].suggestion, "c");
  EXPECT_FALSE(parse_expression("a b", set, {"m.json", 1, 1}).ok());
}
