// Vacuous, shadowed and redundant policies. A vacuous policy is reported as vacuous only (it is
// trivially shadowed and redundant too); shadowed and redundant may both apply.
#include <algorithm>
#include <set>

#include "run.hpp"

namespace pdbt::checker::detail {

namespace {
using logic::ActionStatus;

constexpr ActionStatus kStatuses[] = {ActionStatus::Unregulated, ActionStatus::Permitted,
                                      ActionStatus::Obliged, ActionStatus::Forbidden,
                                      ActionStatus::Conflict};

const std::string& name_of(const Run& run, int p) {
  return run.set.policies[static_cast<std::size_t>(p)].name;
}

// Which policies fire somewhere: one query per policy not yet seen firing, and every model
// marks all the policies that fire in it (so typical sets need far fewer queries than policies).
std::vector<bool> firing_somewhere(Run& run) {
  const std::size_t n = run.set.policies.size();
  std::vector<bool> fires(n, false), asked(n, false);
  for (std::size_t p = 0; p < n; ++p) {
    if (fires[p]) continue;
    Answer answer = run.solver.check(run.encoding.fires(static_cast<int>(p)));
    run.note(answer);
    asked[p] = true;
    if (answer == Answer::Unknown) fires[p] = true;  // unknown: do not claim vacuity
    if (answer != Answer::Sat) continue;
    std::vector<std::int8_t> cache(run.set.atoms.size(), -1);
    auto value = [&](int a) {
      auto& c = cache[static_cast<std::size_t>(a)];
      if (c < 0) c = run.solver.model_atom(run.encoding.vocabulary_atom(a)) ? 1 : 0;
      return c == 1;
    };
    for (std::size_t q = p; q < n; ++q) {
      if (!fires[q] && evaluate(run.set.policies[q].condition, value)) fires[q] = true;
    }
    if (!fires[p])
      run.fail("internal error: the solver's model does not fire " +
               name_of(run, static_cast<int>(p)));
  }
  return fires;
}

bool is_shadowed(Run& run, int p) {
  const auto& policy = run.set.policies[static_cast<std::size_t>(p)];
  std::vector<Term> escapes;
  for (std::size_t i = 0; i < policy.head.size(); ++i) {
    const auto& lit = policy.head[i];
    if (run.encoding.potential_defeaters(lit.action, kind_of(lit), policy.level).empty())
      return false;
    escapes.push_back(run.solver.negate(run.encoding.defeater(p, static_cast<int>(i))));
  }
  Answer answer =
      run.solver.check(run.solver.all_of({run.encoding.fires(p), run.solver.any_of(escapes)}));
  run.note(answer);
  return answer == Answer::Unsat;
}

// The actions whose effective status can depend on whether p is present. p's literals on an
// action x change which literals on x are undefeated (p's own, and lower ones p defeats) and,
// through O x, which O y literals are undefeated for y exclusive with x. The status of an action
// z reads the undefeated literals on z and the undefeated O literals on z's exclusive partners.
// So z is affected only if z is in H (the head's actions) or H's partners, or a partner of one of
// those: two hops through exclusive groups, which matters when groups overlap ({x,y}, {y,w}: an
// O x defeating O y changes w's status). Every other action's status term does not mention p.
std::vector<int> affected_actions(const Run& run, int p) {
  std::set<int> first;
  for (const auto& lit : run.set.policies[static_cast<std::size_t>(p)].head) {
    first.insert(lit.action);
    for (int y : run.encoding.exclusive_partners(lit.action)) first.insert(y);
  }
  std::set<int> all = first;
  for (int x : first) {
    for (int y : run.encoding.exclusive_partners(x)) all.insert(y);
  }
  return {all.begin(), all.end()};
}

bool is_redundant(Run& run, int p) {
  Solver& s = run.solver;
  std::vector<Term> differs;
  for (int z : affected_actions(run, p)) {
    for (ActionStatus status : kStatuses) {
      differs.push_back(s.all_of(
          {run.encoding.status_is(z, status), s.negate(run.encoding.status_is(z, status, p))}));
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
  std::vector<bool> fires = firing_somewhere(run);
  for (std::size_t i = 0; i < run.set.policies.size(); ++i) {
    int p = static_cast<int>(i);
    const std::string& name = name_of(run, p);
    if (!fires[i]) {
      add(run, Finding::Kind::Vacuous, p,
          name +
              " never fires: its condition is false in every situation the axioms and constraints "
              "allow");
      continue;
    }
    if (is_shadowed(run, p)) {
      add(run, Finding::Kind::Shadowed, p,
          name +
              " is always overridden: wherever it fires, a higher-level policy defeats each of its "
              "literals");
    }
    if (is_redundant(run, p)) {
      add(run, Finding::Kind::Redundant, p,
          name +
              " is redundant: removing it changes no action's effective status in any situation");
    }
  }
}

}  // namespace pdbt::checker::detail
