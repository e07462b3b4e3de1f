// Line ends: "\n", "\r\n" and a lone "\r" each end a line (and a comment) in policy and DRL
// files, and locations count lines so.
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

TEST(PolicyLineEnds, CarriageReturnAloneEndsALineAndItsComment) {
  // With '\r' only, the first comment used to swallow the file: no policy, "consistent".
  const std::string text =
      "atoms { a }\r// two policies\ractions { move }\rpolicy Go: a -> O move;\r"
      "policy Stop: a -> F move;\r";
  auto parsed = parse_policy_text(text, "t.policy");
  ASSERT_TRUE(parsed.ok()) << messages(parsed.diagnostics);
  ASSERT_EQ(parsed.value->policies.size(), 2u);
  EXPECT_EQ(parsed.value->policies[0].location.line, 4);
  EXPECT_EQ(parsed.value->policies[1].location.line, 5);
  EXPECT_EQ(parsed.value->policies[1].location.column, 8);
}

TEST(PolicyLineEnds, CrLfCountsAsOneLineEnd) {
  const std::string text =
      "atoms { a }\r\n# comment\r\nactions { move }\r\npolicy Go: b -> O move;";
  auto parsed = parse_policy_text(text, "t.policy");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.diagnostics[0].code, std::string(codes::kPolicyUnknownName));
  EXPECT_EQ(parsed.diagnostics[0].location.line, 4);
  EXPECT_EQ(parsed.diagnostics[0].location.column, 12);
}

TEST(PolicyLineEnds, MixedLineEndsCountEveryLine) {
  const std::string text = "atoms { a }\n\r\r\nactions { move }\rpolicy Go: a -> O mvoe;";
  auto parsed = parse_policy_text(text, "t.policy");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.diagnostics[0].location.line, 5);  // \n, \r, \r\n, \r
  EXPECT_EQ(parsed.diagnostics[0].location.column, 19);
}

namespace {

const char* kDrlOntology = R"(
ontology { Actor > Robot; DangerousObject > Bomb, LargeFire; }
actions { move }
)";

}  // namespace

TEST(DrlLineEnds, CarriageReturnAloneEndsALineComment) {
  auto ontology = parse_policy_text(kDrlOntology, "o.policy");
  ASSERT_TRUE(ontology.ok());
  std::string text =
      "// rules\rrule \"R\"\rwhen\rBomb()\r$robot : Robot()\r$action : MoveAction()\rthen\r"
      "MoveObligationPolicyDecision d = new MoveObligationPolicyDecision($robot, $action);\r"
      "insert(d);\rend\r";
  auto imported = drl::import_text(text, "r.drl", *ontology.value, {});
  ASSERT_TRUE(imported.ok()) << messages(imported.diagnostics);
  ASSERT_EQ(imported.value->set.policies.size(), 1u);
  EXPECT_EQ(imported.value->set.policies[0].location.line, 2);
}
