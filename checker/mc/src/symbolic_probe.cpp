// SymbolicTickProbe: one encoded tick, evaluated on concrete inputs in Z3.
#include "symbolic_probe.hpp"

#include <map>
#include <optional>
#include <sstream>

#include "pdbt/logic/evaluator.hpp"
#include "symbolic_encoder.hpp"

namespace pdbt::mc {

using symbolic::Expr;

struct SymbolicTickProbe::Impl {
  const bt::Tree& tree;
  const logic::PolicySet& policies;
  mutable z3::context ctx;
  symbolic::Terms t{ctx};
  symbolic::TickEncoder encoder;
  std::vector<Expr> words, facts;
  symbolic::TickOutputs out{ctx};
  symbolic::PolicyTerms policy{ctx};
  mutable z3::solver solver{ctx};

  Impl(const bt::Tree& tr, const logic::PolicySet& p)
      : tree(tr),
        policies(p),
        encoder(ctx, tr, static_cast<int>(p.atoms.size()), static_cast<int>(p.actions.size())) {
    if (!encoder.unsupported().empty()) return;
    symbolic::TickInputs in;
    for (std::size_t i = 0; i < tree.state_words(); ++i)
      words.push_back(ctx.bv_const(("w" + std::to_string(i)).c_str(), encoder.widths()[i]));
    for (std::size_t a = 0; a < p.atoms.size(); ++a)
      facts.push_back(ctx.bool_const(("f" + std::to_string(a)).c_str()));
    policy = symbolic::encode_policies(t, p, facts);
    in.words = words;
    in.facts = facts;
    in.blocked = policy.blocked;
    out = encoder.encode(in, "");
    for (const Expr& d : out.domain) solver.add(d);
  }

  std::string compare(const bt::TreeState& state, const logic::Valuation& values,
                      const std::vector<bt::OracleChoice>& choices, const bt::TreeState& next,
                      const bt::TickResult& result) const;
};

namespace {
std::uint64_t value_of(const z3::model& m, const Expr& e) {
  Expr v = m.eval(e, true);
  if (v.is_bool()) return v.is_true() ? 1 : 0;
  std::uint64_t x = 0;
  v.is_numeral_u64(x);
  return x;
}

std::uint64_t word_bits(std::int32_t value, unsigned width) {
  std::uint64_t mask = width >= 32 ? 0xffffffffull : (1ull << width) - 1;
  return static_cast<std::uint32_t>(value) & mask;
}
}  // namespace

std::string SymbolicTickProbe::Impl::compare(const bt::TreeState& state,
                                             const logic::Valuation& values,
                                             const std::vector<bt::OracleChoice>& choices,
                                             const bt::TreeState& next,
                                             const bt::TickResult& result) const {
  solver.push();
  for (std::size_t i = 0; i < words.size(); ++i) {
    const unsigned width = encoder.widths()[i];
    if (word_bits(state.words[i], width) != static_cast<std::uint32_t>(state.words[i]))
      return solver.pop(), "word " + std::to_string(i) + " = " + std::to_string(state.words[i]) +
                               " does not fit in " + std::to_string(width) + " bits";
    solver.add(words[i] == t.bv(state.words[i], width));
  }
  for (std::size_t a = 0; a < facts.size(); ++a) solver.add(facts[a] == t.truth(values[a]));
  // The k-th question of a node is its k-th entry in `choices`.
  std::map<int, int> asked;
  std::map<std::pair<int, int>, const bt::OracleChoice*> answer;
  for (const auto& c : choices) answer[{c.node, asked[c.node]++}] = &c;
  for (const auto& v : out.oracle) {
    auto it = answer.find({v.node, v.occurrence});
    if (it == answer.end()) continue;
    const bt::OracleChoice& c = *it->second;
    solver.add(v.gate ? v.var == t.truth(c.open) : v.var == t.bv(static_cast<int>(c.outcome), 3));
  }
  // Expected values, term by term.
  std::vector<std::pair<Expr, std::uint64_t>> expected;
  std::vector<std::string> names;
  auto expect = [&](const Expr& e, std::uint64_t v, std::string name) {
    expected.emplace_back(e, v);
    names.push_back(std::move(name));
  };
  for (std::size_t i = 0; i < words.size(); ++i)
    expect(out.words[i], word_bits(next.words[i], encoder.widths()[i]),
           "next word " + std::to_string(i));
  for (std::size_t n = 0; n < tree.nodes.size(); ++n)
    expect(out.returned[n], static_cast<std::uint64_t>(result.returned[n]),
           "return of node " + std::to_string(n) + " '" + tree.nodes[n].path + "'");
  for (std::size_t x = 0; x < out.executing.size(); ++x)
    expect(out.executing[x], result.executing[x] ? 1 : 0,
           "executing(" + policies.actions[x].name + ")");
  for (std::size_t a = 0; a < out.next_facts.size(); ++a)
    expect(out.next_facts[a], result.next_facts[a] ? 1 : 0, "next fact " + policies.atoms[a].name);
  expect(out.error, result.ok() ? 0 : 1, "error flag");
  expect(out.root, static_cast<std::uint64_t>(result.root), "root return");
  // The numbers leaves set, as detail::HeldNumbers::sets_of reads the tick's events.
  std::vector<std::optional<std::int64_t>> sets(out.number_set.size());
  for (const bt::TickEvent& e : result.events) {
    if (e.status != bt::Status::Success) continue;
    for (const bt::NumberSet& s : tree.nodes[static_cast<std::size_t>(e.node)].leaf.sets)
      sets[static_cast<std::size_t>(s.number)] = s.value.floor();
  }
  for (std::size_t n = 0; n < sets.size(); ++n) {
    const std::string number = policies.numbers[n].name;
    expect(out.number_set[n], sets[n] ? 1 : 0, "a leaf sets " + number);
    if (sets[n])
      expect(out.number_value[n], static_cast<std::uint32_t>(*sets[n]),
             "the value set to " + number);
  }
  logic::Evaluation eval = logic::Evaluator(policies).evaluate(values);
  for (std::size_t x = 0; x < policy.status.size(); ++x)
    expect(policy.status[x], static_cast<std::uint64_t>(eval.status[x]),
           "status of " + policies.actions[x].name);
  expect(policy.any_conflict, eval.unresolved.empty() ? 0 : 1, "any conflict");

  // Fast path: substitute the inputs into all outputs at once (one concatenated term) and
  // simplify; a numeral means every output is determined by the fixed inputs.
  std::string why;
  z3::model model(ctx);
  auto bind = [&model](const Expr& var, Expr value) {
    z3::func_decl d = var.decl();
    model.add_const_interp(d, value);
  };
  for (std::size_t i = 0; i < words.size(); ++i)
    bind(words[i], t.bv(state.words[i], encoder.widths()[i]));
  for (std::size_t a = 0; a < facts.size(); ++a) bind(facts[a], t.truth(values[a]));
  for (const auto& v : out.oracle) {
    auto it = answer.find({v.node, v.occurrence});
    if (it == answer.end()) continue;
    bind(v.var,
         v.gate ? t.truth(it->second->open) : t.bv(static_cast<int>(it->second->outcome), 3));
  }
  std::vector<unsigned> widths;
  Expr packed = t.bv(0, 1);
  for (const auto& [e, v] : expected) {
    Expr bits = e.is_bool() ? z3::ite(e, t.bv(1, 1), t.bv(0, 1)) : e;
    widths.push_back(bits.get_sort().bv_size());
    packed = z3::concat(packed, bits);
  }
  Expr value = model.eval(packed, false);
  if (value.is_numeral()) {
    std::string binary = Z3_get_numeral_binary_string(ctx, value);
    unsigned total = packed.get_sort().bv_size();
    binary = std::string(total - binary.size(), '0') + binary;
    std::size_t at = 1;  // skip the leading pad bit
    for (std::size_t i = 0; i < expected.size() && why.empty(); ++i) {
      std::uint64_t got = std::stoull(binary.substr(at, widths[i]), nullptr, 2);
      at += widths[i];
      if (got != expected[i].second)
        why = names[i] + ": symbolic " + std::to_string(got) + ", executor " +
              std::to_string(expected[i].second);
    }
    solver.pop();
    return why;
  }
  // Slow path: the simplifier left a term; ask the solver for a model and for uniqueness.
  if (solver.check() != z3::sat) {
    why = "the fixed inputs are inconsistent with the encoding (oracle domain)";
  } else {
    z3::model m = solver.get_model();
    std::ostringstream diff;
    for (std::size_t i = 0; i < expected.size() && diff.tellp() == 0; ++i) {
      std::uint64_t got = value_of(m, expected[i].first);
      if (got != expected[i].second)
        diff << names[i] << ": symbolic " << got << ", executor " << expected[i].second;
    }
    why = diff.str();
    if (why.empty()) {
      Expr all = t.truth(true);
      for (const auto& [e, v] : expected)
        all =
            all && (e.is_bool() ? e == t.truth(v != 0)
                                : e == t.bv(static_cast<std::int64_t>(v), e.get_sort().bv_size()));
      solver.add(!all);
      if (solver.check() != z3::unsat) why = "the symbolic tick is not determined by its inputs";
    }
  }
  solver.pop();
  return why;
}

SymbolicTickProbe::SymbolicTickProbe(const bt::Tree& tree, const logic::PolicySet& policies)
    : impl_(std::make_unique<Impl>(tree, policies)) {}
SymbolicTickProbe::~SymbolicTickProbe() = default;

const std::string& SymbolicTickProbe::unsupported() const {
  return impl_->encoder.unsupported();
}

int SymbolicTickProbe::inner_ticks() const {
  return impl_->encoder.inner_ticks();
}

std::string SymbolicTickProbe::compare(const bt::TreeState& state, const logic::Valuation& facts,
                                       const std::vector<bt::OracleChoice>& choices,
                                       const bt::TreeState& next,
                                       const bt::TickResult& result) const {
  if (!unsupported().empty()) return unsupported();
  return impl_->compare(state, facts, choices, next, result);
}

}  // namespace pdbt::mc
