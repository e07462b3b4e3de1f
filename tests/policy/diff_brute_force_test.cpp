// The semantic diff against brute force over every situation of the union vocabulary
// (logic::Evaluator on both sides), on generated pairs of sets: the verdict, every witness
// (an implicant with the claimed statuses, and prime), and coverage (every differing situation
// extends a reported witness of its action with its statuses).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <random>

#include "diff_reference.hpp"
#include "pdbt/policy/diff.hpp"
#include "pdbt/policy/encoding.hpp"
#include "random_sets.hpp"

using namespace pdbt;
using logic::ActionStatus;
using namespace pdbt::reference;

namespace {

// Returns whether the pair differs somewhere.
bool compare_with_brute_force(const logic::PolicySet& a, const logic::PolicySet& b,
                              policy::Solver& solver, const std::string& context) {
  policy::DiffResult r = policy::diff(a, b, {}, solver);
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
  EXPECT_EQ(r.status, differs ? policy::DiffStatus::Different : policy::DiffStatus::Equivalent)
      << context;
  for (const auto& d : r.differences) {
    EXPECT_EQ(witness_problem(all, d), "") << d.action << context;
    EXPECT_EQ(d.kinds, policy::change_kinds(d.old_status, d.new_status));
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
  policy::Solver solver;
  for (int i = 0; i < 30; ++i) {
    logic::PolicySet set = reference::random_policy_set(rng);
    policy::DiffResult r = policy::diff(set, set, {}, solver);
    ASSERT_FALSE(r.internal_error) << *r.internal_error;
    EXPECT_TRUE(r.differences.empty());
    EXPECT_EQ(r.status, policy::DiffStatus::Equivalent);
  }
}

TEST(DiffBruteForce, EditedSetsMatchEnumeration) {
  std::mt19937 rng(2024);
  reference::RandomSetOptions options;
  options.max_atoms = 8;
  policy::Solver solver;
  int different = 0;
  for (int i = 0; i < 150; ++i) {
    logic::PolicySet a = reference::random_policy_set(rng, options);
    logic::PolicySet b = mutate(a, rng);
    different += compare_with_brute_force(a, b, solver, " (edited pair " + std::to_string(i) + ")");
    if (HasFailure()) return;
  }
  EXPECT_GT(different, 50);  // the edits must matter often, or the test proves little
}

namespace {

// Two actions of one component that share no group (x and z each exclusive with a common y):
// a group of them changes statuses but neither the component nor any policy's description.
std::optional<std::pair<int, int>> chord(const logic::PolicySet& set) {
  auto in = [](const logic::ExclusiveGroup& k, int action) {
    return std::find(k.actions.begin(), k.actions.end(), action) != k.actions.end();
  };
  for (const auto& g : set.exclusives) {
    for (const auto& h : set.exclusives) {
      if (std::none_of(g.actions.begin(), g.actions.end(), [&](int y) { return in(h, y); }))
        continue;
      for (int x : g.actions)
        for (int z : h.actions)
          if (!in(h, x) && !in(g, z)) return std::pair{x, z};
    }
  }
  return std::nullopt;
}

}  // namespace

// The per-edited-policy search assumes both sides share the action's exclusive groups; a new
// group inside a component must send the action to the whole-status search.
TEST(DiffBruteForce, AGroupInsideAComponentMatchesEnumeration) {
  std::mt19937 rng(77);
  reference::RandomSetOptions options;
  options.max_atoms = 7;
  policy::Solver solver;
  int different = 0, pairs = 0;
  for (int tries = 0; pairs < 30 && tries < 3000; ++tries) {
    logic::PolicySet a = reference::random_policy_set(rng, options);
    auto xz = chord(a);
    if (!xz) continue;
    logic::PolicySet b = pairs % 3 == 0 ? a : mutate(a, rng);
    logic::ExclusiveGroup group;
    group.actions = {xz->first, xz->second};
    b.exclusives.push_back(group);
    ++pairs;
    different += compare_with_brute_force(a, b, solver,
                                          " (group-edited pair " + std::to_string(pairs) + ")");
    if (HasFailure()) return;
  }
  EXPECT_EQ(pairs, 30);
  EXPECT_GT(different, 10);
}

TEST(DiffBruteForce, UnrelatedSetsOverAUnionVocabularyMatchEnumeration) {
  std::mt19937 rng(99);
  reference::RandomSetOptions options;
  options.max_atoms = 6;
  policy::Solver solver;
  int different = 0;
  for (int i = 0; i < 100; ++i) {
    logic::PolicySet a = reference::random_policy_set(rng, options);
    logic::PolicySet b = reference::random_policy_set(rng, options);
    different +=
        compare_with_brute_force(a, b, solver, " (unrelated pair " + std::to_string(i) + ")");
    if (HasFailure()) return;
  }
  EXPECT_GT(different, 50);
}
