// Re-checks solver witnesses with the concrete evaluator (no Z3): a disagreement is a bug in
// the encoding or the evaluator, never a verdict.
#include <algorithm>

#include "diff_lifting.hpp"
#include "run.hpp"

namespace pdbt::policy::detail {

std::vector<bool> Run::model_situation() const {
  std::vector<bool> values(set.atoms.size());
  for (std::size_t a = 0; a < values.size(); ++a) {
    values[a] = solver.model_atom(encoding.vocabulary_atom(static_cast<int>(a)));
  }
  return values;
}

std::vector<logic::Rational> Run::model_numbers() const {
  std::vector<logic::Rational> values;
  for (std::size_t n = 0; n < set.numbers.size(); ++n) {
    values.push_back(
        solver.model_number(encoding.vocabulary_number(static_cast<int>(n))).value_or(0));
  }
  return values;
}

const Run::Slice& Run::slice(int action) const {
  auto& cached = slices[action];
  if (cached) return *cached;
  cached = std::make_unique<Slice>();
  Slice& s = *cached;
  s.set.file = set.file;
  s.set.atoms = set.atoms;
  s.set.actions = set.actions;
  s.set.numbers = set.numbers;
  s.set.comparisons = set.comparisons;
  s.set.levels = set.levels;
  s.set.classes = set.classes;
  s.set.axioms = set.axioms;
  s.set.constraints = set.constraints;
  s.set.exclusives = set.exclusives;
  for (int p : status_policies(set, action)) {
    s.index[p] = static_cast<int>(s.set.policies.size());
    s.set.policies.push_back(set.policies[static_cast<std::size_t>(p)]);
  }
  s.evaluator = std::make_unique<logic::Evaluator>(s.set);
  return s;
}

namespace {
// The witness with every other atom set to `fill` (but comparison atoms, which the example's
// numbers decide, as in the example), then closed under the axioms of the form
// `A -> B` (filling false pushes B up to true; filling true pushes A down to false), so that the
// completion is a situation whenever the constraints allow it.
std::vector<bool> completion(const logic::PolicySet& set,
                             const std::vector<WitnessLiteral>& witness,
                             const std::vector<bool>& example, bool fill) {
  std::vector<bool> values(set.atoms.size(), fill), fixed(set.atoms.size(), false);
  for (const auto& c : set.comparisons) {
    values[static_cast<std::size_t>(c.atom)] = example[static_cast<std::size_t>(c.atom)];
    fixed[static_cast<std::size_t>(c.atom)] = true;
  }
  for (const auto& w : witness) {
    values[static_cast<std::size_t>(w.atom)] = w.value;
    fixed[static_cast<std::size_t>(w.atom)] = true;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& axiom : set.axioms) {
      const logic::Expr& f = axiom.formula;
      if (f.op() != logic::Op::Implies || f.children()[0].op() != logic::Op::Atom ||
          f.children()[1].op() != logic::Op::Atom) {
        continue;
      }
      auto lhs = static_cast<std::size_t>(f.children()[0].atom_index());
      auto rhs = static_cast<std::size_t>(f.children()[1].atom_index());
      if (!values[lhs] || values[rhs]) continue;
      std::size_t flip = fill ? lhs : rhs;
      if (fixed[flip]) continue;
      values[flip] = !fill;
      changed = true;
    }
  }
  return values;
}

std::string describe(const logic::PolicySet& set, const Conflict& c) {
  return set.policies[static_cast<std::size_t>(c.first_policy)].name + " / " +
         set.policies[static_cast<std::size_t>(c.second_policy)].name;
}

// The clash the conflict claims holds in `e`.
bool clash_holds(const Conflict& c, const logic::Evaluation& e) {
  auto p = static_cast<std::size_t>(c.first_policy), q = static_cast<std::size_t>(c.second_policy);
  if (!e.fired[p] || !e.fired[q]) return false;
  if (c.overridden) return true;
  if (e.defeated[p][static_cast<std::size_t>(c.first_literal)] ||
      e.defeated[q][static_cast<std::size_t>(c.second_literal)]) {
    return false;
  }
  auto pair = std::pair{c.first_policy, c.second_policy};
  return std::find(e.unresolved.begin(), e.unresolved.end(), pair) != e.unresolved.end();
}
}  // namespace

std::string recheck(const Run& run, const Conflict& c) {
  const logic::PolicySet& set = run.set;
  if (!run.evaluator.is_situation(c.example)) {
    return "internal error: the solver's model for " + describe(set, c) + " is not a situation";
  }
  for (const auto& w : c.witness) {
    if (c.example[static_cast<std::size_t>(w.atom)] != w.value) {
      return "internal error: the witness for " + describe(set, c) + " disagrees with its model";
    }
  }
  if (!set.numbers.empty() &&
      (!run.evaluator.in_range(c.example_numbers) ||
       run.evaluator.with_numbers(c.example, c.example_numbers) != c.example)) {
    return "internal error: the solver's numbers for " + describe(set, c) +
           " disagree with its model";
  }
  std::vector<std::vector<bool>> samples{c.example, completion(set, c.witness, c.example, false),
                                         completion(set, c.witness, c.example, true)};
  // The clash only depends on the policies of its actions' exclusive component.
  const Run::Slice& slice = run.slice(c.actions.front());
  Conflict local = c;
  local.first_policy = slice.index.at(c.first_policy);
  local.second_policy = slice.index.at(c.second_policy);
  if (local.winner >= 0) local.winner = slice.index.at(c.winner);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i > 0 && !run.evaluator.is_situation(samples[i])) continue;
    if (!clash_holds(local, slice.evaluator->evaluate(samples[i]))) {
      return "internal error: the evaluator does not confirm the " +
             std::string(c.overridden ? "override " : "conflict ") + describe(set, c) +
             " in a situation extending its witness";
    }
  }
  return {};
}

}  // namespace pdbt::policy::detail
