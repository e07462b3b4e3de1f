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

// What the models seen so far prove about each policy. Every solver model is a situation; in it
// the concrete semantics (Encoding::status_in, no solver) shows at once every policy that fires
// there, every policy whose removal changes a status there (not redundant) and every policy with
// an undefeated literal there (not shadowed). Only what no model settles costs a solver query.
struct Evidence {
  std::vector<bool> fires, not_redundant, not_shadowed;
  std::vector<std::vector<int>> affected;
  std::vector<int> open;  // policies some question is still open for; shrinks as models come

  explicit Evidence(const Run& run)
      : fires(run.set.policies.size()),
        not_redundant(run.set.policies.size()),
        not_shadowed(run.set.policies.size()),
        affected(run.set.policies.size()) {
    for (std::size_t q = 0; q < run.set.policies.size(); ++q) {
      const auto& policy = run.set.policies[q];
      // A literal nothing can defeat keeps the policy from ever being shadowed.
      for (const auto& lit : policy.head) {
        if (run.encoding.potential_defeaters(lit.action, kind_of(lit), policy.level).empty()) {
          not_shadowed[q] = true;
        }
      }
      open.push_back(static_cast<int>(q));
    }
  }

  void examine_model(const Run& run) {
    std::vector<std::int8_t> atoms(run.set.atoms.size(), -1), fired(run.set.policies.size(), -1);
    auto atom = [&](int a) {
      auto& v = atoms[static_cast<std::size_t>(a)];
      if (v < 0) v = run.solver.model_atom(run.encoding.vocabulary_atom(a)) ? 1 : 0;
      return v == 1;
    };
    auto fires_now = [&](int q) {
      auto& v = fired[static_cast<std::size_t>(q)];
      if (v < 0)
        v = evaluate(run.set.policies[static_cast<std::size_t>(q)].condition, atom) ? 1 : 0;
      return v == 1;
    };
    std::size_t kept = 0;
    for (int policy : open) {
      auto q = static_cast<std::size_t>(policy);
      if (fires_now(policy)) {
        fires[q] = true;
        if (!not_redundant[q]) {
          if (affected[q].empty()) affected[q] = affected_actions(run, policy);
          for (int z : affected[q]) {
            if (run.encoding.status_in(z, fires_now) !=
                run.encoding.status_in(z, fires_now, policy)) {
              not_redundant[q] = true;
              break;
            }
          }
        }
        const auto& head = run.set.policies[q].head;
        for (std::size_t i = 0; !not_shadowed[q] && i < head.size(); ++i) {
          if (!run.encoding.defeater_in(policy, static_cast<int>(i), fires_now))
            not_shadowed[q] = true;
        }
      }
      if (!(fires[q] && not_redundant[q] && not_shadowed[q])) open[kept++] = policy;
    }
    open.resize(kept);
  }
};
}  // namespace

void find_findings(Run& run) {
  Evidence evidence(run);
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
    if (!evidence.not_shadowed[i] && is_shadowed(run, p)) {
      add(run, Finding::Kind::Shadowed, p,
          name +
              " is always overridden: wherever it fires, a higher-level policy defeats each of its "
              "literals");
    }
    if (!evidence.not_redundant[i]) {
      if (is_redundant(run, p)) {
        add(run, Finding::Kind::Redundant, p,
            name +
                " is redundant: removing it changes no action's effective status in any situation");
      } else if (!run.unknown) {
        evidence.examine_model(run);
      }
    }
  }
}

}  // namespace pdbt::checker::detail
