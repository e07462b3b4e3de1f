// Large generated policy files resolve in linear time (names are looked up in hash maps).
#include <gtest/gtest.h>

#include <string>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/suggest.hpp"

using namespace pdbt::logic;

namespace {

std::string messages(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) text += format(d) + "\n";
  return text;
}

}  // namespace

TEST(PolicySize, AHundredTwentyThousandAtomsResolveInLinearTime) {
  // Each declaration and use used to scan every atom declared before it (minutes).
  std::string text = "atoms { x0";
  for (int i = 1; i < 120'000; ++i) text += ", x" + std::to_string(i);
  text += " } actions { move }\npolicy Go: x119999 & x7 -> O move;\npolicy Stop: x0 -> F move;\n";
  auto parsed = parse_policy_text(text, "t.policy");
  ASSERT_TRUE(parsed.ok()) << messages(parsed.diagnostics);
  EXPECT_EQ(parsed.value->atoms.size(), 120'000u);
  EXPECT_EQ(parsed.value->policies.size(), 2u);
  std::vector<int> atoms;
  parsed.value->policies[0].condition.collect_atoms(atoms);
  EXPECT_EQ(atoms, (std::vector<int>{119'999, 7}));
}

TEST(PolicySize, DuplicateAmongManyAtomsNamesTheFirstDeclaration) {
  std::string text = "atoms { x0";
  for (int i = 1; i < 1000; ++i) text += ",\nx" + std::to_string(i);
  text += ",\nx5 }";
  auto parsed = parse_policy_text(text, "t.policy");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.diagnostics[0].code, std::string(codes::kPolicyDuplicate));
  EXPECT_EQ(parsed.diagnostics[0].message, "'x5' is already declared (line 6)");
  EXPECT_EQ(parsed.diagnostics[0].location.line, 1001);
}

namespace {

const char* kDrlOntology = R"(
ontology { Actor > Robot; DangerousObject > Bomb; }
actions { move }
)";

}  // namespace

TEST(DrlSize, ThousandsOfRulesWithNewClassesImportQuickly) {
  // Each class not in the ontology gets a suggestion computed against every class so far: the
  // edit distance allocated a matrix per candidate and called std::tolower per letter (seconds
  // for 3,000 rules; pdbt check on 5,000 took over 20 s).
  std::string text;
  for (int i = 0; i < 3000; ++i) {
    text += "rule \"R" + std::to_string(i) + "\"\nwhen\n  C" + std::to_string(i) +
            "()\n  $robot : Robot()\n  $action : MoveAction()\nthen\n"
            "  MoveObligationPolicyDecision d = new MoveObligationPolicyDecision($robot, "
            "$action);\n  insert(d);\nend\n";
  }
  auto ontology = parse_policy_text(kDrlOntology, "o.policy");
  ASSERT_TRUE(ontology.ok());
  auto imported = drl::import_text(text, "r.drl", *ontology.value, {});
  ASSERT_TRUE(imported.ok()) << messages(imported.diagnostics);
  EXPECT_EQ(imported.value->set.policies.size(), 3000u);
  const Diagnostic* last = nullptr;
  for (const auto& d : imported.diagnostics) {
    if (d.message.find("class 'C2999'") != std::string::npos) last = &d;
  }
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(last->code, std::string(codes::kDrlAddedToOntology));
  EXPECT_EQ(last->suggestion, "C299");  // the first class one edit away
}

TEST(Suggestions, EditDistanceCountsTranspositionsAsOneEdit) {
  EXPECT_EQ(edit_distance("mvoe", "move"), 1);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(edit_distance("Bomb", "bomb"), 0);
  EXPECT_EQ(closest_name("Boobytarp", {"Bomb", "Boobytrap", "Boobytraps"}), "Boobytrap");
  EXPECT_EQ(closest_name("xyz", {"Bomb", "Boobytrap"}), "");
  EXPECT_EQ(closest_name("bomb", {"Bombs", "BOMB"}), "BOMB");
}
