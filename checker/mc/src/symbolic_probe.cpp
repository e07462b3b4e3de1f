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

// The executor's answers bound in `model` to the places where the encoding asks (the state and
// the facts bound already): places in the encoding's order, and a place whose question is asked
// takes its node's next answer. A place not asked gets a fixed allowed value: the outputs must
// not depend on it. Returns how the encoding and the executor differ in the questions asked.
std::string bind_answers(const symbolic::Terms& t, const std::vector<symbolic::OracleVar>& oracle,
                         const std::vector<bt::OracleChoice>& choices, z3::model& model) {
  std::map<int, std::vector<const bt::OracleChoice*>> asked_of;
  for (const auto& c : choices) asked_of[c.node].push_back(&c);
  std::map<int, std::size_t> used;
  for (const auto& v : oracle) {
    Expr asked = model.eval(v.asked, false);
    if (!asked.is_true() && !asked.is_false())
      return "whether node " + std::to_string(v.node) + " asks at its place " +
             std::to_string(v.occurrence) + " is not fixed by the inputs and earlier answers";
    Expr value = v.gate ? t.truth(false) : t.bv(static_cast<int>(bt::Status::Failure), 3);
    for (bt::Status s : {bt::Status::Running, bt::Status::Success, bt::Status::Failure}) {
      if (!v.gate && bt::contains(v.allowed, s)) {
        value = t.bv(static_cast<int>(s), 3);
        break;
      }
    }
    if (asked.is_true()) {
      std::size_t& k = used[v.node];
      const auto& mine = asked_of[v.node];
      if (k == mine.size())
        return "the encoding asks node " + std::to_string(v.node) +
               " more often than the executor (" + std::to_string(k) + " times)";
      const bt::OracleChoice& c = *mine[k++];
      value = v.gate ? t.truth(c.open) : t.bv(static_cast<int>(c.outcome), 3);
    }
    z3::func_decl d = v.var.decl();
    model.add_const_interp(d, value);
  }
  for (const auto& [node, mine] : asked_of) {
    if (used[node] != mine.size())
      return "the executor asks node " + std::to_string(node) + " " + std::to_string(mine.size()) +
             " times, the encoding " + std::to_string(used[node]);
  }
  return {};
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
  z3::model model(ctx);
  auto bind = [&model](const Expr& var, Expr value) {
    z3::func_decl d = var.decl();
    model.add_const_interp(d, value);
  };
  for (std::size_t i = 0; i < words.size(); ++i)
    bind(words[i], t.bv(state.words[i], encoder.widths()[i]));
  for (std::size_t a = 0; a < facts.size(); ++a) bind(facts[a], t.truth(values[a]));
  std::string why = bind_answers(t, out.oracle, choices, model);
  if (!why.empty()) return solver.pop(), why;
  for (const auto& v : out.oracle) {
    if (model.eval(v.asked, true).is_true()) solver.add(v.var == model.eval(v.var, true));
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
