// Vacuous, shadowed and redundant policies. A vacuous policy is reported as vacuous only (it is
// trivially shadowed and redundant too); shadowed and redundant may both apply.
#include <optional>

#include "findings_evidence.hpp"
#include "policy_key.hpp"

namespace pdbt::policy::detail {

namespace {
using logic::ActionStatus;

constexpr ActionStatus kStatuses[] = {ActionStatus::Unregulated, ActionStatus::Permitted,
                                      ActionStatus::Obliged, ActionStatus::Forbidden,
                                      ActionStatus::Conflict};

const std::string& name_of(const Run& run, int p) {
  return run.set.policies[static_cast<std::size_t>(p)].name;
}

// The terms of a question about p may leave out what cannot fire together with p (every
// question here assumes p fires): that keeps them the size of p's neighbourhood, not its actions'.
PolicyScope scope_of(Compatibility& compat, int p, int removed = -1) {
  if (!compat.focus({p})) return {removed, {}};
  return {removed, [&compat](int q) { return compat.may_fire(q); }};
}

bool is_shadowed(Run& run, Compatibility& compat, int p) {
  const auto& policy = run.set.policies[static_cast<std::size_t>(p)];
  PolicyScope scope = scope_of(compat, p);
  std::vector<Term> escapes;
  for (std::size_t i = 0; i < policy.head.size(); ++i) {
    const auto& lit = policy.head[i];
    if (run.encoding.potential_defeaters(lit.action, kind_of(lit), policy.level).empty())
      return false;
    escapes.push_back(run.solver.negate(run.encoding.defeater(p, static_cast<int>(i), scope)));
  }
  Answer answer =
      run.solver.check(run.solver.all_of({run.encoding.fires(p), run.solver.any_of(escapes)}));
  run.note(answer);
  return answer == Answer::Unsat;
}

bool is_redundant(Run& run, Compatibility& compat, int p) {
  Solver& s = run.solver;
  PolicyScope with = scope_of(compat, p), without = scope_of(compat, p, p);
  std::vector<Term> differs;
  for (int z : affected_actions(run, p)) {
    for (ActionStatus status : kStatuses) {
      differs.push_back(s.all_of({run.encoding.status_is(z, status, with),
                                  s.negate(run.encoding.status_is(z, status, without))}));
    }
  }
  Answer answer = s.check(s.all_of({run.encoding.fires(p), s.any_of(differs)}));
  run.note(answer);
  return answer == Answer::Unsat;
}

void add(Run& run, Finding::Kind kind, int p, std::string message) {
  run.result.findings.push_back({kind, p, std::move(message)});
}

// What the findings pass decided about one policy, to be copied to the policies like it.
struct Outcome {
  bool decided = false;  // the vacuity question was answered
  bool vacuous = false, shadowed = false, redundant = false;
};

void report(Run& run, int p, const Outcome& o) {
  const std::string& name = name_of(run, p);
  if (o.vacuous) {
    add(run, Finding::Kind::Vacuous, p,
        name +
            " never fires: its condition is false in every situation the axioms and "
            "constraints allow");
    return;
  }
  if (o.shadowed) {
    add(run, Finding::Kind::Shadowed, p,
        name +
            " is always overridden: wherever it fires, a higher-level policy defeats each of its "
            "literals");
  }
  if (o.redundant) {
    add(run, Finding::Kind::Redundant, p,
        name + " is redundant: removing it changes no action's effective status in any situation");
  }
}

// The findings of a policy with no earlier policy like it. `twins`: another policy like it
// exists, so it is redundant unless vacuous (removing it leaves its twin to do the same).
std::optional<Outcome> decide(Run& run, Compatibility& compat, Evidence& evidence, int p,
                              bool twins) {
  const auto i = static_cast<std::size_t>(p);
  Outcome o;
  if (!evidence.fires[i]) {
    Answer answer = run.solver.check(run.encoding.fires(p));
    run.note(answer);
    if (answer == Answer::Sat) evidence.examine_model(run);
    if (answer == Answer::Unknown) return o;  // no claim either way
    if (answer == Answer::Unsat) {
      o.decided = o.vacuous = true;
      return o;
    }
    if (!evidence.fires[i]) {
      run.fail("internal error: the solver's model does not fire " + name_of(run, p));
      return std::nullopt;
    }
  }
  o.decided = true;
  o.shadowed = !evidence.not_shadowed[i] && is_shadowed(run, compat, p);
  if (twins) {
    o.redundant = true;
  } else if (!evidence.not_redundant[i]) {
    o.redundant = is_redundant(run, compat, p);
    if (!o.redundant && !run.unknown) evidence.examine_model(run);
  }
  return o;
}

}  // namespace

void find_findings(Run& run) {
  const std::size_t n = run.set.policies.size();
  const std::vector<int> first = first_of_kind(run.set);
  std::vector<int> kin(n, 0);  // policies like each first one
  for (int f : first) ++kin[static_cast<std::size_t>(f)];
  Compatibility compat(run.set);
  Evidence evidence(run);
  construct_evidence(run, compat, evidence, first);
  std::vector<Outcome> outcomes(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (run.out_of_time()) {
      run.unfinished("findings: " + std::to_string(i) + " of " + std::to_string(n) +
                     " policies examined");
      return;
    }
    const auto f = static_cast<std::size_t>(first[i]);
    if (f == i) {
      auto o = decide(run, compat, evidence, static_cast<int>(i), kin[i] > 1);
      if (!o) return;
      outcomes[i] = *o;
    }
    if (outcomes[f].decided) report(run, static_cast<int>(i), outcomes[f]);
  }
}
}  // namespace pdbt::policy::detail
