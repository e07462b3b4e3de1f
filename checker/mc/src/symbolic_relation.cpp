// The transition relation of one tick (symbolic_relation.hpp).
#include "symbolic_relation.hpp"

#include <map>
#include <unordered_set>

#include "symbolic_unroll.hpp"

namespace pdbt::mc::symbolic {

namespace {
Expr conjunction(z3::context& ctx, const z3::expr_vector& all, unsigned from, unsigned to) {
  z3::expr_vector part(ctx);
  for (unsigned i = from; i < to; ++i) part.push_back(all[static_cast<int>(i)]);
  return part.empty() ? ctx.bool_val(true) : z3::mk_and(part);
}
}  // namespace

TransitionRelation encode_relation(z3::context& ctx, const McModel& model, TickEncoder& encoder) {
  // The unrolling asserts what a tick requires; a scratch solver collects it as formulas.
  z3::solver scratch(ctx);
  Unrolling u(ctx, scratch, model, encoder, false, "r_");
  u.extend();
  const unsigned tick_size = scratch.assertions().size();
  u.commit(false);
  z3::expr_vector all = scratch.assertions();
  TransitionRelation r(ctx);
  r.current = u.state(0);
  r.next = u.state(1);
  r.widths = u.widths();
  r.tick = conjunction(ctx, all, 0, tick_size);
  r.continues = conjunction(ctx, all, tick_size, all.size());
  r.hit = u.tick(0).hit;
  auto init = model.initial_state();
  for (std::size_t i = 0; i < init.size(); ++i)
    r.initial.push_back(u.terms().bv(init[i], r.widths[i]));
  return r;
}

namespace {
// Every bit-vector constant of `e` as a concatenation of Boolean bits (named `NAME@i`); the
// bits of the state words are recorded in `bits` (per constant id).
Expr split_bits(z3::context& ctx, const Expr& e, std::map<unsigned, std::vector<Expr>>& bits) {
  z3::expr_vector from(ctx), to(ctx);
  for (const Expr& c : free_constants(e)) {
    if (!c.is_bv()) continue;
    auto& b = bits[c.id()];
    if (b.empty()) {
      for (unsigned i = 0; i < c.get_sort().bv_size(); ++i)
        b.push_back(ctx.bool_const((c.decl().name().str() + "@" + std::to_string(i)).c_str()));
    }
    Expr word = z3::ite(b[0], ctx.bv_val(1, 1), ctx.bv_val(0, 1));
    for (std::size_t i = 1; i < b.size(); ++i)
      word = z3::concat(z3::ite(b[i], ctx.bv_val(1, 1), ctx.bv_val(0, 1)), word);
    from.push_back(c);
    to.push_back(word);
  }
  Expr out = e;
  return out.substitute(from, to);
}

Expr blast(z3::context& ctx, const Expr& e) {
  z3::goal g(ctx);
  g.add(e);
  z3::tactic t =
      z3::tactic(ctx, "simplify") & z3::tactic(ctx, "bit-blast") & z3::tactic(ctx, "simplify");
  z3::apply_result r = t(g);
  z3::expr_vector all(ctx);
  for (unsigned i = 0; i < r.size(); ++i) all.push_back(r[static_cast<int>(i)].as_expr());
  return all.size() == 1 ? all[0] : z3::mk_or(all);
}
}  // namespace

BitRelation bit_blast(z3::context& ctx, const TransitionRelation& r) {
  std::map<unsigned, std::vector<Expr>> bits;
  BitRelation b(ctx);
  Expr tick = split_bits(ctx, r.tick, bits);
  Expr continues = split_bits(ctx, r.continues, bits);
  auto state_bits = [&](const std::vector<Expr>& words) {
    std::vector<std::vector<Expr>> out;
    for (const Expr& w : words) {
      auto& wb = bits[w.id()];
      if (wb.empty()) {  // a word no formula mentions
        for (unsigned i = 0; i < w.get_sort().bv_size(); ++i)
          wb.push_back(ctx.bool_const((w.decl().name().str() + "@" + std::to_string(i)).c_str()));
      }
      out.push_back(wb);
    }
    return out;
  };
  b.current = state_bits(r.current);
  b.next = state_bits(r.next);
  for (const Expr& v : r.initial) {
    std::uint64_t value = 0;
    v.is_numeral_u64(value);
    std::vector<bool> word;
    for (unsigned i = 0; i < v.get_sort().bv_size(); ++i) word.push_back((value >> i) & 1);
    b.initial.push_back(word);
  }
  // One goal for both, or the successor's words, which both mention, are blasted twice without
  // sharing (1.8M gates instead of 0.6M for a 45-node Nav2 tree): `continues` becomes a fresh
  // Boolean that the tick defines.
  b.continues = ctx.bool_const("continues");
  b.tick = blast(ctx, tick && b.continues == continues);
  b.hit = r.hit;
  return b;
}

std::vector<Expr> free_constants(const Expr& e) {
  std::vector<Expr> out;
  std::unordered_set<unsigned> seen;
  std::vector<Expr> todo{e};
  while (!todo.empty()) {
    Expr x = todo.back();
    todo.pop_back();
    if (!seen.insert(x.id()).second || !x.is_app()) continue;
    if (x.is_const() && x.decl().decl_kind() == Z3_OP_UNINTERPRETED) {
      out.push_back(x);
      continue;
    }
    for (unsigned i = 0; i < x.num_args(); ++i) todo.push_back(x.arg(i));
  }
  return out;
}

std::vector<std::string> word_names(const McModel& model) {
  const bt::Tree& tree = *model.spec().tree;
  const McLayout& l = model.layout();
  std::vector<std::string> names(static_cast<std::size_t>(l.words));
  for (const bt::Node& n : tree.nodes) {
    auto i = static_cast<std::size_t>(&n - tree.nodes.data());
    names[i] = "status(" + n.path + ")";
    auto maxima = bt::memory_maxima(n);
    for (std::size_t j = 0; j < maxima.size(); ++j)
      names[static_cast<std::size_t>(n.memory) + j] = n.path + ".memory[" + std::to_string(j) + "]";
  }
  std::size_t w = static_cast<std::size_t>(tree.status_words + tree.memory_words);
  for (const std::string& key : tree.keys) names[w++] = key;
  for (std::size_t k = 0; k < tree.type_init.size(); ++k)
    names[w++] = "type[" + std::to_string(k) + "]";
  for (int k = 0; k < tree.sequence_words; ++k) names[w++] = "sequence[" + std::to_string(k) + "]";
  if (tree.wake_words) names[w++] = "wake-up";
  for (std::size_t a = 0; a < l.persistent_atoms.size(); ++a)
    names[static_cast<std::size_t>(l.persistent_begin) + a] =
        model.spec().policies->atoms[static_cast<std::size_t>(l.persistent_atoms[a])].name;
  auto numbers = NumberTerms(model).names();
  std::copy(numbers.begin(), numbers.end(), names.begin() + l.number_begin);
  for (const bt::Property& p : model.spec().properties->properties) {
    if (p.counter >= 0)
      names[static_cast<std::size_t>(l.counter_begin + p.counter)] = "pending(" + p.name + ")";
  }
  names[static_cast<std::size_t>(l.tick_word)] = "ticks";
  return names;
}

}  // namespace pdbt::mc::symbolic
