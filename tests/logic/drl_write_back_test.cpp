// What `pdbt import drl` writes (the imported set with each rule's origin as a comment) parses
// back to the same policies, whatever a rule's name holds: the name is the input's text, and the
// policy language ends a line at "\n", "\r\n" and a lone "\r" alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/policy_writer.hpp"

namespace pdbt::logic::drl {
namespace {

const char* kOntology = "ontology { Robot; Bomb; } actions { move } levels { low < high }";

// Imports `drl` and writes it back as `pdbt import drl` does.
std::string imported_text(const std::string& drl, std::size_t& policies) {
  auto ontology = parse_policy_text(kOntology, "o.policy");
  auto imported = import_text(drl, "r.drl", *ontology.value, {});
  EXPECT_TRUE(imported.ok());
  if (!imported.ok()) return "";
  policies = imported.value->set.policies.size();
  WriteOptions write;
  for (const auto& origin : imported.value->origins)
    write.policy_comments.push_back(origin_comment(origin));
  return write_policy_text(imported.value->set, write);
}

std::string rule_named(const std::string& name) {
  return "rule \"" + name +
         "\"\nwhen\n  Bomb()\nthen\n  insert(new MoveProhibitionPolicyDecision());\nend\n";
}

TEST(DrlWriteBack, ALoneCarriageReturnEndsAStringAsANewlineDoes) {
  auto ontology = parse_policy_text(kOntology, "o.policy");
  auto imported = import_text(rule_named("Stop\rpolicy Injected at high: Bomb -> P move;"), "r.drl",
                              *ontology.value, {});
  ASSERT_FALSE(imported.ok());
  ASSERT_FALSE(imported.diagnostics.empty());
  EXPECT_EQ(imported.diagnostics[0].code, std::string(codes::kDrlSyntax));
  EXPECT_EQ(imported.diagnostics[0].message, "unterminated string");
  EXPECT_EQ(imported.diagnostics[0].location.line, 1);
  EXPECT_EQ(imported.diagnostics[0].location.column, 6);
}

TEST(DrlWriteBack, AnEscapedCarriageReturnInARuleNameCannotAddAPolicyToTheWrittenText) {
  std::size_t policies = 0;
  const std::string text =
      imported_text(rule_named("Stop\\\rpolicy Injected at high: Bomb -> P move;"), policies);
  auto reread = parse_policy_text(text, "imported.policy");
  ASSERT_TRUE(reread.ok()) << text;
  EXPECT_EQ(reread.value->policies.size(), policies) << text;
}

TEST(DrlWriteBack, AnEscapedNewlineInARuleNameStaysInsideItsComment) {
  std::size_t policies = 0;
  const std::string text =
      imported_text(rule_named("Stop\\\npolicy Injected at high: Bomb -> P move;"), policies);
  auto reread = parse_policy_text(text, "imported.policy");
  ASSERT_TRUE(reread.ok()) << text;
  EXPECT_EQ(reread.value->policies.size(), policies) << text;
}

// The first error of importing `drl`, which must fail.
Diagnostic first_error(const std::string& drl) {
  auto ontology = parse_policy_text(kOntology, "o.policy");
  auto imported = import_text(drl, "r.drl", *ontology.value, {});
  EXPECT_FALSE(imported.ok()) << drl;
  for (const auto& d : imported.diagnostics)
    if (d.severity == Severity::Error) return d;
  ADD_FAILURE() << "no error for " << drl;
  return {};
}

void expect_bad_name(const std::string& drl, int line, int column, const std::string& name) {
  const Diagnostic d = first_error(drl);
  EXPECT_EQ(d.code, std::string(codes::kDrlBadName)) << format(d);
  EXPECT_EQ(d.location.line, line) << format(d);
  EXPECT_EQ(d.location.column, column) << format(d);
  EXPECT_NE(d.message.find("'" + name + "'"), std::string::npos) << format(d);
}

TEST(DrlWriteBack, AClassNameThatIsNoPolicyNameIsALocatedError) {
  expect_bad_name("rule \"R\"\nwhen\n  Bomb\xc3\xa9()\nthen\nend\n", 3, 3, "Bomb\xc3\xa9");
}

TEST(DrlWriteBack, AnInvalidUtf8ClassNameIsALocatedError) {
  expect_bad_name("rule\"\"when\n\x8e()then\nend", 2, 1, "\x8e");
}

TEST(DrlWriteBack, AClassNamedLikeAPolicyKeywordIsALocatedError) {
  expect_bad_name("rule \"R\"\nwhen\n  O()\nthen\nend\n", 3, 3, "O");
}

TEST(DrlWriteBack, AMappedClassNameThatIsNoPolicyNameIsALocatedError) {
  auto ontology = parse_policy_text(kOntology, "o.policy");
  ImportOptions options;
  options.mapping.classes["Fire"] = "Large Fire";  // `class Fire "Large Fire"` in a mapping file
  auto imported =
      import_text("rule \"R\"\nwhen\n  Fire()\nthen\nend\n", "r.drl", *ontology.value, options);
  ASSERT_FALSE(imported.ok());
  const auto d = std::find_if(imported.diagnostics.begin(), imported.diagnostics.end(),
                              [](const Diagnostic& x) { return x.severity == Severity::Error; });
  ASSERT_NE(d, imported.diagnostics.end());
  EXPECT_EQ(d->code, std::string(codes::kDrlBadName));
  EXPECT_EQ(d->location.line, 3);
  EXPECT_EQ(d->location.column, 3);
}

TEST(DrlWriteBack, AnAttributeThatIsNoPolicyNameIsALocatedError) {
  expect_bad_name("rule \"R\"\nwhen\n  Bomb(l\xc3\xa4uft)\nthen\nend\n", 3, 8, "Bomb.l\xc3\xa4uft");
}

TEST(DrlWriteBack, TheLowestIntSalienceNamesALevelThatParsesBack) {
  auto ontology = parse_policy_text(kOntology, "o.policy");
  ImportOptions options;
  options.salience_as_levels = true;
  auto imported = import_text(
      "rule \"R\"\n  salience -2147483648\nwhen\n  Bomb()\nthen\n"
      "  insert(new MoveProhibitionPolicyDecision());\nend\n",
      "r.drl", *ontology.value, options);
  ASSERT_TRUE(imported.ok());
  ASSERT_EQ(imported.value->set.levels.size(), 1u);
  EXPECT_EQ(imported.value->set.levels[0].name, "salience_minus2147483648");
  EXPECT_TRUE(parse_policy_text(write_policy_text(imported.value->set), "i.policy").ok());
}

}  // namespace
}  // namespace pdbt::logic::drl
