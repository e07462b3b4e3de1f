// Ontology declarations become atoms and axioms: Sub -> Super, C.a -> C.
#include <gtest/gtest.h>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/parser.hpp"

using namespace pdbt::logic;

namespace {
PolicySet parse_ok(const std::string& text) {
  auto result = parse_policy_text(text, "o.policy");
  EXPECT_TRUE(result.ok()) << (result.diagnostics.empty() ? "" : format(result.diagnostics[0]));
  return result.ok() ? *result.value : PolicySet{};
}
}  // namespace

TEST(Ontology, ClassesAndAttributesAreAtoms) {
  PolicySet set = parse_ok("ontology { Object > Danger; Danger > Bomb, Fire; Bomb.armed; }");
  ASSERT_EQ(set.atoms.size(), 5u);
  EXPECT_EQ(set.atoms[*set.find_atom("Bomb.armed")].kind, AtomKind::Attribute);
  EXPECT_EQ(set.atoms[*set.find_atom("Fire")].kind, AtomKind::Class);
  EXPECT_EQ(set.axioms.size(), 4u);  // Danger->Object, Bomb->Danger, Fire->Danger, Bomb.armed->Bomb
  EXPECT_EQ(set.axioms[1].description, "Bomb -> Danger");
  EXPECT_EQ(set.axioms[3].description, "Bomb.armed -> Bomb");
}

TEST(Ontology, AxiomsMakeSubclassesImplySuperclassesTransitively) {
  PolicySet set = parse_ok("ontology { Object > Danger; Danger > Bomb; Bomb.armed; }");
  Evaluator ev(set);
  auto idx = [&](const char* n) { return static_cast<std::size_t>(*set.find_atom(n)); };
  Valuation v(set.atoms.size(), false);
  v[idx("Bomb.armed")] = true;
  EXPECT_FALSE(ev.is_situation(v));
  v[idx("Bomb")] = v[idx("Danger")] = true;
  EXPECT_FALSE(ev.is_situation(v));  // Object is missing
  v[idx("Object")] = true;
  EXPECT_TRUE(ev.is_situation(v));
}

TEST(Ontology, ClassTreeRecordsSubclassesAndParents) {
  PolicySet set = parse_ok("ontology { Actor > Robot, Human; Door.opened; }");
  ASSERT_EQ(set.classes.size(), 4u);
  EXPECT_EQ(set.classes[0].name, "Actor");
  EXPECT_EQ(set.classes[0].subclasses.size(), 2u);
  EXPECT_EQ(set.classes[1].parent, 0);
  EXPECT_EQ(set.classes[3].name, "Door");
  EXPECT_EQ(set.classes[3].attributes.size(), 1u);
}

TEST(Ontology, RepeatedEdgeAddsNoSecondAxiom) {
  PolicySet set = parse_ok("ontology { A > B; A > B; }");
  EXPECT_EQ(set.axioms.size(), 1u);
}

TEST(Ontology, CycleIsAnError) {
  auto result = parse_policy_text("ontology { A > B; B > C; C > A; }", "o.policy");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.diagnostics[0].code, codes::kPolicyHierarchyCycle);
  EXPECT_NE(result.diagnostics[0].message.find("cycle"), std::string::npos);
  EXPECT_FALSE(parse_policy_text("ontology { A > A; }", "o.policy").ok());
}

TEST(Ontology, ConstraintsRestrictSituations) {
  PolicySet set = parse_ok("atoms { a, b } constraint !(a & b);");
  Evaluator ev(set);
  EXPECT_TRUE(ev.is_situation({true, false}));
  EXPECT_FALSE(ev.is_situation({true, true}));
  EXPECT_EQ(set.constraints[0].text, "!(a & b)");
}
