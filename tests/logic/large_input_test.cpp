// Large generated policy files resolve in linear time (names are looked up in hash maps).
#include <gtest/gtest.h>

#include <string>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"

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
