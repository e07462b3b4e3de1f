#pragma once
// State shared by the passes of one check() run (conflicts, findings, re-checks).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pdbt/logic/evaluator.hpp"
#include "pdbt/policy/checker.hpp"
#include "pdbt/policy/encoding.hpp"

namespace pdbt::policy::detail {

struct Run {
  Run(const logic::PolicySet& s, const CheckOptions& o, Solver& reused)
      : set(s), options(o), solver(reused), encoding(solver, s), evaluator(s) {}

  const logic::PolicySet& set;
  CheckOptions options;
  Solver& solver;
  Encoding encoding;
  logic::Evaluator evaluator;
  CheckResult result;

  /// A query answered Unknown: the verdict can no longer be trusted to be complete.
  bool unknown = false;
  void note(Answer a) { unknown = unknown || a == Answer::Unknown; }
  /// The time budget is spent: the run must stop (and its answer is Unknown).
  bool out_of_time() {
    if (!solver.expired()) return false;
    unknown = true;
    return true;
  }
  /// Records a phase the budget stopped, in words ("findings: 3 of 9 policies examined").
  void unfinished(std::string what) { result.unfinished.push_back(std::move(what)); }
  void fail(std::string message) {
    if (!result.internal_error) result.internal_error = std::move(message);
  }
  /// The last model as a full situation of the set (indexed like set.atoms).
  std::vector<bool> model_situation() const;
  /// The last model's numbers (indexed like set.numbers); 0 where Z3's value does not fit.
  std::vector<logic::Rational> model_numbers() const;

  /// The policies with a literal on an action's exclusive component (the only ones a clash on
  /// it depends on), with their own evaluator: re-checks then cost the component, not the set.
  struct Slice {
    logic::PolicySet set;
    std::unique_ptr<logic::Evaluator> evaluator;
    std::map<int, int> index;  // policy of the whole set -> policy of the slice
  };
  const Slice& slice(int action) const;
  mutable std::map<int, std::unique_ptr<Slice>> slices;  // by action
};

/// Finds every unresolved conflict and override, with minimal witnesses and cores.
void find_conflicts(Run& run);
/// Computes the vacuous, shadowed and redundant findings.
void find_findings(Run& run);
/// Re-checks a conflict's witness with the concrete evaluator on its example situation and on
/// the all-false / all-true completions that are situations. Empty when it agrees, else why not.
std::string recheck(const Run& run, const Conflict& conflict);
/// Evaluates a formula under an atom lookup (no full valuation needed).
template <class Lookup>
bool evaluate(const logic::Expr& e, const Lookup& value) {
  using logic::Op;
  const auto& kids = e.children();
  switch (e.op()) {
    case Op::True:
      return true;
    case Op::False:
      return false;
    case Op::Atom:
      return value(e.atom_index());
    case Op::Not:
      return !evaluate(kids[0], value);
    case Op::And:
      for (const auto& k : kids) {
        if (!evaluate(k, value)) return false;
      }
      return true;
    case Op::Or:
      for (const auto& k : kids) {
        if (evaluate(k, value)) return true;
      }
      return false;
    case Op::Implies:
      return !evaluate(kids[0], value) || evaluate(kids[1], value);
    case Op::Iff:
      return evaluate(kids[0], value) == evaluate(kids[1], value);
  }
  return false;
}

}  // namespace pdbt::policy::detail
