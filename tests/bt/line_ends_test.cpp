// Line ends in property formulas: "\n", "\r\n" and a lone "\r" each end a line and a comment.
#include <gtest/gtest.h>

#include "pdbt/bt/property.hpp"
#include "pdbt/logic/parser.hpp"

namespace pdbt::bt {

TEST(FormulaLineEnds, CarriageReturnAloneEndsACommentAndALine) {
  logic::PolicySet policies = *logic::parse_policy_text("atoms { a, b }", "p.policy").value;
  PropertyScope scope;
  scope.policies = &policies;
  // With '\r' only, the comment used to swallow "& c", hiding the unknown atom.
  auto parsed = parse_formula("a // the hazard\r& c", scope, {"m.json", 3, 5});
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.diagnostics[0].location.line, 4);
  EXPECT_EQ(parsed.diagnostics[0].location.column, 3);
  auto crlf = parse_formula("a\r\n\r\n& c", scope, {"m.json", 3, 5});
  ASSERT_FALSE(crlf.ok());
  EXPECT_EQ(crlf.diagnostics[0].location.line, 5);
  EXPECT_EQ(crlf.diagnostics[0].location.column, 3);
}

}  // namespace pdbt::bt
