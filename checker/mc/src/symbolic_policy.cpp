// pdbt::logic's policy semantics over symbolic facts (mirrors logic/src/evaluator.cpp).
#include "pdbt/logic/evaluator.hpp"
#include "symbolic_encoder.hpp"

namespace pdbt::mc::symbolic {

Expr encode_formula(const Terms& t, const logic::Expr& formula, const std::vector<Expr>& facts) {
  using logic::Op;
  const auto& kids = formula.children();
  switch (formula.op()) {
    case Op::True:
      return t.truth(true);
    case Op::False:
      return t.truth(false);
    case Op::Atom:
      return facts[static_cast<std::size_t>(formula.atom_index())];
    case Op::Not:
      return t.neg(encode_formula(t, kids[0], facts));
    case Op::And: {
      Expr all = t.truth(true);
      for (const auto& k : kids) all = t.conj(all, encode_formula(t, k, facts));
      return all;
    }
    case Op::Or: {
      Expr any = t.truth(false);
      for (const auto& k : kids) any = t.disj(any, encode_formula(t, k, facts));
      return any;
    }
    case Op::Implies:
      return t.disj(t.neg(encode_formula(t, kids[0], facts)), encode_formula(t, kids[1], facts));
    case Op::Iff:
      return encode_formula(t, kids[0], facts) == encode_formula(t, kids[1], facts);
  }
  return t.truth(false);
}

Expr situation(const Terms& t, const logic::PolicySet& set, const std::vector<Expr>& facts) {
  Expr all = t.truth(true);
  for (const auto& a : set.axioms) all = t.conj(all, encode_formula(t, a.formula, facts));
  for (const auto& c : set.constraints) all = t.conj(all, encode_formula(t, c.formula, facts));
  return all;
}

namespace {
struct Literal {
  int policy;
  int level;
  logic::DeonticLiteral literal;
};
}  // namespace

PolicyTerms encode_policies(const Terms& t, const logic::PolicySet& set,
                            const std::vector<Expr>& facts) {
  PolicyTerms out(t.ctx());
  std::vector<Literal> literals;
  for (std::size_t p = 0; p < set.policies.size(); ++p) {
    out.fired.push_back(encode_formula(t, set.policies[p].condition, facts));
    for (const auto& l : set.policies[p].head)
      literals.push_back({static_cast<int>(p), set.policies[p].level, l});
  }
  auto fired = [&](const Literal& l) { return out.fired[static_cast<std::size_t>(l.policy)]; };
  // live(a): a fired and no clashing literal fired at a strictly higher level.
  std::vector<Expr> live;
  for (const Literal& a : literals) {
    Expr defeated = t.truth(false);
    for (const Literal& b : literals) {
      if (b.level > a.level && logic::clashes(set, a.literal, b.literal))
        defeated = t.disj(defeated, fired(b));
    }
    live.push_back(t.conj(fired(a), t.neg(defeated)));
  }
  out.any_conflict = t.truth(false);
  for (std::size_t x = 0; x < set.actions.size(); ++x) {
    Expr conflict = t.truth(false), obliged = t.truth(false), forbidden = t.truth(false),
         permitted = t.truth(false);
    for (std::size_t i = 0; i < literals.size(); ++i) {
      const auto& a = literals[i].literal;
      if (a.action != static_cast<int>(x)) continue;
      for (std::size_t j = 0; j < literals.size(); ++j) {
        if (logic::clashes(set, a, literals[j].literal))
          conflict = t.disj(conflict, t.conj(live[i], live[j]));
      }
      if (a.modality == logic::Modality::Obligation) {
        Expr& target = a.positive ? obliged : forbidden;
        target = t.disj(target, live[i]);
      } else if (a.positive) {
        permitted = t.disj(permitted, live[i]);
      }
    }
    using S = logic::ActionStatus;
    auto code = [&](S s) { return t.bv(static_cast<int>(s), 3); };
    Expr status = t.ite(permitted, code(S::Permitted), code(S::Unregulated));
    status = t.ite(forbidden, code(S::Forbidden), status);
    status = t.ite(obliged, code(S::Obliged), status);
    status = t.ite(conflict, code(S::Conflict), status);
    out.status.push_back(status);
    out.blocked.push_back(t.disj(conflict, t.conj(forbidden, t.neg(obliged))));
    out.any_conflict = t.disj(out.any_conflict, conflict);
  }
  return out;
}

}  // namespace pdbt::mc::symbolic
