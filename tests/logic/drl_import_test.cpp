// Drools import: the DRL subset, the literal reading, the mapping and every diagnostic
// (docs/drools-import.md).
#include <gtest/gtest.h>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"

using namespace pdbt::logic;
using namespace pdbt::logic::drl;

namespace {

const char* kOntology = R"(
ontology {
  Actor > Robot, Human;
  DangerousObject > Bomb, LargeFire, Boobytrap;
  Bomb.aboutToExplode;
}
actions { move, communicate, search }
levels { operator < safety }
)";

PolicySet ontology() {
  auto parsed = parse_policy_text(kOntology, "o.policy");
  EXPECT_TRUE(parsed.ok());
  return *parsed.value;
}

std::string messages(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) text += format(d) + "\n";
  return text;
}

Import import_ok(const std::string& drl, const ImportOptions& options = {}) {
  auto result = import_text(drl, "r.drl", ontology(), options);
  EXPECT_TRUE(result.ok()) << messages(result.diagnostics);
  return result.ok() ? *result.value : Import{};
}

std::vector<Diagnostic> diagnostics_of(const std::string& drl, const ImportOptions& options = {}) {
  return import_text(drl, "r.drl", ontology(), options).diagnostics;
}

// The diagnostic whose message contains `part`; fails the test when there is none.
Diagnostic find(const std::vector<Diagnostic>& diagnostics, const std::string& part) {
  for (const auto& d : diagnostics) {
    if (d.message.find(part) != std::string::npos) return d;
  }
  ADD_FAILURE() << "no diagnostic containing '" << part << "' in:\n" << messages(diagnostics);
  return {};
}

// Two formulas over the atoms of `set` agree on every valuation (brute force).
bool equivalent(const PolicySet& set, const Expr& a, const Expr& b) {
  std::size_t n = set.atoms.size();
  EXPECT_LE(n, 20u);
  for (std::uint32_t bits = 0; bits < (1u << n); ++bits) {
    std::vector<bool> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = (bits >> i) & 1u;
    if (a.evaluate(v) != b.evaluate(v)) return false;
  }
  return true;
}

void expect_condition(const PolicySet& set, const std::string& policy, const std::string& formula) {
  auto index = set.find_policy(policy);
  ASSERT_TRUE(index) << policy;
  auto expected = parse_expression(formula, set, {"expected", 1, 1});
  ASSERT_TRUE(expected.ok()) << messages(expected.diagnostics);
  const Expr& actual = set.policies[*index].condition;
  EXPECT_TRUE(equivalent(set, actual, *expected.value))
      << policy << ": got " << actual.to_string(set.atom_names()) << ", expected " << formula;
}

std::string rule(const std::string& when, const std::string& then, const std::string& name = "R") {
  return "rule \"" + name + "\"\nwhen\n" + when + "\nthen\n" + then + "\nend\n";
}

const char* kObligeMove =
    "MoveObligationPolicyDecision d = new MoveObligationPolicyDecision($robot, $action);\n"
    "insert(d);";
const char* kBindMove = "$robot : Robot()\n$action : MoveAction()";

}  // namespace

TEST(DrlImport, PatternIsClassAtomAndFieldIsAttributeAtom) {
  Import imp = import_ok(
      rule("exists Bomb(aboutToExplode)\nLargeFire()\n" + std::string(kBindMove), kObligeMove));
  ASSERT_EQ(imp.set.policies.size(), 1u);
  expect_condition(imp.set, "R", "Bomb.aboutToExplode & LargeFire");
  const auto& head = imp.set.policies[0].head;
  ASSERT_EQ(head.size(), 1u);
  EXPECT_EQ(to_string(imp.set, head[0]), "O move");
  EXPECT_EQ(imp.set.policies[0].location.file, "r.drl");
  EXPECT_EQ(imp.set.policies[0].location.line, 1);
  EXPECT_EQ(imp.origins[0].rule_name, "R");
}

TEST(DrlImport, NotAOrNotBIsReadLiterally) {
  Import imp = import_ok(
      rule("not LargeFire() or not Bomb(aboutToExplode)\n" + std::string(kBindMove), kObligeMove));
  expect_condition(imp.set, "R", "!LargeFire | !Bomb.aboutToExplode");
  Import grouped = import_ok(
      rule("not (LargeFire() or Bomb(aboutToExplode))\n" + std::string(kBindMove), kObligeMove));
  expect_condition(grouped.set, "R", "!(LargeFire | Bomb.aboutToExplode)");
}

TEST(DrlImport, AndBindsTighterThanOrAndTopLevelElementsAreConjoined) {
  Import imp = import_ok(
      rule("Bomb() or LargeFire() and Boobytrap()\nnot Human()\n" + std::string(kBindMove),
           kObligeMove));
  expect_condition(imp.set, "R", "(Bomb | (LargeFire & Boobytrap)) & !Human");
  Import symbols = import_ok(
      rule("(Bomb() || LargeFire()) && Boobytrap()\n" + std::string(kBindMove), kObligeMove));
  expect_condition(symbols.set, "R", "(Bomb | LargeFire) & Boobytrap");
  Import prefix =
      import_ok(rule("(or Bomb() LargeFire())\n" + std::string(kBindMove), kObligeMove));
  expect_condition(prefix.set, "R", "Bomb | LargeFire");
}

TEST(DrlImport, BooleanFieldTestsOfBothPolarities) {
  Import imp =
      import_ok(rule("Bomb(aboutToExplode == false)\n" + std::string(kBindMove), kObligeMove, "A") +
                rule("Bomb(!aboutToExplode)\n" + std::string(kBindMove), kObligeMove, "B") +
                rule("Bomb(aboutToExplode != false)\n" + std::string(kBindMove), kObligeMove, "C"));
  expect_condition(imp.set, "A", "Bomb & !Bomb.aboutToExplode");
  expect_condition(imp.set, "B", "Bomb & !Bomb.aboutToExplode");
  expect_condition(imp.set, "C", "Bomb.aboutToExplode");
}

TEST(DrlImport, OperatorDecisionIsOneAtomPerActionWhateverItsPolarity) {
  std::string when = "PolicyDecision(appliesToActor == $robot, appliesToAction == $action)\n";
  Import imp = import_ok(
      rule(when + kBindMove, kObligeMove, "Oblige") +
      rule(when + kBindMove,
           "MoveProhibitionPolicyDecision p = new MoveProhibitionPolicyDecision($robot, $action);"
           "\ninsert(p);",
           "Prohibit"));
  auto atom = imp.set.find_atom("operatorDecidedMove");
  ASSERT_TRUE(atom);
  EXPECT_EQ(imp.set.atoms[*atom].kind, AtomKind::Free);
  expect_condition(imp.set, "Oblige", "operatorDecidedMove");
  expect_condition(imp.set, "Prohibit", "operatorDecidedMove");
  EXPECT_EQ(to_string(imp.set, imp.set.policies[1].head[0]), "F move");
}

TEST(DrlImport, MappingNamesTheOperatorAtomAndRepairsAClass) {
  auto mapping = load_mapping_text("class BoobyTrap Boobytrap\noperator move orderMove\n", "m.txt");
  ASSERT_TRUE(mapping.ok()) << messages(mapping.diagnostics);
  ImportOptions options;
  options.mapping = *mapping.value;
  Import imp =
      import_ok(rule("PolicyDecision(appliesToActor == $robot, appliesToAction == $action)\n"
                     "not BoobyTrap()\n" +
                         std::string(kBindMove),
                     kObligeMove),
                options);
  expect_condition(imp.set, "R", "orderMove & !Boobytrap");
  EXPECT_FALSE(imp.set.find_atom("BoobyTrap"));
}

TEST(DrlImport, UnknownClassBecomesItsOwnClassWithWarningAndSuggestionAtEveryUse) {
  std::string drl = rule("exists BoobyTrap()\n" + std::string(kBindMove), kObligeMove, "A") +
                    rule("not BoobyTrap()\n" + std::string(kBindMove), kObligeMove, "B");
  auto result = import_text(drl, "r.drl", ontology(), {});
  ASSERT_TRUE(result.ok()) << messages(result.diagnostics);
  auto atom = result.value->set.find_atom("BoobyTrap");
  ASSERT_TRUE(atom);
  EXPECT_EQ(result.value->set.atoms[*atom].kind, AtomKind::Class);
  int warnings = 0;
  for (const auto& d : result.diagnostics) {
    if (d.message.find("'BoobyTrap' is not in the ontology") == std::string::npos) continue;
    ++warnings;
    EXPECT_EQ(d.severity, Severity::Warning);
    EXPECT_EQ(d.suggestion, "Boobytrap");
  }
  EXPECT_EQ(warnings, 2);
  Diagnostic first = find(result.diagnostics, "imported as a new class");
  EXPECT_EQ(first.location.line, 3);
  EXPECT_EQ(first.location.column, 8);
}

TEST(DrlImport, UnknownClassIsAnErrorWhenStrict) {
  ImportOptions options;
  options.unknown_class_is_error = true;
  auto result = import_text(rule("BoobyTrap()\n" + std::string(kBindMove), kObligeMove), "r.drl",
                            ontology(), options);
  EXPECT_FALSE(result.ok());
  Diagnostic d = find(result.diagnostics, "'BoobyTrap' is not in the ontology");
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_EQ(d.suggestion, "Boobytrap");
}

TEST(DrlImport, UnknownAttributeIsAddedWithItsAxiom) {
  Import imp = import_ok(rule("Bomb(defused)\n" + std::string(kBindMove), kObligeMove));
  auto atom = imp.set.find_atom("Bomb.defused");
  ASSERT_TRUE(atom);
  EXPECT_EQ(imp.set.atoms[*atom].kind, AtomKind::Attribute);
  bool axiom = false;
  std::string all;
  for (const auto& a : imp.set.axioms) {
    axiom |= a.description == "Bomb.defused -> Bomb";
    all += a.description + "; ";
  }
  EXPECT_TRUE(axiom) << all;
}

TEST(DrlImport, FieldNameTypoOfPolicyDecisionIsSuggested) {
  auto d = diagnostics_of(rule(
      "PolicyDecision(applyToActor == $robot, applyToAction == $action)\n" + std::string(kBindMove),
      kObligeMove));
  Diagnostic typo = find(d, "no field 'applyToAction'");
  EXPECT_EQ(typo.suggestion, "appliesToAction");
  EXPECT_EQ(typo.location.line, 3);
  EXPECT_EQ(typo.location.column, 40);
}

TEST(DrlImport, VariableUsedBeforeItIsBound) {
  auto d =
      diagnostics_of(rule("PolicyDecision(appliesToActor == $robot, appliesToAction == $action)\n" +
                              std::string(kBindMove),
                          kObligeMove));
  Diagnostic robot = find(d, "'$robot' is used before it is bound (at 4:1)");
  EXPECT_EQ(robot.severity, Severity::Warning);
  EXPECT_EQ(robot.location.line, 3);
  EXPECT_EQ(robot.location.column, 34);
}

TEST(DrlImport, VariableNeverBound) {
  auto d = diagnostics_of(rule("Bomb()\n$action : MoveAction()", kObligeMove));
  EXPECT_EQ(find(d, "'$robot' is never bound").location.line, 6);
}

TEST(DrlImport, VariableDeclaredTwiceInOneConsequence) {
  Import imp = import_ok(
      rule("Boobytrap()\n$robot : Robot()\n$a1 : MoveAction()\n$a2 : SearchAction()",
           "MoveProhibitionPolicyDecision p = new MoveProhibitionPolicyDecision($robot, $a1);\n"
           "insert(p);\n"
           "SearchProhibitionPolicyDecision p = new SearchProhibitionPolicyDecision($robot, $a2);\n"
           "insert(p);"));
  ASSERT_EQ(imp.set.policies.size(), 1u);
  const auto& head = imp.set.policies[0].head;
  ASSERT_EQ(head.size(), 2u);
  EXPECT_EQ(to_string(imp.set, head[0]), "F move");
  EXPECT_EQ(to_string(imp.set, head[1]), "F search");
  auto d = diagnostics_of(
      rule("Boobytrap()\n$robot : Robot()\n$a1 : MoveAction()\n$a2 : SearchAction()",
           "MoveProhibitionPolicyDecision p = new MoveProhibitionPolicyDecision($robot, $a1);\n"
           "insert(p);\n"
           "SearchProhibitionPolicyDecision p = new SearchProhibitionPolicyDecision($robot, $a2);\n"
           "insert(p);"));
  Diagnostic twice = find(d, "'p' is declared twice in this consequence (first at 8:31)");
  EXPECT_EQ(twice.location.line, 10);
  EXPECT_EQ(twice.location.column, 33);
}

TEST(DrlImport, RuleThatInsertsNothingIsReportedAndSkipped) {
  std::string drl = rule("Bomb()", "System.out.println(\"bomb\");", "Talk") +
                    rule("Bomb()\n" + std::string(kBindMove), kObligeMove, "Move");
  auto result = import_text(drl, "r.drl", ontology(), {});
  ASSERT_TRUE(result.ok()) << messages(result.diagnostics);
  ASSERT_EQ(result.value->set.policies.size(), 1u);
  EXPECT_EQ(result.value->set.policies[0].name, "Move");
  EXPECT_EQ(find(result.diagnostics, "\"Talk\" inserts no policy decision").location.line, 1);
}

TEST(DrlImport, OtherJavaIsNotUnderstoodWithItsLocationAndTheRuleStillImports) {
  std::string drl = rule("Bomb()\n" + std::string(kBindMove),
                         "System.out.println(\"moving\");\n"
                         "insert(new MoveObligationPolicyDecision($robot, $action));\n"
                         "modify($robot) { setBusy(true) };");
  auto result = import_text(drl, "r.drl", ontology(), {});
  ASSERT_TRUE(result.ok()) << messages(result.diagnostics);
  ASSERT_EQ(result.value->set.policies.size(), 1u);
  EXPECT_EQ(to_string(result.value->set, result.value->set.policies[0].head[0]), "O move");
  Diagnostic println = find(result.diagnostics, "not understood: 'System.out.println(\"moving\")'");
  EXPECT_EQ(println.location.line, 7);
  EXPECT_EQ(println.location.column, 1);
  EXPECT_EQ(find(result.diagnostics, "not understood: 'modify").location.line, 9);
}

TEST(DrlImport, InsertingAFactThatIsNoDecisionIsNotUnderstood) {
  auto d = diagnostics_of(rule("Bomb()\n" + std::string(kBindMove),
                               std::string(kObligeMove) + "\ninsert(new Alarm($robot));"));
  EXPECT_EQ(find(d, "inserts a 'Alarm', which is not a policy decision").location.line, 9);
}

TEST(DrlImport, PermissionDecisionAndUnknownActionAreMapped) {
  auto result = import_text(rule("Bomb()\n$robot : Robot()\n$a : FleeAction()",
                                 "insert(new FleePermissionPolicyDecision($robot, $a));"),
                            "r.drl", ontology(), {});
  ASSERT_TRUE(result.ok()) << messages(result.diagnostics);
  const PolicySet& set = result.value->set;
  ASSERT_TRUE(set.find_action("flee"));
  EXPECT_EQ(to_string(set, set.policies[0].head[0]), "P flee");
  EXPECT_NE(find(result.diagnostics, "action 'flee'").severity, Severity::Error);
}

TEST(DrlImport, SalienceIsIgnoredUnlessAskedForAsLevels) {
  std::string drl = "rule \"Low\" salience -5\nwhen\nBomb()\n" + std::string(kBindMove) +
                    "\nthen\n" + kObligeMove + "\nend\n" +
                    "rule \"High\"\n salience 10 no-loop\nwhen\nLargeFire()\n" + kBindMove +
                    "\nthen\n" + kObligeMove + "\nend\n" +
                    rule("Human()\n" + std::string(kBindMove), kObligeMove, "Plain");
  auto plain = import_text(drl, "r.drl", ontology(), {});
  ASSERT_TRUE(plain.ok()) << messages(plain.diagnostics);
  for (const auto& p : plain.value->set.policies) EXPECT_EQ(p.level, 0);
  EXPECT_EQ(find(plain.diagnostics, "salience is ignored").severity, Severity::Note);

  ImportOptions options;
  options.salience_as_levels = true;
  Import levels = import_ok(drl, options);
  ASSERT_EQ(levels.set.levels.size(), 3u);
  EXPECT_EQ(levels.set.levels[0].name, "salience_minus5");
  EXPECT_EQ(levels.set.levels[1].name, "salience_0");
  EXPECT_EQ(levels.set.levels[2].name, "salience_10");
  EXPECT_EQ(levels.set.policies[0].level, 0);
  EXPECT_EQ(levels.set.policies[1].level, 2);
  EXPECT_EQ(levels.set.policies[2].level, 1);
}

TEST(DrlImport, MappedRuleLevels) {
  auto mapping = load_mapping_text("level \"R\" safety\nlevel Missing operator\n", "m.txt");
  ASSERT_TRUE(mapping.ok());
  ImportOptions options;
  options.mapping = *mapping.value;
  auto result = import_text(rule("Bomb()\n" + std::string(kBindMove), kObligeMove), "r.drl",
                            ontology(), options);
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result.value->set.policies[0].level, 1);
  find(result.diagnostics, "rule \"Missing\"");

  auto bad = load_mapping_text("level R top\n", "m.txt");
  options.mapping = *bad.value;
  auto error = import_text(rule("Bomb()\n" + std::string(kBindMove), kObligeMove), "r.drl",
                           ontology(), options);
  EXPECT_FALSE(error.ok());
  find(error.diagnostics, "level 'top', which the ontology does not declare");
}

TEST(DrlImport, PackageImportsAttributesAndCommentsAreKeptOrSkipped) {
  std::string drl = "package house.search;\nimport nl.tno.Robot\n// a comment\n/* block\n*/\n" +
                    std::string("rule Named agenda-group \"g\"\nwhen\nBomb()\n") + kBindMove +
                    "\nthen\n" + kObligeMove + "\nend\n";
  auto result = import_text(drl, "r.drl", ontology(), {});
  ASSERT_TRUE(result.ok()) << messages(result.diagnostics);
  EXPECT_EQ(result.value->package, "house.search");
  ASSERT_EQ(result.value->imports.size(), 1u);
  EXPECT_EQ(result.value->imports[0], "nl.tno.Robot");
  EXPECT_EQ(result.value->set.policies[0].name, "Named");
  EXPECT_EQ(find(result.diagnostics, "'agenda-group' ignored").location.line, 6);
}

TEST(DrlImport, OntologyPoliciesAreDroppedAndItsVocabularyKept) {
  auto with_policies = parse_policy_text(std::string(kOntology) + "policy X: Bomb -> O move;", "o");
  ASSERT_TRUE(with_policies.ok());
  auto result = import_text(rule("Bomb()\n" + std::string(kBindMove), kObligeMove), "r.drl",
                            *with_policies.value, {});
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result.value->set.policies.size(), 1u);
  EXPECT_EQ(result.value->set.policies[0].name, "R");
  EXPECT_EQ(result.value->set.levels.size(), 2u);
  EXPECT_EQ(result.value->set.file, "r.drl");
}

TEST(DrlSyntax, ErrorsAreLocated) {
  struct Case {
    std::string drl;
    std::string message;
    int line;
    int column;
  };
  const Case cases[] = {
      {"rule \"R\" when Bomb() then", "has no 'end'", 1, 1},
      {"rule \"R\" when Bomb()", "has no 'then'", 1, 1},
      {"rule \"R\" when Bomb( then end", "unbalanced parenthesis", 1, 19},
      {"rule \"R\" when\n  Bomb) then end", "expected '(' after the pattern class Bomb", 2, 7},
      {"rule \"R\" when\n  $b : then end", "expected a pattern", 2, 8},
      {"rule \"R\" when\n  Bomb() from $list then end", "'from' is not in the supported", 2, 10},
      {"rule \"R\" when accumulate(Bomb()) then end", "'accumulate' is not in the supported", 1,
       15},
      {"rule \"R\" when Bomb() then \"open", "unterminated string", 1, 27},
      {"/* open", "unterminated comment", 1, 1},
      {"when", "expected 'rule'", 1, 1},
      {"rule \"R\" when Bomb() ~ then end", "expected a pattern", 1, 22},
      {"rule \"R\" when Bomb() # then end", "unexpected character '#'", 1, 22},
  };
  for (const Case& c : cases) {
    auto result = import_text(c.drl, "r.drl", ontology(), {});
    EXPECT_FALSE(result.ok()) << c.drl;
    Diagnostic d = find(result.diagnostics, c.message);
    EXPECT_EQ(d.severity, Severity::Error) << c.drl;
    EXPECT_EQ(d.code, codes::kDrlSyntax) << c.drl;
    EXPECT_EQ(d.location.line, c.line) << c.drl << ": " << format(d);
    EXPECT_EQ(d.location.column, c.column) << c.drl << ": " << format(d);
  }
}

TEST(DrlMapping, EntriesOverrideDefaults) {
  auto m = load_mapping_text(
      "# comment\naction GoAction move   # trailing\ndecision StopDecision F move\n"
      "decision MayTalk P !communicate\nsubject Human\n"
      "decision-pattern Order actor action\noperator-prefix said\n",
      "m.txt");
  ASSERT_TRUE(m.ok()) << messages(m.diagnostics);
  EXPECT_EQ(m.value->action_classes.at("GoAction"), "move");
  EXPECT_EQ(m.value->decision_classes.at("StopDecision").positive, false);
  EXPECT_EQ(m.value->decision_classes.at("MayTalk").modality, Modality::Permission);
  EXPECT_EQ(m.value->decision_classes.at("MayTalk").positive, false);
  EXPECT_TRUE(m.value->subject_classes.count("Human"));
  EXPECT_TRUE(m.value->subject_classes.count("Robot"));
  EXPECT_EQ(m.value->decision_pattern, "Order");
  EXPECT_EQ(m.value->operator_atom_prefix, "said");

  ImportOptions options;
  options.mapping = *m.value;
  Import imp = import_ok(rule("Order(actor == $h, action == $g)\n$h : Human()\n$g : GoAction()",
                              "insert(new StopDecision($h, $g));"),
                         options);
  expect_condition(imp.set, "R", "saidMove");
  EXPECT_EQ(to_string(imp.set, imp.set.policies[0].head[0]), "F move");
}

TEST(DrlMapping, ErrorsAreLocatedWithSuggestions) {
  auto unknown = load_mapping_text("\n  clas A B\n", "m.txt");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.diagnostics[0].location.line, 2);
  EXPECT_EQ(unknown.diagnostics[0].location.column, 3);
  EXPECT_EQ(unknown.diagnostics[0].suggestion, "class");
  auto arity = load_mapping_text("class A\n", "m.txt");
  ASSERT_FALSE(arity.ok());
  EXPECT_NE(arity.diagnostics[0].message.find("takes 2 argument(s)"), std::string::npos);
  auto deon = load_mapping_text("decision X Q move\n", "m.txt");
  ASSERT_FALSE(deon.ok());
  EXPECT_EQ(deon.diagnostics[0].location.column, 12);
  auto quote = load_mapping_text("level \"open safety\n", "m.txt");
  ASSERT_FALSE(quote.ok());
  EXPECT_FALSE(load_mapping_file("/nonexistent/m.txt").ok());
}

TEST(DrlLoad, DispatchesOnTheExtension) {
  EXPECT_TRUE(is_drl_path("a/rules.DRL"));
  EXPECT_FALSE(is_drl_path("a/rules.policy"));
  auto missing_ontology =
      load_policies(std::string(PDBT_SOURCE_DIR) + "/specs/house_search/rules.drl", "", {});
  EXPECT_FALSE(missing_ontology.ok());
  find(missing_ontology.diagnostics, "needs an ontology");
}
