// McModel's transition system, unrolled in Z3 (symbolic_unroll.hpp). Every rule here is the
// symbolic twin of McModel::for_each_transition and bt::monitor_tick.
#include "symbolic_unroll.hpp"

#include <algorithm>

namespace pdbt::mc::symbolic {

namespace {
constexpr unsigned kCounterBits = 16;  // bt::MonitorState counters are uint16

struct View {
  const std::vector<Expr>* facts;
  const PolicyTerms* policy;
  const TickOutputs* out;
  Expr tick;  // 32-bit
  const bt::Tree* tree;
};

Expr compare(const Terms& t, const Expr& lhs32, bt::Compare op, std::int32_t value) {
  Expr rhs = t.bv(value, 32);
  switch (op) {
    case bt::Compare::Eq:
      return t.eq(lhs32, rhs);
    case bt::Compare::Ne:
      return t.neg(t.eq(lhs32, rhs));
    case bt::Compare::Lt:
      return t.fold(lhs32 < rhs);
    case bt::Compare::Le:
      return t.fold(lhs32 <= rhs);
    case bt::Compare::Gt:
      return t.fold(lhs32 > rhs);
    case bt::Compare::Ge:
      return t.fold(lhs32 >= rhs);
  }
  return t.truth(false);
}

// bt::evaluate_node over symbolic tick outputs.
Expr formula_node(const Terms& t, const bt::Formula& f, int index, const View& v) {
  const bt::FormulaNode& n = f.nodes[static_cast<std::size_t>(index)];
  auto status_is = [&](logic::ActionStatus s) {
    return t.eq(v.policy->status[static_cast<std::size_t>(n.index)], t.bv(static_cast<int>(s), 3));
  };
  auto sub = [&](int i) { return formula_node(t, f, i, v); };
  using logic::ActionStatus;
  switch (n.op) {
    case bt::FormulaOp::True:
      return t.truth(true);
    case bt::FormulaOp::False:
      return t.truth(false);
    case bt::FormulaOp::Atom:
      return (*v.facts)[static_cast<std::size_t>(n.index)];
    case bt::FormulaOp::Forbidden:
      return status_is(ActionStatus::Forbidden);
    case bt::FormulaOp::Obliged:
      return status_is(ActionStatus::Obliged);
    case bt::FormulaOp::Permitted:
      return t.disj(status_is(ActionStatus::Permitted), status_is(ActionStatus::Obliged));
    case bt::FormulaOp::Conflict:
      return status_is(ActionStatus::Conflict);
    case bt::FormulaOp::AnyConflict:
      return v.policy->any_conflict;
    case bt::FormulaOp::Executing:
      return v.out->executing[static_cast<std::size_t>(n.index)];
    case bt::FormulaOp::NodeStatus:
      return compare(t, t.zext32(v.out->returned[static_cast<std::size_t>(n.index)]), n.compare,
                     n.value);
    case bt::FormulaOp::Ticks:
      return compare(t, v.tick, n.compare, n.value);
    case bt::FormulaOp::Variable: {
      auto word = static_cast<std::size_t>(v.tree->status_words + v.tree->memory_words + n.index);
      return compare(t, v.out->words[word], n.compare, n.value);
    }
    case bt::FormulaOp::TickEnded:
      return t.neg(v.out->error);
    case bt::FormulaOp::Not:
      return t.neg(sub(n.lhs));
    case bt::FormulaOp::And:
      return t.conj(sub(n.lhs), sub(n.rhs));
    case bt::FormulaOp::Or:
      return t.disj(sub(n.lhs), sub(n.rhs));
    case bt::FormulaOp::Implies:
      return t.disj(t.neg(sub(n.lhs)), sub(n.rhs));
    case bt::FormulaOp::Iff:
      return sub(n.lhs) == sub(n.rhs);
  }
  return t.truth(false);
}

Expr formula(const Terms& t, const bt::Formula& f, const View& v) {
  return f.empty() ? t.truth(false) : formula_node(t, f, f.root, v);
}
}  // namespace

Unrolling::Unrolling(z3::context& ctx, z3::solver& solver, const McModel& model,
                     TickEncoder& encoder, bool from_initial, const char* name)
    : ctx_(ctx),
      solver_(solver),
      model_(model),
      encoder_(encoder),
      t_(ctx),
      name_(name),
      numbers_(model) {
  const McLayout& l = model.layout();
  widths_ = encoder.widths();
  widths_.resize(static_cast<std::size_t>(l.words), 1);
  auto number_widths = numbers_.widths();
  std::copy(number_widths.begin(), number_widths.end(), widths_.begin() + l.number_begin);
  for (int c = 0; c < l.counter_count; ++c)
    widths_[static_cast<std::size_t>(l.counter_begin + c)] = kCounterBits;
  widths_[static_cast<std::size_t>(l.tick_word)] = bits_for(l.tick_cap);
  if (from_initial) {
    std::vector<Expr> s;
    auto init = model.initial_state();
    for (std::size_t i = 0; i < init.size(); ++i) s.push_back(t_.bv(init[i], widths_[i]));
    states_.push_back(s);
  } else {
    states_.push_back(fresh_state(name_ + "s0_"));
  }
}

std::vector<Expr> Unrolling::fresh_state(const std::string& name) {
  std::vector<Expr> s;
  for (std::size_t i = 0; i < widths_.size(); ++i)
    s.push_back(ctx_.bv_const((name + std::to_string(i)).c_str(), widths_[i]));
  return s;
}

Expr Unrolling::tick_view(const std::vector<Expr>& s) const {
  const McLayout& l = model_.layout();
  Expr tick = t_.zext32(s[static_cast<std::size_t>(l.tick_word)]);
  Expr next = t_.fold(tick + t_.bv(1, 32));
  return t_.ite(t_.fold(next > t_.bv(l.tick_cap, 32)), t_.bv(l.tick_cap, 32), next);
}

void Unrolling::extend() {
  const McSpec& spec = model_.spec();
  const McLayout& l = model_.layout();
  const std::vector<Expr>& s = states_.back();
  const std::string prefix = name_ + "t" + std::to_string(ticks_.size()) + "_";
  const bt::Tree& tree = *spec.tree;
  // (1) The environment's choice, within the dynamics and the ontology.
  std::vector<Expr> facts;
  Expr first = t_.eq(s[static_cast<std::size_t>(l.tick_word)], t_.bv(0, widths_[l.tick_word]));
  for (std::size_t a = 0; a < spec.dynamics.size(); ++a) {
    Expr f = ctx_.bool_const((prefix + "f" + std::to_string(a)).c_str());
    facts.push_back(f);
    auto it = std::find(l.persistent_atoms.begin(), l.persistent_atoms.end(), static_cast<int>(a));
    if (it == l.persistent_atoms.end()) continue;  // free, operator: any value
    Expr stored = t_.eq(s[static_cast<std::size_t>(l.persistent_begin) +
                          static_cast<std::size_t>(it - l.persistent_atoms.begin())],
                        t_.bv(1, 1));
    switch (spec.dynamics[a]) {
      case Dynamics::Sticky:
        solver_.add(t_.disj(t_.disj(first, t_.neg(stored)), f));
        break;
      case Dynamics::Fixed:
        solver_.add(t_.disj(first, f == stored));
        break;
      case Dynamics::Never:
        solver_.add(t_.ite(first, t_.neg(f), f == stored));
        break;
      case Dynamics::Free:  // not persistent: skipped above
      case Dynamics::Operator:
        break;
    }
  }
  std::vector<Expr> chosen;
  std::vector<Expr> numbers = numbers_.choose(t_, s, first, prefix, facts, chosen);
  for (const Expr& c : chosen) solver_.add(c);
  solver_.add(situation(t_, *spec.policies, facts));
  // (2) the policies, (3) the tree.
  PolicyTerms policy = encode_policies(t_, *spec.policies, facts);
  TickInputs in;
  in.words.assign(s.begin(), s.begin() + l.tree_words);
  in.facts = facts;
  in.blocked = policy.blocked;
  TickOutputs out = encoder_.encode(in, prefix);
  for (const Expr& d : out.domain) solver_.add(d);
  // (4) the monitor.
  EncodedTick tick(ctx_);
  Expr completed = t_.disj(t_.eq(out.root, t_.bv(static_cast<int>(bt::Status::Success), 3)),
                           t_.eq(out.root, t_.bv(static_cast<int>(bt::Status::Failure), 3)));
  tick.last = t_.disj(out.error, spec.repeat ? t_.truth(false) : completed);
  View view{&facts, &policy, &out, tick_view(s), &tree};
  std::vector<Expr> counters;
  for (int c = 0; c < l.counter_count; ++c)
    counters.push_back(s[static_cast<std::size_t>(l.counter_begin + c)]);
  for (const bt::Property& p : spec.properties->properties) {
    encoder_.check_time();
    Expr hit = t_.truth(false);
    if (p.form == bt::PropertyForm::Always) {
      hit = t_.neg(formula(t_, p.formula, view));
    } else if (p.form == bt::PropertyForm::Reachable) {
      hit = formula(t_, p.formula, view);
    } else {
      Expr& c = counters[static_cast<std::size_t>(p.counter)];
      auto k = [&](std::int64_t v) { return t_.bv(v, kCounterBits); };
      Expr q = formula(t_, p.response, view);
      Expr aged = t_.ite(t_.eq(c, k(0)), c, t_.fold(c + k(1)));
      Expr triggered = t_.conj(t_.eq(aged, k(0)), formula(t_, p.formula, view));
      Expr pending = t_.ite(triggered, k(1), aged);
      Expr open = t_.conj(t_.neg(q), t_.neg(t_.eq(pending, k(0))));
      Expr due = t_.fold(z3::uge(pending - k(1), k(p.within)));
      hit = t_.conj(open, t_.disj(due, tick.last));
      c = t_.ite(t_.disj(q, hit), k(0), pending);
    }
    Expr literal = ctx_.bool_const((prefix + "hit_" + p.name).c_str());
    solver_.add(literal == hit);
    tick.hit.push_back(literal);
  }
  // (5) the successor.
  tick.next = out.words;
  for (int atom : l.persistent_atoms)
    tick.next.push_back(
        t_.ite(out.next_facts[static_cast<std::size_t>(atom)], t_.bv(1, 1), t_.bv(0, 1)));
  numbers_.next(t_, numbers, out, tick.next);
  for (const Expr& c : counters) tick.next.push_back(c);
  tick.next.push_back(t_.narrow(view.tick, widths_[static_cast<std::size_t>(l.tick_word)]));
  ticks_.push_back(tick);
}

void Unrolling::commit(bool distinct) {
  const EncodedTick& tick = ticks_.back();
  solver_.add(t_.neg(tick.last));
  std::vector<Expr> s = fresh_state(name_ + "s" + std::to_string(states_.size()) + "_");
  for (std::size_t i = 0; i < s.size(); ++i) {
    encoder_.check_time();  // a wide tick's successor words are large terms to assert
    solver_.add(s[i] == tick.next[i]);
  }
  if (distinct) {
    for (const auto& earlier : states_) {
      encoder_.check_time();
      Expr differs = t_.truth(false);
      for (std::size_t i = 0; i < s.size(); ++i) differs = t_.disj(differs, s[i] != earlier[i]);
      solver_.add(differs);
    }
  }
  auto c = candidates(s);
  for (int k : kept_) solver_.add(c[static_cast<std::size_t>(k)]);
  states_.push_back(s);
}

std::vector<Expr> Unrolling::candidates(const std::vector<Expr>& s) const {
  const McLayout& l = model_.layout();
  std::vector<Expr> out;
  auto maxima = word_maxima(*model_.spec().tree);
  for (std::size_t i = 0; i < maxima.size(); ++i) {
    if (maxima[i] >= 0 && bits_for(maxima[i]) == widths_[i] && maxima[i] + 1 < (1ll << widths_[i]))
      out.push_back(z3::ule(s[i], t_.bv(maxima[i], widths_[i])));
  }
  const auto& limits = model_.spec().properties->counter_limits;
  for (int c = 0; c < l.counter_count; ++c)
    out.push_back(z3::ule(s[static_cast<std::size_t>(l.counter_begin + c)],
                          t_.bv(limits[static_cast<std::size_t>(c)], kCounterBits)));
  out.push_back(z3::ule(s[static_cast<std::size_t>(l.tick_word)],
                        t_.bv(l.tick_cap, widths_[static_cast<std::size_t>(l.tick_word)])));
  numbers_.candidates(t_, s, out);
  return out;
}

void Unrolling::assume_invariants(const std::vector<int>& kept) {
  kept_ = kept;
  for (const auto& s : states_) {
    auto c = candidates(s);
    for (int k : kept_) solver_.add(c[static_cast<std::size_t>(k)]);
  }
}

std::vector<std::vector<std::int32_t>> Unrolling::path(const z3::model& m) const {
  const McLayout& l = model_.layout();
  std::vector<std::vector<std::int32_t>> out;
  for (const auto& s : states_) {
    std::vector<std::int32_t> words;
    for (const Expr& w : s) {
      std::uint64_t v = 0;
      m.eval(w, true).is_numeral_u64(v);
      words.push_back(static_cast<std::int32_t>(static_cast<std::uint32_t>(v)));
    }
    const bool first = words[static_cast<std::size_t>(l.tick_word)] == 0;
    for (int i = l.number_begin; i < l.number_begin + l.number_words; ++i) {
      auto& word = words[static_cast<std::size_t>(i)];
      word = numbers_.decode(i, static_cast<std::uint32_t>(word), first);
    }
    out.push_back(std::move(words));
  }
  return out;
}

}  // namespace pdbt::mc::symbolic
