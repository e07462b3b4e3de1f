// The semantic diff against brute force over every situation of the union vocabulary
// (logic::Evaluator on both sides), on generated pairs of sets: the verdict, every witness
// (an implicant with the claimed statuses, and prime), and coverage (every differing situation
// extends a reported witness of its action with its statuses).
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "pdbt/checker/diff.hpp"
#include "pdbt/checker/encoding.hpp"
#include "random_sets.hpp"

using namespace pdbt;
using logic::ActionStatus;

namespace {

struct Situation {
  std::map<std::string, bool> values;
  std::map<std::string, std::pair<ActionStatus, ActionStatus>> statuses;  // per union action
};

logic::Valuation local(const logic::PolicySet& set, const std::map<std::string, bool>& values) {
  logic::Valuation v;
  for (const auto& a : set.atoms) v.push_back(values.at(a.name));
  return v;
}

ActionStatus status_of(const logic::PolicySet& set, const logic::Evaluation& e,
                       const std::string& action) {
  auto index = set.find_action(action);
  return index ? e.status[static_cast<std::size_t>(*index)] : ActionStatus::Unregulated;
}

// Every situation of both sides over the union of their atoms, with both statuses per action.
std::vector<Situation> all_situations(const logic::PolicySet& a, const logic::PolicySet& b) {
  std::vector<std::string> atoms = a.atom_names();
  for (const auto& n : b.atom_names()) {
    if (!a.find_atom(n)) atoms.push_back(n);
  }
  std::vector<std::string> actions = a.action_names();
  for (const auto& n : b.action_names()) {
    if (!a.find_action(n)) actions.push_back(n);
  }
  logic::Evaluator ea(a), eb(b);
  std::vector<Situation> out;
  for (std::uint32_t bits = 0; bits < (1u << atoms.size()); ++bits) {
    Situation s;
    for (std::size_t i = 0; i < atoms.size(); ++i) s.values[atoms[i]] = (bits >> i) & 1u;
    logic::Valuation va = local(a, s.values), vb = local(b, s.values);
    if (!ea.is_situation(va) || !eb.is_situation(vb)) continue;
    auto ra = ea.evaluate(va), rb = eb.evaluate(vb);
    for (const auto& x : actions) s.statuses[x] = {status_of(a, ra, x), status_of(b, rb, x)};
    out.push_back(std::move(s));
  }
  return out;
}

bool extends(const Situation& s, const std::vector<checker::DiffLiteral>& witness, int skip = -1) {
  for (std::size_t i = 0; i < witness.size(); ++i) {
    if (static_cast<int>(i) != skip && s.values.at(witness[i].atom) != witness[i].value)
      return false;
  }
  return true;
}

// Empty when the difference is a prime implicant of its status pair, else what is wrong.
std::string witness_problem(const std::vector<Situation>& all, const checker::Difference& d) {
  auto pair = std::pair(d.old_status, d.new_status);
  bool any = false;
  for (const auto& s : all) {
    if (!extends(s, d.witness)) continue;
    any = true;
    if (s.statuses.at(d.action) != pair)
      return "a situation extending the witness has other statuses";
  }
  if (!any) return "no situation extends the witness";
  for (std::size_t i = 0; i < d.witness.size(); ++i) {
    bool droppable = true;
    for (const auto& s : all) {
      if (extends(s, d.witness, static_cast<int>(i)) && s.statuses.at(d.action) != pair) {
        droppable = false;
        break;
      }
    }
    if (droppable) return "literal " + d.witness[i].atom + " can be dropped";
  }
  return "";
}

// Returns whether the pair differs somewhere.
bool compare_with_brute_force(const logic::PolicySet& a, const logic::PolicySet& b,
                              checker::Solver& solver, const std::string& context) {
  checker::DiffResult r = checker::diff(a, b, {}, solver);
  EXPECT_FALSE(r.internal_error) << *r.internal_error << context;
  EXPECT_TRUE(r.complete) << context;
  std::vector<Situation> all = all_situations(a, b);
  EXPECT_EQ(r.no_situation, all.empty()) << context;
  bool differs = false;
  for (const auto& s : all) {
    for (const auto& [action, pair] : s.statuses) {
      if (pair.first == pair.second) continue;
      differs = true;
      bool covered = false;
      for (const auto& d : r.differences) {
        covered |= d.action == action && d.old_status == pair.first &&
                   d.new_status == pair.second && extends(s, d.witness);
      }
      EXPECT_TRUE(covered) << "uncovered difference on " << action << context;
      if (!covered) return true;
    }
  }
  EXPECT_EQ(r.status, differs ? checker::DiffStatus::Different : checker::DiffStatus::Equivalent)
      << context;
  for (const auto& d : r.differences) {
    EXPECT_EQ(witness_problem(all, d), "") << d.action << context;
    EXPECT_EQ(d.kinds, checker::change_kinds(d.old_status, d.new_status));
  }
  return differs;
}

int uniform(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// NEW = OLD with one or two small edits: a condition, a literal's polarity or modality, a level,
// a policy removed.
logic::PolicySet mutate(const logic::PolicySet& old_set, std::mt19937& rng) {
  logic::PolicySet s = old_set;
  int edits = uniform(rng, 1, 2);
  for (int e = 0; e < edits && !s.policies.empty(); ++e) {
    auto& p = s.policies[static_cast<std::size_t>(
        uniform(rng, 0, static_cast<int>(s.policies.size()) - 1))];
    int atoms = static_cast<int>(s.atoms.size());
    switch (uniform(rng, 0, 4)) {
      case 0:
        p.condition =
            logic::Expr::conjunction({p.condition, logic::Expr::atom(uniform(rng, 0, atoms - 1))});
        break;
      case 1:
        p.condition =
            logic::Expr::disjunction({p.condition, logic::Expr::atom(uniform(rng, 0, atoms - 1))});
        break;
      case 2:
        p.head[0].positive = !p.head[0].positive;
        break;
      case 3:
        p.level = uniform(rng, 0, static_cast<int>(s.levels.size()) - 1);
        break;
      default:
        s.policies.erase(s.policies.begin() + (&p - s.policies.data()));
        break;
    }
  }
  return s;
}

}  // namespace

TEST(DiffBruteForce, ASetDiffersFromItselfNowhere) {
  std::mt19937 rng(7);
  checker::Solver solver;
  for (int i = 0; i < 30; ++i) {
    logic::PolicySet set = reference::random_policy_set(rng);
    checker::DiffResult r = checker::diff(set, set, {}, solver);
    ASSERT_FALSE(r.internal_error) << *r.internal_error;
    EXPECT_TRUE(r.differences.empty());
    EXPECT_EQ(r.status, checker::DiffStatus::Equivalent);
  }
}

TEST(DiffBruteForce, EditedSetsMatchEnumeration) {
  std::mt19937 rng(2024);
  reference::RandomSetOptions options;
  options.max_atoms = 8;
  checker::Solver solver;
  int different = 0;
  for (int i = 0; i < 250; ++i) {
    logic::PolicySet a = reference::random_policy_set(rng, options);
    logic::PolicySet b = mutate(a, rng);
    different += compare_with_brute_force(a, b, solver, " (edited pair " + std::to_string(i) + ")");
    if (HasFailure()) return;
  }
  EXPECT_GT(different, 100);  // the edits must matter often, or the test proves little
}

TEST(DiffBruteForce, UnrelatedSetsOverAUnionVocabularyMatchEnumeration) {
  std::mt19937 rng(99);
  reference::RandomSetOptions options;
  options.max_atoms = 6;
  checker::Solver solver;
  int different = 0;
  for (int i = 0; i < 150; ++i) {
    logic::PolicySet a = reference::random_policy_set(rng, options);
    logic::PolicySet b = reference::random_policy_set(rng, options);
    different +=
        compare_with_brute_force(a, b, solver, " (unrelated pair " + std::to_string(i) + ")");
    if (HasFailure()) return;
  }
  EXPECT_GT(different, 100);
}
