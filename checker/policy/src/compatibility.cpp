// Syntactic co-firing (compatibility.hpp): top-level literals of conditions and unit propagation
// over the binary clauses of the axioms and constraints.
#include "compatibility.hpp"

#include <algorithm>
#include <optional>

namespace pdbt::policy::detail {

namespace {
using logic::Expr;
using logic::Op;

std::optional<Lit> literal_of(const Expr& e, bool positive) {
  if (e.op() == Op::Atom) return make_lit(e.atom_index(), positive);
  if (e.op() == Op::Not) return literal_of(e.children()[0], !positive);
  return std::nullopt;
}

struct Conjuncts {
  std::vector<Lit> literals;
  bool exact = true;   // the condition is exactly the conjunction of `literals`
  bool never = false;  // the condition is syntactically false
};

// The literals `e` (negated when !positive) conjoins.
void collect(const Expr& e, bool positive, Conjuncts& out) {
  if (auto l = literal_of(e, positive)) {
    out.literals.push_back(*l);
    return;
  }
  switch (e.op()) {
    case Op::True:
    case Op::False:
      if ((e.op() == Op::True) != positive) out.never = true;
      return;
    case Op::Not:
      collect(e.children()[0], !positive, out);
      return;
    case Op::And:
    case Op::Or:
      if ((e.op() == Op::And) == positive) {  // a conjunction (or a negated disjunction)
        for (const auto& k : e.children()) collect(k, positive, out);
        return;
      }
      break;
    default:
      break;
  }
  out.exact = false;
}

// The clauses of at most two literals that `e` states (others are ignored: fewer clauses only
// make the closure weaker, never wrong).
void clauses_of(const Expr& e, std::vector<std::vector<Lit>>& out) {
  const auto& kids = e.children();
  if (auto l = literal_of(e, true)) {
    out.push_back({*l});
    return;
  }
  switch (e.op()) {
    case Op::And:
      for (const auto& k : kids) clauses_of(k, out);
      return;
    case Op::Or:
      if (kids.size() == 2) {
        auto a = literal_of(kids[0], true), b = literal_of(kids[1], true);
        if (a && b) out.push_back({*a, *b});
      }
      return;
    case Op::Implies: {
      auto a = literal_of(kids[0], false), b = literal_of(kids[1], true);
      if (a && b) out.push_back({*a, *b});
      return;
    }
    case Op::Iff: {
      auto a = literal_of(kids[0], true), b = literal_of(kids[1], true);
      if (a && b) {
        out.push_back({negated(*a), *b});
        out.push_back({*a, negated(*b)});
      }
      return;
    }
    case Op::Not: {
      const Expr& k = kids[0];
      if (k.op() == Op::And && k.children().size() == 2) {
        auto a = literal_of(k.children()[0], false), b = literal_of(k.children()[1], false);
        if (a && b) out.push_back({*a, *b});
      }
      return;
    }
    default:
      return;
  }
}
}  // namespace

Compatibility::Compatibility(const logic::PolicySet& set)
    : implies_(2 * set.atoms.size()), marks_(2 * set.atoms.size(), 0) {
  for (const auto& policy : set.policies) {
    Conjuncts c;
    collect(policy.condition, true, c);
    literals_.push_back(std::move(c.literals));
    conjunctive_.push_back(c.exact && !c.never);
    never_.push_back(c.never);
  }
  std::vector<std::vector<Lit>> clauses;
  for (const auto& a : set.axioms) clauses_of(a.formula, clauses);
  for (const auto& c : set.constraints) clauses_of(c.formula, clauses);
  for (const auto& clause : clauses) {
    if (clause.size() == 1) {
      units_.push_back(clause[0]);
    } else {  // x | y: !x -> y, !y -> x
      implies_[static_cast<std::size_t>(negated(clause[0]))].push_back(clause[1]);
      implies_[static_cast<std::size_t>(negated(clause[1]))].push_back(clause[0]);
    }
  }
}

bool Compatibility::assume(Lit literal, std::vector<Lit>* added) {
  if (implied(literal)) return true;
  if (implied(negated(literal))) return false;
  const std::size_t start = closure_.size();
  marks_[static_cast<std::size_t>(literal)] = epoch_;
  closure_.push_back(literal);
  for (std::size_t i = start; i < closure_.size(); ++i) {
    for (Lit y : implies_[static_cast<std::size_t>(closure_[i])]) {
      if (implied(y)) continue;
      if (implied(negated(y))) {  // contradiction: undo this assumption
        for (std::size_t j = start; j < closure_.size(); ++j)
          marks_[static_cast<std::size_t>(closure_[j])] = 0;
        closure_.resize(start);
        return false;
      }
      marks_[static_cast<std::size_t>(y)] = epoch_;
      closure_.push_back(y);
    }
  }
  if (added)
    added->insert(added->end(), closure_.begin() + static_cast<std::ptrdiff_t>(start),
                  closure_.end());
  return true;
}

bool Compatibility::focus(const std::vector<int>& policies) {
  if (++epoch_ == 0) {  // wrapped: clear the marks once
    std::fill(marks_.begin(), marks_.end(), 0);
    epoch_ = 1;
  }
  closure_.clear();
  empty_ = false;
  for (Lit u : units_) empty_ = empty_ || !assume(u);
  for (int p : policies) {
    if (never_[static_cast<std::size_t>(p)]) empty_ = true;
    for (Lit l : literals(p)) empty_ = empty_ || !assume(l);
  }
  return !empty_;
}

bool Compatibility::may_fire(int q) const {
  if (empty_) return true;  // no claim about an empty focus
  if (never_[static_cast<std::size_t>(q)]) return false;
  for (Lit l : literals(q)) {
    if (implied(negated(l))) return false;
  }
  return true;
}

}  // namespace pdbt::policy::detail
