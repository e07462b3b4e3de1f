// Vacuous, shadowed and redundant policies. A vacuous policy is reported as vacuous only (it is
// trivially shadowed and redundant too); shadowed and redundant may both apply.
#include "findings_evidence.hpp"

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

}  // namespace

void find_findings(Run& run) {
  Compatibility compat(run.set);
  Evidence evidence(run);
  construct_evidence(run, compat, evidence);
  const std::size_t n = run.set.policies.size();
  for (std::size_t i = 0; i < n; ++i) {
    int p = static_cast<int>(i);
    const std::string& name = name_of(run, p);
    if (!evidence.fires[i]) {
      Answer answer = run.solver.check(run.encoding.fires(p));
      run.note(answer);
      if (answer == Answer::Sat) evidence.examine_model(run);
      if (answer == Answer::Unknown) continue;  // no claim either way
      if (answer == Answer::Unsat) {
        add(run, Finding::Kind::Vacuous, p,
            name +
                " never fires: its condition is false in every situation the axioms and "
                "constraints allow");
        continue;
      }
      if (!evidence.fires[i]) {
        run.fail("internal error: the solver's model does not fire " + name);
        return;
      }
    }
    if (!evidence.not_shadowed[i] && is_shadowed(run, compat, p)) {
      add(run, Finding::Kind::Shadowed, p,
          name +
              " is always overridden: wherever it fires, a higher-level policy defeats each of its "
              "literals");
    }
    if (!evidence.not_redundant[i]) {
      if (is_redundant(run, compat, p)) {
        add(run, Finding::Kind::Redundant, p,
            name +
                " is redundant: removing it changes no action's effective status in any situation");
      } else if (!run.unknown) {
        evidence.examine_model(run);
      }
    }
  }
}

}  // namespace pdbt::policy::detail
