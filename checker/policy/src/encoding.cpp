// The policy semantics as solver terms (docs/policy-language.md), built per literal
// group (action, kind, level) so that every term is linear in the policies it mentions.
#include <algorithm>
#include <stdexcept>

#include "pdbt/policy/encoding.hpp"

namespace pdbt::policy {

namespace {
constexpr int kKinds = 4;
constexpr bool unset(Term t) {
  return t.id < 0;
}
int index_of(LiteralKind k) {
  return static_cast<int>(k);
}
}  // namespace

LiteralKind kind_of(const logic::DeonticLiteral& literal) {
  if (literal.modality == logic::Modality::Obligation) {
    return literal.positive ? LiteralKind::ObligedDo : LiteralKind::ObligedNot;
  }
  return literal.positive ? LiteralKind::PermittedDo : LiteralKind::PermittedNot;
}

Encoding::Encoding(Solver& solver, const logic::PolicySet& set, bool assert_background)
    : solver_(&solver), set_(&set), levels_(std::max<int>(1, static_cast<int>(set.levels.size()))) {
  for (const auto& atom : set.atoms) atom_map_.push_back(solver.atom(atom.name));
  for (const auto& number : set.numbers) {
    number_map_.push_back(solver.number(number.name, number.kind == logic::NumberKind::Int));
  }
  fires_.assign(set.policies.size(), Term{});
  std::size_t groups = set.actions.size() * kKinds * static_cast<std::size_t>(levels_);
  groups_.assign(groups, {});
  fired_memo_.assign(groups, Term{});
  defeater_memo_.assign(groups, Term{});
  undefeated_memo_.assign(groups, Term{});
  active_memo_.assign(set.actions.size() * kKinds, Term{});
  for (std::size_t p = 0; p < set.policies.size(); ++p) {
    const auto& policy = set.policies[p];
    for (const auto& literal : policy.head) {
      auto& g = groups_[group_index(literal.action, kind_of(literal), policy.level)];
      if (g.empty() || g.back() != static_cast<int>(p)) g.push_back(static_cast<int>(p));
    }
  }
  partners_.assign(set.actions.size(), {});
  for (const auto& group : set.exclusives) {
    for (int x : group.actions) {
      for (int y : group.actions) {
        if (x != y) partners_[static_cast<std::size_t>(x)].push_back(y);
      }
    }
  }
  for (auto& p : partners_) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  }
  std::vector<Term> parts;
  auto add = [&](const logic::Expr& formula, BackgroundSource source) {
    Term t = solver.translate(formula, atom_map_);
    parts.push_back(t);
    if (assert_background) background_.emplace_back(solver.add_background(t), source);
  };
  for (std::size_t i = 0; i < set.axioms.size(); ++i) {
    add(set.axioms[i].formula, {BackgroundSource::Kind::Axiom, static_cast<int>(i)});
  }
  for (std::size_t i = 0; i < set.constraints.size(); ++i) {
    add(set.constraints[i].formula, {BackgroundSource::Kind::Constraint, static_cast<int>(i)});
  }
  add_numbers(parts, assert_background);
  situation_ = solver.all_of(parts);
}

// Each comparison atom is defined as its comparison and each number kept in its range, so that
// the solver sees that battery < 20 and battery > 50 never hold together.
void Encoding::add_numbers(std::vector<Term>& parts, bool assert_background) {
  Solver& solver = *solver_;
  auto add = [&](Term t, BackgroundSource source) {
    parts.push_back(t);
    if (assert_background) background_.emplace_back(solver.add_background(t), source);
  };
  for (std::size_t i = 0; i < set_->comparisons.size(); ++i) {
    const logic::NumericAtom& c = set_->comparisons[i];
    int atom = atom_map_.at(static_cast<std::size_t>(c.atom));
    solver.mark_derived(atom);
    add(solver.equivalent(solver.atom_term(atom), solver.comparison(c.comparison, number_map_)),
        {BackgroundSource::Kind::Definition, static_cast<int>(i)});
  }
  for (std::size_t i = 0; i < set_->numbers.size(); ++i) {
    const logic::NumberVar& n = set_->numbers[i];
    if (!n.min && !n.max) continue;
    add(solver.within(number_map_[i], n.min, n.max),
        {BackgroundSource::Kind::Range, static_cast<int>(i)});
  }
}

int Encoding::vocabulary_atom(int local) const {
  return atom_map_.at(static_cast<std::size_t>(local));
}

int Encoding::vocabulary_number(int local) const {
  return number_map_.at(static_cast<std::size_t>(local));
}

int Encoding::local_atom(int vocabulary) const {
  for (std::size_t i = 0; i < atom_map_.size(); ++i) {
    if (atom_map_[i] == vocabulary) return static_cast<int>(i);
  }
  return -1;
}

Term Encoding::situation() {
  return situation_;
}

const BackgroundSource* Encoding::background_source(int background_id) const {
  for (const auto& [id, source] : background_) {
    if (id == background_id) return &source;
  }
  return nullptr;
}

std::size_t Encoding::group_index(int action, LiteralKind kind, int level) const {
  return (static_cast<std::size_t>(action) * kKinds + static_cast<std::size_t>(index_of(kind))) *
             static_cast<std::size_t>(levels_) +
         static_cast<std::size_t>(level);
}

const std::vector<int>& Encoding::group(int action, LiteralKind kind, int level) const {
  return groups_.at(group_index(action, kind, level));
}

const std::vector<int>& Encoding::exclusive_partners(int action) const {
  return partners_.at(static_cast<std::size_t>(action));
}

Term Encoding::fires(int policy) {
  Term& t = fires_.at(static_cast<std::size_t>(policy));
  if (unset(t)) {
    t = solver_->translate(set_->policies[static_cast<std::size_t>(policy)].condition, atom_map_);
  }
  return t;
}

// The literal kinds (on which actions) that clash with `kind` on `action`, following
// logic::clashes: opposite polarity with at least one obligation, or O x / O y in an exclusive
// group.
std::vector<std::pair<int, LiteralKind>> Encoding::clashing_kinds(int action,
                                                                  LiteralKind kind) const {
  using K = LiteralKind;
  switch (kind) {
    case K::ObligedDo: {
      std::vector<std::pair<int, K>> out{{action, K::ObligedNot}, {action, K::PermittedNot}};
      for (int y : exclusive_partners(action)) out.emplace_back(y, K::ObligedDo);
      return out;
    }
    case K::ObligedNot:
      return {{action, K::ObligedDo}, {action, K::PermittedDo}};
    case K::PermittedDo:
      return {{action, K::ObligedNot}};
    case K::PermittedNot:
      return {{action, K::ObligedDo}};
  }
  return {};
}

Term Encoding::fired_group(int action, LiteralKind kind, int level, int removed_policy) {
  return fired_group(action, kind, level, PolicyScope{removed_policy, {}});
}

Term Encoding::undefeated_group(int action, LiteralKind kind, int level, int removed_policy) {
  return undefeated_group(action, kind, level, PolicyScope{removed_policy, {}});
}

Term Encoding::status_is(int action, logic::ActionStatus status, int removed_policy) {
  return status_is(action, status, PolicyScope{removed_policy, {}});
}

namespace {
bool full(const PolicyScope& scope) {
  return scope.removed < 0 && !scope.admits;
}
}  // namespace

Term Encoding::fired_group(int action, LiteralKind kind, int level, const PolicyScope& scope) {
  std::size_t g = group_index(action, kind, level);
  const auto& members = groups_[g];
  bool memo = !scope.admits && std::find(members.begin(), members.end(), scope.removed) ==
                                   members.end();  // the scope changes nothing here
  if (memo && !unset(fired_memo_[g])) return fired_memo_[g];
  std::vector<Term> parts;
  for (int p : members) {
    if (memo || scope.has(p)) parts.push_back(fires(p));
  }
  Term t = solver_->any_of(parts);
  if (memo) fired_memo_[g] = t;
  return t;
}

Term Encoding::defeater_group(int action, LiteralKind kind, int level, const PolicyScope& scope) {
  std::size_t g = group_index(action, kind, level);
  if (full(scope) && !unset(defeater_memo_[g])) return defeater_memo_[g];
  std::vector<Term> parts;
  for (auto [x, k] : clashing_kinds(action, kind)) {
    for (int higher = level + 1; higher < levels_; ++higher) {
      if (!group(x, k, higher).empty()) parts.push_back(fired_group(x, k, higher, scope));
    }
  }
  Term t = solver_->any_of(parts);
  if (full(scope)) defeater_memo_[g] = t;
  return t;
}

Term Encoding::undefeated_group(int action, LiteralKind kind, int level, const PolicyScope& scope) {
  std::size_t g = group_index(action, kind, level);
  if (full(scope) && !unset(undefeated_memo_[g])) return undefeated_memo_[g];
  Term t = solver_->all_of({fired_group(action, kind, level, scope),
                            solver_->negate(defeater_group(action, kind, level, scope))});
  if (full(scope)) undefeated_memo_[g] = t;
  return t;
}

Term Encoding::defeater(int policy, int literal, const PolicyScope& scope) {
  const auto& p = set_->policies.at(static_cast<std::size_t>(policy));
  const auto& l = p.head.at(static_cast<std::size_t>(literal));
  return defeater_group(l.action, kind_of(l), p.level, scope);
}

Term Encoding::defeated(int policy, int literal) {
  return solver_->all_of({fires(policy), defeater(policy, literal)});
}

Term Encoding::undefeated(int policy, int literal, const PolicyScope& scope) {
  return solver_->all_of({fires(policy), solver_->negate(defeater(policy, literal, scope))});
}

std::vector<std::pair<int, int>> Encoding::potential_defeaters(int action, LiteralKind kind,
                                                               int level) const {
  std::vector<std::pair<int, int>> out;
  for (auto [x, k] : clashing_kinds(action, kind)) {
    for (int higher = level + 1; higher < levels_; ++higher) {
      for (int q : group(x, k, higher)) {
        const auto& head = set_->policies[static_cast<std::size_t>(q)].head;
        for (std::size_t j = 0; j < head.size(); ++j) {
          if (head[j].action == x && kind_of(head[j]) == k) out.emplace_back(q, j);
        }
      }
    }
  }
  return out;
}

// Some undefeated literal of `kind` on `action` exists (at any level).
Term Encoding::active(int action, LiteralKind kind, const PolicyScope& scope) {
  std::size_t a =
      static_cast<std::size_t>(action) * kKinds + static_cast<std::size_t>(index_of(kind));
  if (full(scope) && !unset(active_memo_[a])) return active_memo_[a];
  std::vector<Term> parts;
  for (int level = 0; level < levels_; ++level) {
    if (!group(action, kind, level).empty()) {
      parts.push_back(undefeated_group(action, kind, level, scope));
    }
  }
  Term t = solver_->any_of(parts);
  if (full(scope)) active_memo_[a] = t;
  return t;
}

// Mirrors logic::Evaluator: conflict when an undefeated literal on the action clashes with
// another undefeated literal; else obliged, forbidden, permitted (P x only), unregulated.
Term Encoding::status_is(int action, logic::ActionStatus status, const PolicyScope& scope) {
  using K = LiteralKind;
  Solver& s = *solver_;
  Term o_do = active(action, K::ObligedDo, scope);
  Term o_not = active(action, K::ObligedNot, scope);
  Term p_do = active(action, K::PermittedDo, scope);
  Term p_not = active(action, K::PermittedNot, scope);
  std::vector<Term> partner_obligations;
  for (int y : exclusive_partners(action)) {
    partner_obligations.push_back(active(y, K::ObligedDo, scope));
  }
  Term conflict =
      s.any_of({s.all_of({o_do, o_not}), s.all_of({o_do, p_not}), s.all_of({o_not, p_do}),
                s.all_of({o_do, s.any_of(partner_obligations)})});
  Term calm = s.negate(conflict);
  switch (status) {
    case logic::ActionStatus::Conflict:
      return conflict;
    case logic::ActionStatus::Obliged:
      return s.all_of({calm, o_do});
    case logic::ActionStatus::Forbidden:
      return s.all_of({calm, s.negate(o_do), o_not});
    case logic::ActionStatus::Permitted:
      return s.all_of({calm, s.negate(o_do), s.negate(o_not), p_do});
    case logic::ActionStatus::Unregulated:
      return s.all_of({calm, s.negate(o_do), s.negate(o_not), s.negate(p_do)});
  }
  throw std::logic_error("status_is: unknown status");
}

}  // namespace pdbt::policy
