// The thesis's formulas (4.1.3, specs/house_search/policies.policy without its battery rule)
// against the literal reading of its Drools rules (appendix A, specs/house_search/rules.drl),
// with the expected differences written out. Every expected region is checked against both concrete
// evaluators over all situations of the atoms the policies mention, and the diff's regions must
// cover exactly the differing situations with the same statuses.
#include <gtest/gtest.h>

#include <sstream>

#include "../house_thesis_policies.hpp"
#include "diff_reference.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/policy/diff.hpp"

using namespace pdbt;
using logic::ActionStatus;

namespace {

const std::string kDir = std::string(PDBT_SOURCE_DIR) + "/specs/house_search/";

struct Expected {
  const char* action;
  const char* witness;  // "atom !atom ..."
  const char* old_status;
  const char* new_status;
};

std::vector<policy::DiffLiteral> parse_witness(const std::string& text) {
  std::vector<policy::DiffLiteral> out;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    bool value = word[0] != '!';
    out.push_back({value ? word : word.substr(1), value, logic::AtomKind::Free});
  }
  return out;
}

policy::Difference expected_difference(const Expected& e) {
  policy::Difference d;
  d.action = e.action;
  d.witness = parse_witness(e.witness);
  for (ActionStatus s : {ActionStatus::Unregulated, ActionStatus::Permitted, ActionStatus::Obliged,
                         ActionStatus::Forbidden, ActionStatus::Conflict}) {
    if (e.old_status == std::string(logic::to_string(s))) d.old_status = s;
    if (e.new_status == std::string(logic::to_string(s))) d.new_status = s;
  }
  return d;
}

logic::PolicySet thesis_formulas() {
  auto set = test::parse_house_thesis_policies();
  EXPECT_TRUE(set.ok());
  return *set.value;
}

logic::PolicySet drl_reading(const std::string& extra_mapping) {
  auto mapping = logic::drl::load_mapping_file(kDir + "drools-mapping.txt");
  EXPECT_TRUE(mapping.ok());
  auto extra = logic::drl::load_mapping_text(extra_mapping, "extra");
  EXPECT_TRUE(extra.ok());
  logic::drl::ImportOptions options;
  options.mapping = *mapping.value;
  for (const auto& [k, v] : extra.value->classes) options.mapping.classes[k] = v;
  for (const auto& [k, v] : extra.value->operator_atoms) options.mapping.operator_atoms[k] = v;
  auto set = logic::drl::import_file(kDir + "rules.drl", thesis_formulas(), options);
  EXPECT_TRUE(set.ok());
  return *set.value;
}

// The atoms some policy of either side mentions, and Object (DangerousObject implies it); every
// other atom is false in the enumeration (no policy reads it, and DangerousObject may hold
// without any subclass).
const std::vector<std::string> kRelevant = {"Object",
                                            "DangerousObject",
                                            "Bomb",
                                            "Bomb.aboutToExplode",
                                            "LargeFire",
                                            "Boobytrap",
                                            "BoobyTrap",
                                            "operatorSaysMove",
                                            "operatorSaysCommunicate",
                                            "operatorSaysSearch",
                                            "operatorDecidedMove",
                                            "operatorDecidedCommunicate",
                                            "operatorDecidedSearch"};

std::string show(const policy::Difference& d) {
  std::string w;
  for (const auto& l : d.witness) w += (l.value ? " " : " !") + l.atom;
  return d.action + ":" + w + ": " + logic::to_string(d.old_status) + " -> " +
         logic::to_string(d.new_status);
}

// Both the expected regions and the reported ones are exact: each is a region with the stated
// statuses, and together they cover exactly the differing situations.
void check_against(const logic::PolicySet& old_set, const logic::PolicySet& new_set,
                   const std::vector<Expected>& expected_table) {
  policy::DiffResult result = policy::diff(old_set, new_set);
  ASSERT_FALSE(result.internal_error) << *result.internal_error;
  ASSERT_TRUE(result.complete);
  EXPECT_EQ(result.status, policy::DiffStatus::Different);
  std::vector<policy::Difference> expected;
  for (const Expected& e : expected_table) expected.push_back(expected_difference(e));

  std::vector<std::string> relevant;
  for (const auto& n : kRelevant) {
    if (old_set.find_atom(n) || new_set.find_atom(n)) relevant.push_back(n);
  }
  auto all = reference::all_situations(old_set, new_set, &relevant);
  for (const auto& d : expected) EXPECT_EQ(reference::witness_problem(all, d), "") << show(d);
  for (const auto& d : result.differences)
    EXPECT_EQ(reference::witness_problem(all, d), "") << show(d);
  auto covered = [&](const std::vector<policy::Difference>& regions, const reference::Situation& s,
                     const std::string& action) {
    auto pair = s.statuses.at(action);
    for (const auto& d : regions) {
      if (d.action == action && std::pair(d.old_status, d.new_status) == pair &&
          reference::extends(s, d.witness)) {
        return true;
      }
    }
    return false;
  };
  for (const auto& s : all) {
    for (const auto& [action, pair] : s.statuses) {
      if (pair.first == pair.second) continue;
      EXPECT_TRUE(covered(expected, s, action))
          << "expected table misses a difference on " << action;
      EXPECT_TRUE(covered(result.differences, s, action))
          << "diff misses a difference on " << action;
    }
  }
}

}  // namespace

// The DRL as written (only the thesis's levels mapped). Three quirks make the differences:
// PolicyDecision matches either polarity (operatorDecidedX, unrelated to operatorSaysX), the
// misspelt class BoobyTrap is a class of its own (not a DangerousObject, not Boobytrap), and the
// PolicyDecision-driven operator rules conflict whenever the operator has decided anything.
TEST(DiffHouseSearch, ThesisFormulasAgainstLiteralDrlReading) {
  const std::vector<Expected> expected = {
      // move: no operator decision and no danger -> the DRL says nothing; the formulas forbid
      {"move", "!Bomb.aboutToExplode !BoobyTrap !LargeFire !operatorDecidedMove !operatorSaysMove",
       "forbidden", "unregulated"},
      {"move",
       "!Bomb.aboutToExplode !BoobyTrap !Boobytrap !LargeFire !operatorDecidedMove "
       "operatorSaysMove",
       "obliged", "unregulated"},
      {"move", "!Bomb.aboutToExplode !BoobyTrap Boobytrap !LargeFire !operatorDecidedMove",
       "forbidden", "unregulated"},
      // move: any operator decision -> ObligateMove and ProhibitMove both fire: conflict
      {"move", "!Bomb.aboutToExplode !BoobyTrap !LargeFire operatorDecidedMove !operatorSaysMove",
       "forbidden", "conflict"},
      {"move",
       "!Bomb.aboutToExplode !BoobyTrap !Boobytrap !LargeFire operatorDecidedMove operatorSaysMove",
       "obliged", "conflict"},
      {"move", "!BoobyTrap Boobytrap !LargeFire operatorDecidedMove", "forbidden", "conflict"},
      {"move", "!Bomb.aboutToExplode !BoobyTrap Boobytrap operatorDecidedMove", "forbidden",
       "conflict"},
      // move: a real Boobytrap does not stop ObligateMove (it tests BoobyTrap) -> obliged
      {"move", "Bomb.aboutToExplode !BoobyTrap Boobytrap !operatorDecidedMove", "forbidden",
       "obliged"},
      {"move", "!BoobyTrap Boobytrap LargeFire !operatorDecidedMove", "forbidden", "obliged"},
      {"move", "Bomb.aboutToExplode !BoobyTrap Boobytrap LargeFire", "forbidden", "obliged"},
      // move: the misspelt BoobyTrap forbids at safety level, clashing with FireOrBomb there
      {"move", "!Bomb.aboutToExplode BoobyTrap !Boobytrap !LargeFire operatorSaysMove", "obliged",
       "forbidden"},
      {"move", "Bomb.aboutToExplode BoobyTrap !Boobytrap", "obliged", "conflict"},
      {"move", "BoobyTrap !Boobytrap LargeFire", "obliged", "conflict"},
      // communicate
      {"communicate",
       "!BoobyTrap !DangerousObject !operatorDecidedCommunicate !operatorSaysCommunicate",
       "forbidden", "unregulated"},
      {"communicate",
       "!BoobyTrap !DangerousObject !operatorDecidedCommunicate operatorSaysCommunicate", "obliged",
       "unregulated"},
      {"communicate",
       "!BoobyTrap !DangerousObject operatorDecidedCommunicate !operatorSaysCommunicate",
       "forbidden", "conflict"},
      {"communicate",
       "!BoobyTrap !DangerousObject operatorDecidedCommunicate operatorSaysCommunicate", "obliged",
       "conflict"},
      {"communicate", "BoobyTrap !DangerousObject !operatorSaysCommunicate", "forbidden",
       "obliged"},
      // search
      {"search", "!BoobyTrap !Boobytrap !operatorDecidedSearch operatorSaysSearch", "obliged",
       "unregulated"},
      {"search", "!BoobyTrap !operatorDecidedSearch !operatorSaysSearch", "forbidden",
       "unregulated"},
      {"search", "!BoobyTrap Boobytrap !operatorDecidedSearch", "forbidden", "unregulated"},
      {"search", "!BoobyTrap operatorDecidedSearch !operatorSaysSearch", "forbidden", "conflict"},
      {"search", "!BoobyTrap !Boobytrap operatorDecidedSearch operatorSaysSearch", "obliged",
       "conflict"},
      {"search", "!BoobyTrap Boobytrap operatorDecidedSearch", "forbidden", "conflict"},
      {"search", "BoobyTrap !Boobytrap operatorSaysSearch", "obliged", "forbidden"},
  };
  check_against(thesis_formulas(), drl_reading(""), expected);
}

// With the class typo repaired and "the operator decided on x" read as "the operator orders x",
// what remains is the polarity quirk alone: the DRL's operator rules both fire on any decision
// (conflict) and neither fires without one (unregulated). The safety rules agree exactly.
TEST(DiffHouseSearch, RepairedNamesLeaveOnlyThePolarityQuirk) {
  const std::vector<Expected> expected = {
      {"move", "!Bomb.aboutToExplode !Boobytrap !LargeFire !operatorSaysMove", "forbidden",
       "unregulated"},
      {"move", "!Bomb.aboutToExplode !Boobytrap !LargeFire operatorSaysMove", "obliged",
       "conflict"},
      {"communicate", "!DangerousObject !operatorSaysCommunicate", "forbidden", "unregulated"},
      {"communicate", "!DangerousObject operatorSaysCommunicate", "obliged", "conflict"},
      {"search", "!Boobytrap operatorSaysSearch", "obliged", "conflict"},
      {"search", "!Boobytrap !operatorSaysSearch", "forbidden", "unregulated"},
  };
  logic::PolicySet repaired = drl_reading(
      "class BoobyTrap Boobytrap\noperator move operatorSaysMove\n"
      "operator communicate operatorSaysCommunicate\noperator search operatorSaysSearch\n");
  check_against(thesis_formulas(), repaired, expected);
  // Here every region is forced (one prime implicant each), so the output is exactly the table.
  policy::DiffResult result = policy::diff(thesis_formulas(), repaired);
  ASSERT_EQ(result.differences.size(), expected.size());
  for (const auto& e : expected) {
    policy::Difference want = expected_difference(e);
    bool found = false;
    for (const auto& d : result.differences) {
      std::vector<std::pair<std::string, bool>> a, b;
      for (const auto& l : d.witness) a.emplace_back(l.atom, l.value);
      for (const auto& l : want.witness) b.emplace_back(l.atom, l.value);
      found |= d.action == want.action && a == b && d.old_status == want.old_status &&
               d.new_status == want.new_status;
    }
    EXPECT_TRUE(found) << show(want);
  }
}

TEST(DiffHouseSearch, ASetAgainstItselfIsEquivalentAndTheDrlAgainstItselfToo) {
  logic::PolicySet formulas = thesis_formulas();
  policy::DiffResult same = policy::diff(formulas, formulas);
  EXPECT_EQ(same.status, policy::DiffStatus::Equivalent);
  EXPECT_TRUE(same.differences.empty());
  logic::PolicySet drl = drl_reading("");
  EXPECT_EQ(policy::diff(drl, drl).status, policy::DiffStatus::Equivalent);
}

TEST(DiffHouseSearch, OneSidedNamesAreListed) {
  policy::DiffResult result = policy::diff(thesis_formulas(), drl_reading(""));
  EXPECT_TRUE(result.only_old.atoms.empty());
  EXPECT_EQ(result.only_new.atoms,
            (std::vector<std::string>{"BoobyTrap", "operatorDecidedMove",
                                      "operatorDecidedCommunicate", "operatorDecidedSearch"}));
  EXPECT_TRUE(result.only_old.actions.empty());
  EXPECT_TRUE(result.only_new.actions.empty());
}
