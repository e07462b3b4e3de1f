#include "pdbt/policy/checker.hpp"

#include <algorithm>
#include <chrono>

#include "run.hpp"

namespace pdbt::policy {

const char* to_string(Status status) {
  switch (status) {
    case Status::Consistent:
      return "consistent";
    case Status::Conflicting:
      return "conflicting";
    case Status::Unknown:
      return "unknown";
  }
  return "?";
}

const char* to_string(CoreItem::Kind kind) {
  switch (kind) {
    case CoreItem::Kind::Policy:
      return "policy";
    case CoreItem::Kind::Axiom:
      return "axiom";
    case CoreItem::Kind::Constraint:
      return "constraint";
  }
  return "?";
}

const char* to_string(Finding::Kind kind) {
  switch (kind) {
    case Finding::Kind::Vacuous:
      return "vacuous";
    case Finding::Kind::Shadowed:
      return "shadowed";
    case Finding::Kind::Redundant:
      return "redundant";
  }
  return "?";
}

std::size_t CheckResult::unresolved_count() const {
  return static_cast<std::size_t>(std::count_if(conflicts.begin(), conflicts.end(),
                                                [](const Conflict& c) { return !c.overridden; }));
}

namespace {
int line_of(const logic::PolicySet& set, int policy) {
  return set.policies[static_cast<std::size_t>(policy)].location.line;
}

void sort_report(const logic::PolicySet& set, CheckResult& r) {
  std::stable_sort(
      r.conflicts.begin(), r.conflicts.end(), [&](const Conflict& a, const Conflict& b) {
        return std::tuple(a.overridden, line_of(set, a.first_policy), line_of(set, a.second_policy),
                          a.first_policy, a.second_policy, a.first_literal, a.second_literal) <
               std::tuple(b.overridden, line_of(set, b.first_policy), line_of(set, b.second_policy),
                          b.first_policy, b.second_policy, b.first_literal, b.second_literal);
      });
  std::stable_sort(r.findings.begin(), r.findings.end(), [&](const Finding& a, const Finding& b) {
    return std::tuple(line_of(set, a.policy), a.policy, a.kind) <
           std::tuple(line_of(set, b.policy), b.policy, b.kind);
  });
}

// No situation at all: nothing fires, so there is no conflict and every policy is vacuous.
void report_no_situation(const logic::PolicySet& set, CheckResult& r) {
  r.no_situation = true;
  for (std::size_t p = 0; p < set.policies.size(); ++p) {
    r.findings.push_back(
        {Finding::Kind::Vacuous, static_cast<int>(p),
         set.policies[p].name +
             " never fires: the axioms and constraints admit no situation at all"});
  }
}
}  // namespace

CheckResult check(const logic::PolicySet& set, const CheckOptions& options) {
  Solver solver;
  return check(set, options, solver);
}

CheckResult check(const logic::PolicySet& set, const CheckOptions& options, Solver& solver) {
  auto start = std::chrono::steady_clock::now();
  solver.reset(SolverOptions{options.timeout_ms});
  detail::Run run(set, options, solver);
  Answer background = run.solver.check_background();
  run.note(background);
  if (background == Answer::Unsat) {
    if (options.findings) report_no_situation(set, run.result);
  } else if (background == Answer::Sat) {
    detail::find_conflicts(run);
    bool stopped = !run.result.unfinished.empty();
    if (options.findings && !run.result.internal_error) {
      if (stopped) {
        run.unfinished("findings: not started");
      } else {
        detail::find_findings(run);
      }
    }
  } else if (run.out_of_time()) {
    run.unfinished("the background (axioms and constraints): not decided");
  }
  CheckResult result = std::move(run.result);
  sort_report(set, result);
  if (run.unknown) {
    result.status = Status::Unknown;
  } else {
    result.status = result.unresolved_count() > 0 ? Status::Conflicting : Status::Consistent;
  }
  result.stats.queries = run.solver.queries();
  result.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace pdbt::policy
