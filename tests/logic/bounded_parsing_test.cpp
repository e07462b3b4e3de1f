// Hostile policy and DRL input: nesting is bounded with a located error, long flat chains parse
// without deep recursion (in the parser and in the walks over the formula), and sizes that used
// to be quadratic are linear. The inputs are generated; each test runs in milliseconds.
#include <gtest/gtest.h>

#include <string>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"

using namespace pdbt::logic;

namespace {

std::string repeat(const std::string& piece, int times) {
  std::string out;
  out.reserve(piece.size() * static_cast<std::size_t>(times));
  for (int i = 0; i < times; ++i) out += piece;
  return out;
}

std::string messages(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) text += format(d) + "\n";
  return text;
}

// The depth of a formula, counted without recursion so that the test itself cannot overflow.
std::size_t depth_of(const Expr& root) {
  std::vector<std::pair<Expr, std::size_t>> stack{{root, 1}};
  std::size_t deepest = 0;
  while (!stack.empty()) {
    auto [e, d] = stack.back();
    stack.pop_back();
    deepest = std::max(deepest, d);
    for (const auto& k : e.children()) stack.push_back({k, d + 1});
  }
  return deepest;
}

const char* kHeader = "atoms { a, b } actions { move } ";

Result<PolicySet> parse_constraint(const std::string& formula) {
  return parse_policy_text(std::string(kHeader) + "constraint " + formula + ";", "t.policy");
}

const Expr& only_constraint(const Result<PolicySet>& parsed) {
  return parsed.value->constraints.at(0).formula;
}

}  // namespace

TEST(PolicyNesting, ParenthesesDeeperThanTheLimitAreALocatedError) {
  auto parsed = parse_constraint(repeat("(", 4000) + "a" + repeat(")", 4000));
  ASSERT_FALSE(parsed.ok());
  ASSERT_EQ(parsed.diagnostics.size(), 1u) << messages(parsed.diagnostics);
  const Diagnostic& d = parsed.diagnostics[0];
  EXPECT_EQ(d.code, std::string(codes::kPolicyTooDeep));
  EXPECT_EQ(d.message, "nesting too deep (limit " + std::to_string(kMaxPolicyNesting) + ")");
  // At the first '(' beyond the limit: "atoms { a, b } actions { move } constraint " is 43
  // characters.
  EXPECT_EQ(d.location.line, 1);
  EXPECT_EQ(d.location.column, 43 + kMaxPolicyNesting + 1);
}

TEST(PolicyNesting, ParenthesesUpToTheLimitParse) {
  auto parsed =
      parse_constraint(repeat("(", kMaxPolicyNesting) + "a" + repeat(")", kMaxPolicyNesting));
  ASSERT_TRUE(parsed.ok()) << messages(parsed.diagnostics);
  EXPECT_EQ(only_constraint(parsed).op(), Op::Atom);
}

TEST(PolicyNesting, ParsingResumesAfterTooDeepAtTheNextItem) {
  auto parsed = parse_policy_text(std::string(kHeader) + "policy Go: " + repeat("(", 300) + "a" +
                                      repeat(")", 300) + " -> O move;\npolicy Stop: a -> ;",
                                  "t.policy");
  ASSERT_EQ(parsed.diagnostics.size(), 2u) << messages(parsed.diagnostics);
  EXPECT_EQ(parsed.diagnostics[0].code, std::string(codes::kPolicyTooDeep));
  EXPECT_EQ(parsed.diagnostics[1].code, std::string(codes::kPolicySyntax));
  EXPECT_EQ(parsed.diagnostics[1].location.line, 2);
}

TEST(PolicyChains, AHundredThousandNegationsAreCountedNotNested) {
  auto even = parse_constraint(repeat("!", 100'000) + "a");
  ASSERT_TRUE(even.ok()) << messages(even.diagnostics);
  EXPECT_EQ(only_constraint(even).op(), Op::Atom);
  auto odd = parse_constraint(repeat("!", 99'999) + "a");
  ASSERT_TRUE(odd.ok());
  EXPECT_EQ(only_constraint(odd).op(), Op::Not);
  EXPECT_FALSE(only_constraint(odd).evaluate({true, false}));
  EXPECT_EQ(only_constraint(odd).to_string(odd.value->atom_names()), "!a");
}

TEST(PolicyChains, ImplicationChainIsRightAssociativeAndFlat) {
  // a -> a -> ... -> a -> b, 100,000 operands: (a & a & ...) -> b, false only for a & !b.
  auto parsed = parse_constraint("a" + repeat(" -> a", 99'998) + " -> b");
  ASSERT_TRUE(parsed.ok()) << messages(parsed.diagnostics);
  const Expr& e = only_constraint(parsed);
  EXPECT_EQ(depth_of(e), 3u);
  EXPECT_FALSE(e.evaluate({true, false}));
  EXPECT_TRUE(e.evaluate({true, true}));
  EXPECT_TRUE(e.evaluate({false, false}));
  std::vector<int> atoms;
  e.collect_atoms(atoms);
  EXPECT_EQ(atoms.size(), 100'000u);
  std::string printed = e.to_string(parsed.value->atom_names());
  EXPECT_EQ(printed, "a" + repeat(" & a", 99'998) + " -> b");
}

TEST(PolicyChains, ShortImplicationChainKeepsItsMeaning) {
  auto parsed = parse_constraint("a -> b -> a");
  ASSERT_TRUE(parsed.ok());
  const Expr& e = only_constraint(parsed);
  EXPECT_EQ(e.to_string(parsed.value->atom_names()), "a & b -> a");
  for (bool a : {false, true}) {
    for (bool b : {false, true}) EXPECT_EQ(e.evaluate({a, b}), !a || (!b || a));
  }
}

TEST(PolicyChains, LongConjunctionIsOneFlatNode) {
  auto parsed = parse_constraint("a" + repeat(" & b", 100'000));
  ASSERT_TRUE(parsed.ok()) << messages(parsed.diagnostics);
  EXPECT_EQ(depth_of(only_constraint(parsed)), 2u);
  EXPECT_TRUE(only_constraint(parsed).evaluate({true, true}));
}

TEST(PolicyChains, EquivalenceChainIsBalancedAndLinearToBuild) {
  // 20,000 operands copied the whole left side at every '<->' before (seconds); a chain of
  // equivalences holds when an even number of its operands are false.
  auto parsed = parse_constraint("a" + repeat(" <-> b", 19'999));
  ASSERT_TRUE(parsed.ok()) << messages(parsed.diagnostics);
  const Expr& e = only_constraint(parsed);
  EXPECT_LE(depth_of(e), 16u);
  EXPECT_TRUE(e.evaluate({true, true}));
  EXPECT_FALSE(e.evaluate({true, false}));  // 19,999 false operands
  EXPECT_FALSE(e.evaluate({false, true}));  // one
  EXPECT_TRUE(e.evaluate({false, false}));  // 20,000
}

TEST(PolicyChains, ShortEquivalenceChainIsLeftAssociative) {
  auto parsed = parse_constraint("a <-> b <-> a");
  ASSERT_TRUE(parsed.ok());
  const Expr& e = only_constraint(parsed);
  ASSERT_EQ(e.op(), Op::Iff);
  EXPECT_EQ(e.children()[0].op(), Op::Iff);
  EXPECT_EQ(e.children()[1].op(), Op::Atom);
}

namespace {

const char* kDrlOntology = R"(
ontology { Actor > Robot; DangerousObject > Bomb, LargeFire; }
actions { move }
)";

const char* kBindMove = "$robot : Robot()\n$action : MoveAction()";
const char* kObligeMove =
    "MoveObligationPolicyDecision d = new MoveObligationPolicyDecision($robot, $action);\n"
    "insert(d);";

Result<drl::Import> import_drl(const std::string& when) {
  auto ontology = parse_policy_text(kDrlOntology, "o.policy");
  EXPECT_TRUE(ontology.ok());
  std::string text =
      "rule \"R\"\nwhen\n" + when + "\n" + kBindMove + "\nthen\n" + kObligeMove + "\nend\n";
  return drl::import_text(text, "r.drl", *ontology.value, {});
}

}  // namespace

TEST(DrlNesting, GroupsDeeperThanTheLimitAreALocatedError) {
  auto imported = import_drl(repeat("(", 10'000) + "Bomb()" + repeat(")", 10'000));
  ASSERT_FALSE(imported.ok());
  ASSERT_FALSE(imported.diagnostics.empty());
  const Diagnostic& d = imported.diagnostics[0];
  EXPECT_EQ(d.code, std::string(codes::kDrlTooDeep));
  EXPECT_EQ(d.message, "nesting too deep (limit " + std::to_string(drl::kMaxDrlNesting) + ")");
  EXPECT_EQ(d.location.line, 3);
  EXPECT_EQ(d.location.column, drl::kMaxDrlNesting + 1);
}

TEST(DrlNesting, NegatedGroupsDeeperThanTheLimitAreALocatedError) {
  auto imported = import_drl(repeat("not (", 10'000) + "Bomb()" + repeat(")", 10'000));
  ASSERT_FALSE(imported.ok());
  ASSERT_FALSE(imported.diagnostics.empty());
  EXPECT_EQ(imported.diagnostics[0].code, std::string(codes::kDrlTooDeep));
  EXPECT_EQ(imported.diagnostics[0].location.column, 5 * drl::kMaxDrlNesting + 5);
}

TEST(DrlNesting, GroupsUpToTheLimitImport) {
  auto imported = import_drl(repeat("not (", 100) + "Bomb()" + repeat(")", 100));
  ASSERT_TRUE(imported.ok()) << messages(imported.diagnostics);
  ASSERT_EQ(imported.value->set.policies.size(), 1u);
  // 100 negations of Bomb: Bomb itself.
  const PolicySet& set = imported.value->set;
  std::vector<bool> values(set.atoms.size(), false);
  EXPECT_FALSE(set.policies[0].condition.evaluate(values));
}
