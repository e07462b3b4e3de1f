// Numbers in the policy language: declarations, linear comparisons, their errors, the writer's
// round trip and the concrete evaluator with exact values (docs/policy-language.md).
#include <gtest/gtest.h>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/policy_writer.hpp"

using namespace pdbt::logic;

namespace {

const char* kNumbers =
    "atoms { humanNear } actions { move, ret }\n"
    "numbers {\n"
    "  battery: int [0, 100] unit \"%\";\n"
    "  reserve: int [0, 30] unit \"%\";\n"
    "  distanceToHuman: real [0, 50] unit \"m\";\n"
    "  speed: real [0, 2] unit \"mps\";\n"
    "  maxSpeed: real unit \"mps\";\n"
    "  temperature: real;\n"
    "}\n";

PolicySet parse_ok(const std::string& text) {
  auto result = parse_policy_text(text, "t.policy");
  std::string messages;
  for (const auto& d : result.diagnostics) messages += format(d) + "\n";
  EXPECT_TRUE(result.ok()) << messages;
  return result.ok() ? *result.value : PolicySet{};
}

Diagnostic first_error(const std::string& text) {
  auto result = parse_policy_text(text, "t.policy");
  EXPECT_FALSE(result.ok()) << text;
  for (const auto& d : result.diagnostics) {
    if (d.severity == Severity::Error) return d;
  }
  return {};
}

PolicySet with_policies(const std::string& policies) {
  return parse_ok(std::string(kNumbers) + policies);
}

}  // namespace

TEST(PolicyNumbers, DeclaresTypesRangesAndUnits) {
  PolicySet set = with_policies("");
  ASSERT_EQ(set.numbers.size(), 6u);
  EXPECT_EQ(set.numbers[0].name, "battery");
  EXPECT_EQ(set.numbers[0].kind, NumberKind::Int);
  EXPECT_EQ(*set.numbers[0].min, Rational(0));
  EXPECT_EQ(*set.numbers[0].max, Rational(100));
  EXPECT_EQ(set.numbers[0].unit, "%");
  EXPECT_EQ(set.numbers[2].kind, NumberKind::Real);
  EXPECT_FALSE(set.numbers[4].min.has_value());
  EXPECT_EQ(set.numbers[5].unit, "");
  EXPECT_EQ(set.numbers[2].location.line, 5);
}

TEST(PolicyNumbers, AComparisonIsAnAtomWithItsNormalisedLinearForm) {
  PolicySet set = with_policies("policy p: battery - reserve < 5 -> O ret;");
  ASSERT_EQ(set.comparisons.size(), 1u);
  const NumericAtom& c = set.comparisons[0];
  EXPECT_EQ(set.atoms[static_cast<std::size_t>(c.atom)].name, "battery - reserve < 5");
  EXPECT_EQ(set.atoms[static_cast<std::size_t>(c.atom)].kind, AtomKind::Comparison);
  ASSERT_EQ(c.comparison.terms.size(), 2u);
  EXPECT_EQ(c.comparison.terms[0].coefficient, Rational(1));
  EXPECT_EQ(c.comparison.terms[1].coefficient, Rational(-1));
  EXPECT_EQ(c.comparison.op, CmpOp::Less);
  EXPECT_EQ(c.comparison.bound, Rational(5));
}

TEST(PolicyNumbers, MovesEveryVariableLeftAndEveryConstantRight) {
  PolicySet set = with_policies("policy p: 2 * speed + 0.5 <= maxSpeed - (speed - 1) -> F move;");
  const LinearComparison& c = set.comparisons.at(0).comparison;
  ASSERT_EQ(c.terms.size(), 2u);
  EXPECT_EQ(c.terms[0].variable, 3);  // speed: 2 + 1
  EXPECT_EQ(c.terms[0].coefficient, Rational(3));
  EXPECT_EQ(c.terms[1].coefficient, Rational(-1));
  EXPECT_EQ(c.bound, Rational(1, 2));  // 3 speed - maxSpeed <= 1 - 0.5
}

TEST(PolicyNumbers, TheSameComparisonWrittenTheSameWayIsOneAtom) {
  PolicySet set = with_policies(
      "policy p: battery < 20 -> O ret;\n"
      "policy q: battery  <  20 & humanNear -> F move;\n"
      "policy r: !(battery < 20) -> P move;");
  EXPECT_EQ(set.comparisons.size(), 1u);
}

TEST(PolicyNumbers, ConstantsMayCarryTheUnitOfTheOtherSide) {
  PolicySet set = with_policies(
      "policy p: distanceToHuman < 1.5 m -> F move;\n"
      "policy q: battery <= 20 % -> O ret;\n"
      "policy r: speed > 0.3 \"mps\" -> F move;");
  EXPECT_EQ(set.atoms[static_cast<std::size_t>(set.comparisons[0].atom)].name,
            "distanceToHuman < 1.5 m");
  EXPECT_EQ(set.atoms[static_cast<std::size_t>(set.comparisons[1].atom)].name, "battery <= 20 %");
  EXPECT_EQ(set.atoms[static_cast<std::size_t>(set.comparisons[2].atom)].name, "speed > 0.3 mps");
}

TEST(PolicyNumbers, ComparisonsBindTighterThanTheConnectives) {
  PolicySet set =
      with_policies("policy p: battery < 20 & !humanNear | temperature >= 60 -> O ret;");
  EXPECT_EQ(set.policies[0].condition.op(), Op::Or);
  EXPECT_EQ(set.comparisons.size(), 2u);
}

TEST(PolicyNumbers, AParenthesisedTermStartsAComparison) {
  PolicySet set = with_policies("policy p: (battery - reserve) * 2 < 10 & (humanNear) -> O ret;");
  EXPECT_EQ(set.comparisons.at(0).comparison.terms[0].coefficient, Rational(2));
  EXPECT_EQ(set.comparisons.at(0).comparison.bound, Rational(10));
}

TEST(PolicyNumbers, EveryComparisonOperatorParses) {
  PolicySet set = with_policies(
      "policy p: battery < 1 | battery <= 2 | battery > 3 | battery >= 4 | battery == 5 | "
      "battery != 6 -> O ret;");
  ASSERT_EQ(set.comparisons.size(), 6u);
  EXPECT_EQ(set.comparisons[4].comparison.op, CmpOp::Equal);
  EXPECT_EQ(set.comparisons[5].comparison.op, CmpOp::NotEqual);
}

TEST(PolicyNumbers, UnknownNumberIsALocatedErrorWithASuggestion) {
  Diagnostic d = first_error(std::string(kNumbers) + "policy p: batery < 20 -> O ret;");
  EXPECT_EQ(d.code, codes::kPolicyUnknownName);
  EXPECT_EQ(d.location.line, 10);
  EXPECT_EQ(d.location.column, 11);
  EXPECT_EQ(d.suggestion, "battery");
}

TEST(PolicyNumbers, AnAtomInATermIsNotANumber) {
  Diagnostic d = first_error(std::string(kNumbers) + "policy p: humanNear < 20 -> O ret;");
  EXPECT_EQ(d.code, codes::kPolicyUnknownName);
  EXPECT_NE(d.message.find("is an atom, not a number"), std::string::npos);
}

TEST(PolicyNumbers, ANumberUsedAsAConditionSaysToCompareIt) {
  Diagnostic d = first_error(std::string(kNumbers) + "policy p: battery -> O ret;");
  EXPECT_EQ(d.code, codes::kPolicyUnknownName);
  EXPECT_NE(d.message.find("is a number"), std::string::npos);
}

TEST(PolicyNumbers, AProductOfTwoVariablesIsNonLinear) {
  Diagnostic d = first_error(std::string(kNumbers) + "policy p: speed * maxSpeed < 2 -> O ret;");
  EXPECT_EQ(d.code, codes::kPolicyNonLinear);
  EXPECT_EQ(d.location.line, 10);
  EXPECT_EQ(d.location.column, 19);
}

TEST(PolicyNumbers, AProductOfAVariableAndAConstantIsLinear) {
  PolicySet set = with_policies("policy p: 2 * 3 * speed < 2 * maxSpeed -> O ret;");
  EXPECT_EQ(set.comparisons.at(0).comparison.terms[0].coefficient, Rational(6));
}

TEST(PolicyNumbers, UnitMismatchesAreLocatedErrors) {
  Diagnostic d = first_error(std::string(kNumbers) + "policy p: battery < 1.5 m -> O ret;");
  EXPECT_EQ(d.code, codes::kPolicyUnitMismatch);
  EXPECT_EQ(d.location.column, 19);
  d = first_error(std::string(kNumbers) + "policy p: battery + distanceToHuman < 3 -> O ret;");
  EXPECT_EQ(d.code, codes::kPolicyUnitMismatch);
  EXPECT_EQ(d.location.column, 21);
  d = first_error(std::string(kNumbers) + "policy p: temperature < 3 m -> O ret;");
  EXPECT_EQ(d.code, codes::kPolicyUnitMismatch);
}

TEST(PolicyNumbers, BadRangesAreLocatedErrors) {
  const std::string head = "actions { a } numbers { ";
  EXPECT_EQ(first_error(head + "x: int [10, 0]; }").code, codes::kPolicyBadRange);
  EXPECT_EQ(first_error(head + "x: int [0, 0.5]; }").code, codes::kPolicyBadRange);
  EXPECT_EQ(first_error(head + "x: float [0, 1]; }").code, codes::kPolicyBadRange);
  Diagnostic d = first_error(head + "x: real [5, -5]; }");
  EXPECT_EQ(d.code, codes::kPolicyBadRange);
  EXPECT_EQ(d.location.column, 33);
  EXPECT_EQ(first_error(head + "x: real [0, 99999999999999999999]; }").code,
            codes::kPolicyNumberRange);
}

TEST(PolicyNumbers, ANumberCannotReuseAnAtomsName) {
  Diagnostic d = first_error("atoms { x } actions { a } numbers { x: int; }");
  EXPECT_EQ(d.code, codes::kPolicyDuplicate);
}

TEST(PolicyNumbers, ChainedComparisonsAreASyntaxError) {
  Diagnostic d = first_error(std::string(kNumbers) + "policy p: 0 < battery < 5 -> O ret;");
  EXPECT_EQ(d.code, codes::kPolicySyntax);
}

TEST(PolicyNumbers, DeeplyParenthesisedTermsHitTheNestingLimit) {
  std::string term = std::string(300, '(') + "battery" + std::string(300, ')');
  Diagnostic d = first_error(std::string(kNumbers) + "policy p: " + term + " < 5 -> O ret;");
  EXPECT_EQ(d.code, codes::kPolicyTooDeep);
}

TEST(PolicyNumbers, ALongSumParsesWithoutRecursion) {
  std::string sum = "battery";
  for (int i = 0; i < 100000; ++i) sum += " + 1";
  PolicySet set = with_policies("policy p: " + sum + " < 5 -> O ret;");
  EXPECT_EQ(set.comparisons.at(0).comparison.bound, Rational(5 - 100000));
}

TEST(PolicyNumbers, TheWriterRoundTripsNumbersAndComparisons) {
  PolicySet set = with_policies(
      "numbers { offset: real [-10, 2.5] unit \"m/s\"; }\n"
      "constraint reserve <= battery;\n"
      "policy p: battery - reserve < 5 & !(distanceToHuman >= 1.5 m) -> O ret;\n"
      "policy q: offset > -1 \"m/s\" | -2 * speed != -maxSpeed -> F move;");
  std::string text = write_policy_text(set);
  EXPECT_NE(text.find("  offset: real [-10, 2.5] unit \"m/s\";"), std::string::npos) << text;
  auto back = parse_policy_text(text, "back.policy");
  ASSERT_TRUE(back.ok()) << text;
  EXPECT_EQ(write_policy_text(*back.value), text);
  EXPECT_EQ(back.value->comparisons.size(), set.comparisons.size());
  for (std::size_t i = 0; i < set.comparisons.size(); ++i) {
    EXPECT_EQ(back.value->comparisons[i].comparison.terms, set.comparisons[i].comparison.terms);
    EXPECT_EQ(back.value->comparisons[i].comparison.bound, set.comparisons[i].comparison.bound);
  }
}

TEST(PolicyNumbers, StandAloneExpressionsMayUseTheFilesComparisons) {
  PolicySet set = with_policies("policy p: battery < 20 -> O ret;");
  auto same = parse_expression("battery < 20 & humanNear", set, {"m.json", 1, 1});
  EXPECT_TRUE(same.ok());
  auto other = parse_expression("battery < 30", set, {"m.json", 1, 1});
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.diagnostics.at(0).code, codes::kPolicyUnknownName);
}

TEST(NumericEvaluator, EvaluatesComparisonsExactly) {
  PolicySet set = with_policies(
      "policy p: distanceToHuman < 1.5 -> F move;\n"
      "policy q: 3 * distanceToHuman == 0.3 -> O ret;");
  Evaluator ev(set);
  NumberValues numbers(set.numbers.size(), Rational(0));
  Valuation values(set.atoms.size(), false);
  numbers[2] = Rational(3, 2);
  EXPECT_FALSE(ev.evaluate(ev.with_numbers(values, numbers)).fired[0]);
  numbers[2] = Rational(149, 100);
  EXPECT_TRUE(ev.evaluate(ev.with_numbers(values, numbers)).fired[0]);
  numbers[2] = Rational(1, 10);  // 3 * 0.1 is 0.3 exactly, unlike in doubles
  EXPECT_TRUE(ev.evaluate(ev.with_numbers(values, numbers)).fired[1]);
}

TEST(NumericEvaluator, RangesAndIntegralityBoundSituations) {
  PolicySet set = with_policies("");
  Evaluator ev(set);
  NumberValues numbers(set.numbers.size(), Rational(0));
  Valuation values(set.atoms.size(), false);
  EXPECT_TRUE(ev.is_situation(values, numbers));
  numbers[0] = Rational(101);
  EXPECT_FALSE(ev.is_situation(values, numbers));
  numbers[0] = Rational(1, 2);  // battery is an int
  EXPECT_FALSE(ev.is_situation(values, numbers));
  numbers[0] = Rational(50);
  numbers[4] = Rational(-1000000);  // maxSpeed is unbounded
  EXPECT_TRUE(ev.is_situation(values, numbers));
}

TEST(NumericEvaluator, ConstraintsOverNumbersRuleOutSituations) {
  PolicySet set = with_policies("constraint reserve <= battery;");
  Evaluator ev(set);
  NumberValues numbers(set.numbers.size(), Rational(0));
  Valuation values(set.atoms.size(), false);
  numbers[1] = Rational(10);
  EXPECT_FALSE(ev.is_situation(values, numbers));
  numbers[0] = Rational(10);
  EXPECT_TRUE(ev.is_situation(values, numbers));
}

TEST(RationalNumbers, ParsesDecimalsExactlyAndPrintsThemBack) {
  EXPECT_EQ(*Rational::parse_decimal("1.5"), Rational(3, 2));
  EXPECT_EQ(Rational::parse_decimal("0.10")->to_decimal(), "0.1");
  EXPECT_EQ(Rational(-7, 4).to_decimal(), "-1.75");
  EXPECT_EQ(Rational(1, 3).to_decimal(), "1/3");
  EXPECT_EQ(Rational(-7, 2).floor(), -4);
  EXPECT_EQ(Rational(-7, 2).ceil(), -3);
  EXPECT_FALSE(Rational::parse_decimal("99999999999999999999").has_value());
  EXPECT_THROW(Rational(INT64_MAX) + Rational(1), std::overflow_error);
}
