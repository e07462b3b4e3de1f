// Hostile trees, scripts and property formulas: nesting is bounded with a located error, long
// flat chains parse without deep recursion. The inputs are generated;
// each test runs well under a second.
#include <gtest/gtest.h>

#include <string>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/property.hpp"
#include "pdbt/bt/script.hpp"
#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/parser.hpp"

namespace pdbt::bt {
namespace {

std::string repeat(const std::string& piece, int times) {
  std::string out;
  out.reserve(piece.size() * static_cast<std::size_t>(times));
  for (int i = 0; i < times; ++i) out += piece;
  return out;
}

logic::Result<Tree> build(const std::string& body) {
  auto doc = load_xml_text(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n" + body + "</BehaviorTree></root>",
      "t.xml");
  EXPECT_TRUE(doc.ok());
  if (!doc.ok()) return {};
  return build_tree(*doc.value);
}

const logic::Diagnostic* first_error(const logic::Result<Tree>& tree) {
  for (const auto& d : tree.diagnostics) {
    if (d.severity == logic::Severity::Error) return &d;
  }
  return nullptr;
}

}  // namespace

TEST(ScriptNesting, ParenthesesDeeperThanTheLimitAreAnError) {
  auto tree =
      build("<Script code=\"x := " + repeat("(", 20'000) + "1" + repeat(")", 20'000) + "\"/>");
  ASSERT_FALSE(tree.ok());
  const logic::Diagnostic* d = first_error(tree);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->code, std::string(codes::kTreeScriptTooDeep));
  EXPECT_EQ(d->location.line, 2);
  EXPECT_NE(d->message.find("nesting too deep (limit " + std::to_string(kMaxScriptNesting) + ")"),
            std::string::npos);
}

TEST(ScriptNesting, PreconditionDeeperThanTheLimitIsAnError) {
  auto tree = build("<AlwaysSuccess _skipIf=\"" + repeat("(", 20'000) + "true" +
                    repeat(")", 20'000) + "\"/>");
  ASSERT_FALSE(tree.ok());
  const logic::Diagnostic* d = first_error(tree);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->code, std::string(codes::kTreeScriptTooDeep));
}

TEST(ScriptNesting, ParenthesesUpToTheLimitCompile) {
  auto tree = build("<Script code=\"x := " + repeat("(", kMaxScriptNesting) + "1" +
                    repeat(")", kMaxScriptNesting) + "\"/>");
  EXPECT_TRUE(tree.ok());
}

// The value of a script that reads no blackboard entry (a double: ! and - yield doubles).
double real_value(const Script& script) {
  ScriptOutcome r = run_script(script, {}, {});
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.value.type, ScriptType::Real);
  return r.value.d;
}

TEST(ScriptNesting, ARunOfPrefixOperatorsIsReadInALoop) {
  ScriptEnvironment env;
  env.resolve = [](std::string_view, ScriptSymbol&, std::string& why) {
    why = "no names here";
    return false;
  };
  env.intern = [](std::string_view) { return 0; };
  auto even = compile_script(repeat("!", 20'000) + "5", {"t.xml", 1, 1}, env);
  ASSERT_TRUE(even.ok());
  EXPECT_EQ(real_value(*even.value), 1.0);  // !!5 is 1
  auto odd = compile_script(repeat("!", 19'999) + "5", {"t.xml", 1, 1}, env);
  ASSERT_TRUE(odd.ok());
  EXPECT_EQ(real_value(*odd.value), 0.0);
  auto mixed = compile_script("-!-3", {"t.xml", 1, 1}, env);
  ASSERT_TRUE(mixed.ok());
  EXPECT_EQ(real_value(*mixed.value), 0.0);  // -(!(-3)) = -(0)
  auto negated = compile_script("!-0", {"t.xml", 1, 1}, env);
  ASSERT_TRUE(negated.ok());
  EXPECT_EQ(real_value(*negated.value), 1.0);
}

namespace {

const char* kPolicies = "atoms { a, b } actions { move }";

struct FormulaFixture {
  logic::PolicySet policies = *logic::parse_policy_text(kPolicies, "p.policy").value;
  PropertyScope scope;
  FormulaFixture() { scope.policies = &policies; }

  logic::Result<Formula> parse(const std::string& text) {
    return parse_formula(text, scope, {"m.json", 4, 20});
  }
  bool holds(const Formula& f, bool a, bool b) {
    std::vector<bool> facts{a, b};
    std::vector<logic::ActionStatus> statuses(1, logic::ActionStatus::Unregulated);
    std::vector<bool> executing(1, false);
    TickView view;
    view.facts = &facts;
    view.statuses = &statuses;
    view.executing = &executing;
    return evaluate(f, view);
  }
};

// The depth of the formula's tree, counted without recursion.
std::size_t depth_of(const Formula& f) {
  std::vector<std::pair<int, std::size_t>> stack{{f.root, 1}};
  std::size_t deepest = 0;
  while (!stack.empty()) {
    auto [node, d] = stack.back();
    stack.pop_back();
    deepest = std::max(deepest, d);
    const FormulaNode& n = f.nodes[static_cast<std::size_t>(node)];
    if (n.lhs >= 0) stack.push_back({n.lhs, d + 1});
    if (n.rhs >= 0) stack.push_back({n.rhs, d + 1});
  }
  return deepest;
}

}  // namespace

TEST(FormulaNesting, ParenthesesDeeperThanTheLimitAreALocatedError) {
  FormulaFixture f;
  auto parsed = f.parse(repeat("(", 20'000) + "a" + repeat(")", 20'000));
  ASSERT_FALSE(parsed.ok());
  ASSERT_EQ(parsed.diagnostics.size(), 1u);
  const logic::Diagnostic& d = parsed.diagnostics[0];
  EXPECT_EQ(d.code, std::string(codes::kPropertyTooDeep));
  EXPECT_EQ(d.message, "nesting too deep (limit " + std::to_string(kMaxFormulaNesting) + ")");
  EXPECT_EQ(d.location.line, 4);
  EXPECT_EQ(d.location.column, 20 + kMaxFormulaNesting);
}

TEST(FormulaChains, LongChainsAreBalancedAndEvaluate) {
  FormulaFixture f;
  auto conjunction = f.parse("a" + repeat(" & b", 100'000));
  ASSERT_TRUE(conjunction.ok());
  EXPECT_LE(depth_of(*conjunction.value), 18u);
  EXPECT_TRUE(f.holds(*conjunction.value, true, true));
  EXPECT_FALSE(f.holds(*conjunction.value, true, false));
  auto disjunction = f.parse("a" + repeat(" | a", 100'000) + " | b");
  ASSERT_TRUE(disjunction.ok());
  EXPECT_LE(depth_of(*disjunction.value), 18u);
  EXPECT_TRUE(f.holds(*disjunction.value, false, true));
  EXPECT_FALSE(f.holds(*disjunction.value, false, false));
  // a -> a -> ... -> b is false only for a & !b.
  auto implication = f.parse("a" + repeat(" -> a", 100'000) + " -> b");
  ASSERT_TRUE(implication.ok());
  EXPECT_LE(depth_of(*implication.value), 19u);
  EXPECT_FALSE(f.holds(*implication.value, true, false));
  EXPECT_TRUE(f.holds(*implication.value, false, false));
  // An equivalence chain holds when an even number of operands are false: here 20,000 b's.
  auto equivalence = f.parse("a" + repeat(" <-> b", 20'000));
  ASSERT_TRUE(equivalence.ok());
  EXPECT_LE(depth_of(*equivalence.value), 17u);
  EXPECT_TRUE(f.holds(*equivalence.value, true, false));
  EXPECT_FALSE(f.holds(*equivalence.value, false, false));
}

TEST(FormulaChains, ARunOfNegationsIsCounted) {
  FormulaFixture f;
  auto even = f.parse(repeat("!", 100'000) + "a");
  ASSERT_TRUE(even.ok());
  EXPECT_EQ(depth_of(*even.value), 1u);
  EXPECT_TRUE(f.holds(*even.value, true, false));
  auto odd = f.parse(repeat("! ", 100'001) + "a");
  ASSERT_TRUE(odd.ok());
  EXPECT_FALSE(f.holds(*odd.value, true, false));
}

TEST(FormulaChains, ShortChainsKeepTheGrammarsShape) {
  FormulaFixture f;
  auto parsed = f.parse("a & b & a");
  ASSERT_TRUE(parsed.ok());
  const Formula& formula = *parsed.value;
  const FormulaNode& root = formula.nodes[static_cast<std::size_t>(formula.root)];
  EXPECT_EQ(root.op, FormulaOp::And);
  EXPECT_EQ(formula.nodes[static_cast<std::size_t>(root.lhs)].op, FormulaOp::And);
  EXPECT_EQ(to_text(formula, formula.root, f.scope), "a & b & a");
  auto implication = f.parse("a -> b -> a");
  ASSERT_TRUE(implication.ok());
  const Formula& arrow = *implication.value;
  const FormulaNode& arrow_root = arrow.nodes[static_cast<std::size_t>(arrow.root)];
  EXPECT_EQ(arrow_root.op, FormulaOp::Implies);
  EXPECT_EQ(arrow.nodes[static_cast<std::size_t>(arrow_root.lhs)].op, FormulaOp::And);
  EXPECT_EQ(to_text(arrow, arrow.root, f.scope), "a & b -> a");
}

// The writer adds no parentheses the grammar does not need: a formula nested to the limit is
// written back no deeper, and reads back.
TEST(FormulaNesting, AFormulaAtTheLimitIsWrittenBackReadably) {
  FormulaFixture f;
  for (const char* inner : {"a & b & a", "a -> b -> a", "a <-> b <-> a", "(a -> b) -> a",
                            "a | b & !a", "(a | b) & a"}) {
    const int levels = kMaxFormulaNesting - (inner[0] == '(' ? 1 : 0);
    std::string text = repeat("!(", levels) + inner + repeat(")", levels);
    auto parsed = f.parse(text);
    ASSERT_TRUE(parsed.ok()) << inner;
    const std::string written = to_text(*parsed.value, parsed.value->root, f.scope);
    auto again = f.parse(written);
    ASSERT_TRUE(again.ok()) << inner << ": " << again.diagnostics[0].message;
    EXPECT_EQ(to_text(*again.value, again.value->root, f.scope), written) << inner;
  }
  // Chains are balanced trees; written out they are flat again, whatever their length.
  auto chain = f.parse("a" + repeat(" & b", 10'000));
  ASSERT_TRUE(chain.ok());
  EXPECT_EQ(to_text(*chain.value, chain.value->root, f.scope), "a" + repeat(" & b", 10'000));
}

}  // namespace pdbt::bt
