// The bit-level circuit of a mission (aiger.hpp): the relation of one tick, bit-blasted by Z3,
// as an and-inverter graph.
#include "pdbt/mc/aiger.hpp"

#include <memory>
#include <mutex>
#include <stdexcept>
#include <unordered_set>

#include "aig_builder.hpp"
#include "held_numbers.hpp"
#include "pdbt/mc/diagnostic_codes.hpp"
#include "symbolic_relation.hpp"

namespace pdbt::mc {
namespace {

using symbolic::Expr;

logic::Result<std::string> failure(const std::string& message) {
  logic::Result<std::string> r;
  r.diagnostics.push_back(
      {logic::Severity::Error, {}, "aiger export: " + message, {}, codes::kAigerUnsupported});
  return r;
}

// The symbol of a tick input: `fact ATOM` for the environment's choice (the unrolling names it
// r_t0_fA), `number NAME[B]` for bit B of a held number's value as its word stores it (value -
// low, symbolic_numbers.hpp; r_t0_numK@B for the K-th held number), the Z3 name otherwise (oracle
// answers, the hit literals).
std::string input_name(const Expr& c, const McModel& model) {
  std::string name = c.decl().name().str();
  const std::string fact = "r_t0_f", number = "r_t0_num";
  const auto at = name.find('@');
  if (name.rfind(fact, 0) == 0 && at == std::string::npos) {
    auto atom = std::stoul(name.substr(fact.size()));
    return "fact " + model.spec().policies->atoms[atom].name;
  }
  if (name.rfind(number, 0) == 0 && at != std::string::npos) {
    auto held = std::stoul(name.substr(number.size(), at - number.size()));
    auto n = static_cast<std::size_t>(model.held_numbers().numbers()[held]);
    return "number " + model.spec().policies->numbers[n].name + "[" + name.substr(at + 1) + "]";
  }
  return name;
}

Aig build(const McModel& model, const symbolic::BitRelation& b, const AigerOptions& options) {
  auto names = symbolic::word_names(model);
  aiger::AigBuilder g;
  std::unordered_set<unsigned> state_bits;
  for (const auto& w : b.current) {
    for (const Expr& bit : w) state_bits.insert(bit.id());
  }
  std::unordered_set<unsigned> next_bits;
  for (std::size_t w = 0; w < b.next.size(); ++w) {
    for (std::size_t i = 0; i < b.next[w].size(); ++i) {
      g.input("next " + names[w] + "[" + std::to_string(i) + "]", &b.next[w][i]);
      next_bits.insert(b.next[w][i].id());
    }
  }
  for (const Expr& c : symbolic::free_constants(b.tick && b.continues)) {
    if (!state_bits.count(c.id()) && !next_bits.count(c.id())) g.input(input_name(c, model), &c);
  }
  for (std::size_t w = 0; w < b.current.size(); ++w) {
    for (std::size_t i = 0; i < b.current[w].size(); ++i)
      g.latch(names[w] + "[" + std::to_string(i) + "]", &b.current[w][i], b.initial[w][i]);
  }
  const std::uint32_t valid = g.latch("valid", nullptr, true) ^ 1;  // stored negated: starts at 1
  const std::uint32_t tick = g.literal(b.tick);
  const std::uint32_t step = g.conj(valid, tick);
  std::size_t latch = 0;
  for (std::size_t w = 0; w < b.current.size(); ++w) {
    for (std::size_t i = 0; i < b.current[w].size(); ++i)
      g.set_latch_next(latch++, g.literal(b.next[w][i]) ^ (b.initial[w][i] ? 1u : 0u));
  }
  g.set_latch_next(latch, g.conj(step, g.literal(b.continues)) ^ 1);
  const auto& props = model.spec().properties->properties;
  for (std::size_t p = 0; p < props.size(); ++p) {
    if (options.property && *options.property != p) continue;
    g.output(props[p].name, g.conj(step, g.literal(b.hit[p])));
  }
  return g.aig();
}

void binary_number(std::string& out, std::uint32_t x) {
  while (x & ~0x7fu) {
    out += static_cast<char>((x & 0x7f) | 0x80);
    x >>= 7;
  }
  out += static_cast<char>(x);
}

std::string write(const Aig& aig, bool binary) {
  std::string out = std::string(binary ? "aig " : "aag ") + std::to_string(aig.max_var()) + " " +
                    std::to_string(aig.inputs) + " " + std::to_string(aig.latches.size()) + " " +
                    std::to_string(aig.outputs.size()) + " " + std::to_string(aig.ands.size()) +
                    "\n";
  if (!binary) {
    for (std::uint32_t i = 1; i <= aig.inputs; ++i) out += std::to_string(2 * i) + "\n";
  }
  for (std::size_t l = 0; l < aig.latches.size(); ++l) {
    if (!binary) out += std::to_string(2 * (aig.inputs + l + 1)) + " ";
    out += std::to_string(aig.latches[l].next) + "\n";
  }
  for (std::uint32_t o : aig.outputs) out += std::to_string(o) + "\n";
  for (const Aig::And& a : aig.ands) {
    if (binary) {
      binary_number(out, a.lhs - a.rhs0);
      binary_number(out, a.rhs0 - a.rhs1);
    } else {
      out += std::to_string(a.lhs) + " " + std::to_string(a.rhs0) + " " + std::to_string(a.rhs1) +
             "\n";
    }
  }
  auto symbols = [&](char kind, const std::vector<std::string>& names) {
    for (std::size_t i = 0; i < names.size(); ++i)
      out += kind + std::to_string(i) + " " + logic::printable(names[i]) + "\n";
  };
  symbols('i', aig.input_names);
  symbols('l', aig.latch_names);
  symbols('o', aig.output_names);
  out +=
      "c\npdbt: outputs are bad states (violated / witnessed); latch 'valid' folds the "
      "constraints\n";
  return out;
}

// Z3 4.8.12 takes time quadratic in the depth of the terms a context held to destroy it, even
// when they are all released: a chain of 5,000 nested terms costs 8 s; the relation of a 24-node
// Nav2 recovery tree 11.7 s of a 12.3 s export. A context that held a large circuit is kept,
// unreachable but not freed, until the process ends, as the symbolic engines keep one after a
// stopped query; the list itself is never destroyed, or exit would pay the same cost.
constexpr std::size_t kKeptContextGates = 20000;

void keep_until_exit(std::unique_ptr<z3::context> ctx) {
  static std::mutex mutex;
  static auto* kept = new std::vector<std::unique_ptr<z3::context>>();
  std::lock_guard<std::mutex> lock(mutex);
  kept->push_back(std::move(ctx));
}

logic::Result<std::string> export_circuit(z3::context& ctx, const McModel& model,
                                          const AigerOptions& options, std::size_t& gates) {
  const McSpec& spec = model.spec();
  symbolic::TickEncoder encoder(ctx, *spec.tree, static_cast<int>(spec.policies->atoms.size()),
                                static_cast<int>(spec.policies->actions.size()));
  if (const std::string why = symbolic::refusal(model, encoder); !why.empty()) return failure(why);
  symbolic::TransitionRelation r = symbolic::encode_relation(ctx, model, encoder);
  symbolic::BitRelation b = symbolic::bit_blast(ctx, r);
  Aig aig = build(model, b, options);
  gates = aig.ands.size();
  logic::Result<std::string> out;
  out.value = write(aig, options.binary);
  return out;
}

}  // namespace

logic::Result<std::string> to_aiger(const McModel& model, const AigerOptions& options) {
  auto ctx = std::make_unique<z3::context>();
  std::size_t gates = 0;
  try {
    logic::Result<std::string> out = export_circuit(*ctx, model, options, gates);
    if (gates > kKeptContextGates) keep_until_exit(std::move(ctx));
    return out;
  } catch (const z3::exception& e) {
    return failure(std::string("Z3 error: ") + e.msg());
  } catch (const std::runtime_error& e) {
    return failure(e.what());
  }
}

}  // namespace pdbt::mc
