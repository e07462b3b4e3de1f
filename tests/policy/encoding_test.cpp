// The reusable encoding: status_is agrees with the evaluator in every situation, two policy sets
// share one vocabulary, and minimise() yields prime implicants.
#include <gtest/gtest.h>

#include <random>

#include "pdbt/logic/parser.hpp"
#include "pdbt/policy/encoding.hpp"
#include "random_sets.hpp"

using namespace pdbt;
using logic::ActionStatus;
using policy::Answer;
using policy::Term;

namespace {
logic::PolicySet parse(const std::string& text) {
  auto r = logic::parse_policy_text(text, "t.policy");
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : logic::format(r.diagnostics[0]));
  return r.ok() ? *r.value : logic::PolicySet{};
}

// The conjunction fixing every atom of the vocabulary as in `v` (local = vocabulary order).
Term fix(policy::Solver& s, const policy::Encoding& e, const logic::Valuation& v) {
  std::vector<Term> parts;
  for (std::size_t a = 0; a < v.size(); ++a) {
    Term t = s.atom_term(e.vocabulary_atom(static_cast<int>(a)));
    parts.push_back(v[a] ? t : s.negate(t));
  }
  return s.all_of(parts);
}

constexpr ActionStatus kAll[] = {ActionStatus::Unregulated, ActionStatus::Permitted,
                                 ActionStatus::Obliged, ActionStatus::Forbidden,
                                 ActionStatus::Conflict};
}  // namespace

TEST(Encoding, StatusIsAgreesWithTheEvaluatorInEverySituation) {
  std::mt19937 rng(7);
  policy::Solver s;
  for (int round = 0; round < 60; ++round) {
    reference::RandomSetOptions small;
    small.max_atoms = 5;
    logic::PolicySet set = reference::random_policy_set(rng, small);
    s.reset();
    policy::Encoding e(s, set);
    if (s.check_background() != Answer::Sat) continue;
    logic::Evaluator ev(set);
    for (std::uint32_t bits = 0; bits < (1u << set.atoms.size()); ++bits) {
      logic::Valuation v(set.atoms.size());
      for (std::size_t a = 0; a < v.size(); ++a) v[a] = (bits >> a) & 1u;
      if (!ev.is_situation(v)) continue;
      ASSERT_EQ(s.check(fix(s, e, v)), Answer::Sat);
      logic::Evaluation expected = ev.evaluate(v);
      for (int x = 0; x < static_cast<int>(set.actions.size()); ++x) {
        for (ActionStatus status : kAll) {
          EXPECT_EQ(s.model_value(e.status_is(x, status)),
                    expected.status[static_cast<std::size_t>(x)] == status)
              << "round " << round << " action " << x << " status " << to_string(status);
        }
      }
    }
  }
}

TEST(Encoding, TwoPolicySetsShareAtomsByName) {
  auto old_set = parse("atoms { a, b } actions { move } policy Pa: a -> O move;");
  auto new_set = parse("atoms { b, a, c } actions { move } policy Pa: a & c -> F move;");
  policy::Solver s;
  policy::Encoding old_enc(s, old_set), new_enc(s, new_set);
  EXPECT_EQ(s.atom_count(), 3);
  EXPECT_EQ(old_enc.vocabulary_atom(0), new_enc.vocabulary_atom(1));  // both "a"
  ASSERT_EQ(s.check_background(), Answer::Sat);
  // Where can move's status differ? OLD obliges it exactly when a; NEW forbids it when a & c.
  Term differs = s.negate(s.equivalent(old_enc.status_is(0, ActionStatus::Obliged),
                                       new_enc.status_is(0, ActionStatus::Obliged)));
  ASSERT_EQ(s.check(differs), Answer::Sat);
  auto implicant = s.minimise(s.all_of({old_enc.status_is(0, ActionStatus::Obliged),
                                        new_enc.status_is(0, ActionStatus::Forbidden)}),
                              {{s.atom("a"), true}, {s.atom("b"), false}, {s.atom("c"), true}});
  EXPECT_EQ(implicant.answer, Answer::Unsat);
  EXPECT_EQ(implicant.literals,
            (std::vector<policy::AtomValue>{{s.atom("a"), true}, {s.atom("c"), true}}));
}

TEST(Encoding, MinimiseReportsAStartThatDoesNotImplyTheProperty) {
  auto set = parse("atoms { a, b } actions { move } policy Pa: a & b -> O move;");
  policy::Solver s;
  policy::Encoding e(s, set);
  ASSERT_EQ(s.check_background(), Answer::Sat);
  auto implicant = s.minimise(e.fires(0), {{e.vocabulary_atom(0), true}});
  EXPECT_EQ(implicant.answer, Answer::Sat);
}

TEST(Encoding, RemovingAPolicyChangesOnlyItsStatusTerms) {
  auto set = parse("atoms { a } actions { move } policy Pa: a -> O move; policy Qb: a -> P move;");
  policy::Solver s;
  policy::Encoding e(s, set);
  ASSERT_EQ(s.check_background(), Answer::Sat);
  Term a = s.atom_term(e.vocabulary_atom(0));
  EXPECT_EQ(s.check(s.all_of({a, s.negate(e.status_is(0, ActionStatus::Obliged))})), Answer::Unsat);
  EXPECT_EQ(s.check(s.all_of({a, e.status_is(0, ActionStatus::Permitted, 0)})), Answer::Sat);
  EXPECT_EQ(s.check(s.all_of({a, s.negate(e.status_is(0, ActionStatus::Permitted, 0))})),
            Answer::Unsat);
}
