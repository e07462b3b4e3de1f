// specs/house_search/rules.drl (the thesis's appendix A) read literally over the ontology of
// specs/house_search/policies.policy, and the policy writer's round trip.
#include <gtest/gtest.h>

#include "../house_thesis_policies.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/policy_writer.hpp"

using namespace pdbt::logic;
using namespace pdbt::logic::drl;

namespace {

const std::string kDir = std::string(PDBT_SOURCE_DIR) + "/specs/house_search/";

std::string messages(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) text += format(d) + "\n";
  return text;
}

struct HouseSearch {
  PolicySet ontology;
  Result<Import> imported;
};

HouseSearch load(bool with_mapping) {
  HouseSearch h;
  auto ontology = pdbt::test::parse_house_thesis_policies();
  EXPECT_TRUE(ontology.ok()) << messages(ontology.diagnostics);
  h.ontology = *ontology.value;
  ImportOptions options;
  if (with_mapping) {
    auto mapping = load_mapping_file(kDir + "drools-mapping.txt");
    EXPECT_TRUE(mapping.ok()) << messages(mapping.diagnostics);
    options.mapping = *mapping.value;
  }
  h.imported = import_file_detailed(kDir + "rules.drl", h.ontology, options);
  EXPECT_TRUE(h.imported.ok()) << messages(h.imported.diagnostics);
  return h;
}

// Equivalence of two formulas by brute force over the atoms they mention.
bool equivalent(const Expr& a, const Expr& b, std::size_t atoms) {
  std::vector<int> used;
  a.collect_atoms(used);
  b.collect_atoms(used);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  EXPECT_LE(used.size(), 16u);
  for (std::uint32_t bits = 0; bits < (1u << used.size()); ++bits) {
    std::vector<bool> v(atoms, false);
    for (std::size_t i = 0; i < used.size(); ++i)
      v[static_cast<std::size_t>(used[i])] = (bits >> i) & 1u;
    if (a.evaluate(v) != b.evaluate(v)) return false;
  }
  return true;
}

}  // namespace

TEST(HouseSearchDrl, RulesReadLiterallyWithTheirQuirks) {
  HouseSearch h = load(true);
  ASSERT_TRUE(h.imported.ok());
  const PolicySet& set = h.imported.value->set;
  // rule name, literal condition, head, level
  struct Expected {
    const char* name;
    const char* condition;
    const char* head;
    const char* level;
  };
  const Expected expected[] = {
      {"DangerousImpliesCommunication", "DangerousObject", "O communicate", "safety"},
      {"FireOrBomb", "(LargeFire | Bomb.aboutToExplode) & !Boobytrap", "O move", "safety"},
      {"Boobytrap", "BoobyTrap", "F move & F search & O communicate", "safety"},
      {"ObligateMove", "(operatorDecidedMove | LargeFire | Bomb.aboutToExplode) & !BoobyTrap",
       "O move", "operator"},
      {"ProhibitMove", "(operatorDecidedMove | BoobyTrap) & (!LargeFire | !Bomb.aboutToExplode)",
       "F move", "operator"},
      {"ObligateCommunicate", "operatorDecidedCommunicate | DangerousObject", "O communicate",
       "operator"},
      {"ProhibitCommunicate", "operatorDecidedCommunicate & !DangerousObject", "F communicate",
       "operator"},
      {"ObligateSearch", "operatorDecidedSearch & !BoobyTrap", "O search", "operator"},
      {"ProhibitSearch", "operatorDecidedSearch | BoobyTrap", "F search", "operator"},
  };
  ASSERT_EQ(set.policies.size(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    const Policy& p = set.policies[i];
    EXPECT_EQ(p.name, expected[i].name);
    auto formula = parse_expression(expected[i].condition, set, {"expected", 1, 1});
    ASSERT_TRUE(formula.ok()) << messages(formula.diagnostics);
    EXPECT_TRUE(equivalent(p.condition, *formula.value, set.atoms.size()))
        << p.name << ": " << p.condition.to_string(set.atom_names());
    std::string head;
    for (const auto& l : p.head) head += (head.empty() ? "" : " & ") + to_string(set, l);
    EXPECT_EQ(head, expected[i].head) << p.name;
    EXPECT_EQ(set.levels[static_cast<std::size_t>(p.level)].name, expected[i].level) << p.name;
    EXPECT_EQ(p.location.file, kDir + "rules.drl");
  }
  EXPECT_EQ(set.policies[3].location.line, 56);  // rule "ObligateMove"
  EXPECT_EQ(set.atoms[static_cast<std::size_t>(*set.find_atom("BoobyTrap"))].kind, AtomKind::Class);
}

TEST(HouseSearchDrl, QuirksAreDiagnosedAtTheirDrlLocations) {
  HouseSearch h = load(true);
  ASSERT_TRUE(h.imported.ok());
  auto has = [&](int line, int column, const std::string& part, const std::string& suggestion) {
    for (const auto& d : h.imported.diagnostics) {
      if (d.location.line == line && d.location.column == column &&
          d.message.find(part) != std::string::npos && d.suggestion == suggestion) {
        return true;
      }
    }
    ADD_FAILURE() << line << ":" << column << " " << part << "\n"
                  << messages(h.imported.diagnostics);
    return false;
  };
  has(39, 16, "'BoobyTrap' is not in the ontology", "Boobytrap");
  has(61, 13, "'BoobyTrap' is not in the ontology", "Boobytrap");
  has(48, 41, "'prohibition' is declared twice", "");
  has(58, 24, "no field 'applyToActor'", "appliesToActor");
  has(58, 40, "'$robot' is used before it is bound (at 62:9)", "");
  for (const auto& d : h.imported.diagnostics) EXPECT_NE(d.severity, Severity::Error) << format(d);
}

TEST(HouseSearchDrl, WithoutMappingEveryRuleIsAtTheLowestLevel) {
  HouseSearch h = load(false);
  ASSERT_TRUE(h.imported.ok());
  for (const auto& p : h.imported.value->set.policies) EXPECT_EQ(p.level, 0) << p.name;
}

TEST(PolicyWriter, ImportedRulesReadBackAsTheSameSet) {
  HouseSearch h = load(true);
  ASSERT_TRUE(h.imported.ok());
  const PolicySet& set = h.imported.value->set;
  WriteOptions options;
  for (const auto& o : h.imported.value->origins)
    options.policy_comments.push_back(origin_comment(o));
  options.header_comment = "header\nsecond line";
  std::string text = write_policy_text(set, options);
  EXPECT_NE(text.find("// " + kDir +
                      "rules.drl:56: rule \"ObligateMove\"\npolicy ObligateMove at operator:"),
            std::string::npos)
      << text;
  auto back = parse_policy_text(text, "back.policy");
  ASSERT_TRUE(back.ok()) << messages(back.diagnostics) << text;
  const PolicySet& b = *back.value;
  EXPECT_EQ(b.atom_names().size(), set.atom_names().size());
  EXPECT_EQ(b.action_names(), set.action_names());
  ASSERT_EQ(b.policies.size(), set.policies.size());
  EXPECT_EQ(b.axioms.size(), set.axioms.size());
  for (std::size_t i = 0; i < set.policies.size(); ++i) {
    EXPECT_EQ(b.policies[i].name, set.policies[i].name);
    EXPECT_EQ(b.policies[i].level, set.policies[i].level);
    // Same condition up to atom renumbering: write both with names and compare the texts.
    EXPECT_EQ(b.policies[i].condition.to_string(b.atom_names()),
              set.policies[i].condition.to_string(set.atom_names()));
  }
  for (const auto& a : set.atoms) {
    auto index = b.find_atom(a.name);
    ASSERT_TRUE(index) << a.name;
    EXPECT_EQ(b.atoms[static_cast<std::size_t>(*index)].kind, a.kind) << a.name;
  }
}

TEST(PolicyWriter, WritesConstraintsExclusivesAndParenthesisesImplications) {
  auto parsed = parse_policy_text(
      "ontology { A > B; A.x; C; } atoms { q } actions { m, n }\n"
      "constraint q -> A; exclusive m, n;\npolicy p: (q -> B) -> O m & P !n;",
      "t.policy");
  ASSERT_TRUE(parsed.ok()) << messages(parsed.diagnostics);
  std::string text = write_policy_text(*parsed.value);
  EXPECT_EQ(text.find("levels"), std::string::npos);
  auto back = parse_policy_text(text, "back.policy");
  ASSERT_TRUE(back.ok()) << messages(back.diagnostics) << text;
  EXPECT_EQ(write_policy_text(*back.value), text);
  EXPECT_EQ(back.value->exclusives.size(), 1u);
  EXPECT_EQ(back.value->constraints.size(), 1u);
}

TEST(PolicyWriter, SanitizesNames) {
  EXPECT_EQ(sanitize_name("Obligate Move"), "Obligate_Move");
  EXPECT_EQ(sanitize_name("1st"), "_1st");
  EXPECT_EQ(sanitize_name("O"), "O_");
  EXPECT_EQ(sanitize_name("policy"), "policy_");
  EXPECT_EQ(sanitize_name(""), "_");
}
