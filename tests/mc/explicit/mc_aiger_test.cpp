// The AIGER export (mc/aiger.hpp) read back and held to the executor: every transition of a
// random walk through McModel (the executor's ticks) is a step of the circuit with the same
// property outputs; and ABC's pdr (when berkeley-abc is installed) gives the explicit engine's
// verdict for every property of generated missions.
#include <gtest/gtest.h>

#include <z3++.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>

#include <unistd.h>

#include "pdbt/bt/number_dynamics.hpp"
#include "pdbt/bt/property.hpp"
#include "pdbt/mc/aiger.hpp"
#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/number_regions.hpp"
#include "random_models.hpp"

namespace pdbt::mc::test {
namespace {

struct Generated {
  symbolic_test::RandomModel model;
  bt::PropertySet properties;
  McSpec spec;
  std::shared_ptr<McModel> mc;
};

// Holds n0 (int [0, 6]): a drop in [0, 2] (at most 1 or 2, so that its word holds value - 0),
// an initial interval, leaves that set it; its comparisons are free atoms read through the
// regions, as spec_of makes them.
void hold_n0(std::mt19937& rng, Generated& g) {
  bt::NumberDynamics held;
  held.free = false;
  held.drop_min = static_cast<std::int64_t>(rng() % 2);
  held.drop_max = held.drop_min + logic::Rational(1);
  held.initial_min = static_cast<std::int64_t>(rng() % 5);
  held.initial_max = held.initial_min + logic::Rational(static_cast<std::int64_t>(rng() % 3));
  g.spec.numbers.assign(g.model.policies->numbers.size(), bt::NumberDynamics{});
  g.spec.numbers[0] = held;
  for (bt::Node& n : g.model.tree.nodes) {
    if (n.kind == bt::NodeKind::Action && rng() % 2 == 0)
      n.leaf.sets.push_back({0, logic::Rational(static_cast<std::int64_t>(rng() % 7))});
  }
  for (const auto& c : g.model.policies->comparisons)
    g.spec.dynamics[static_cast<std::size_t>(c.atom)] = Dynamics::Free;
  add_number_regions(g.spec);
}

// A generated mission (symbolic_test's models) with an always, a reachable and a respond
// property, and with `held` a held number n0 (hold_n0); false when it does not build or the
// symbolic encoding refuses its tree.
bool generate(std::mt19937& rng, Generated& g, bool held = false) {
  symbolic_test::ModelShape shape;
  shape.max_depth = 2;
  shape.scripts = false;
  shape.bounded = true;
  shape.numbers = held ? 2 : 0;
  std::string why;
  if (!symbolic_test::random_model(rng, shape, g.model, why)) return false;
  bt::PropertyScope scope;
  scope.policies = g.model.policies.get();
  scope.tree = &g.model.tree;
  std::vector<bt::PropertySource> sources(3);
  sources[0].name = "never-x0-when-a0";
  sources[0].formula = "!(a0 & executing(x0))";
  sources[1].name = "root-succeeds";
  sources[1].form = bt::PropertyForm::Reachable;
  sources[1].formula = "status(root) == SUCCESS";
  sources[2].name = "answer";
  sources[2].form = bt::PropertyForm::Respond;
  sources[2].formula = "a1";
  sources[2].response = "executing(x1) | !a1";
  sources[2].within = 1;
  auto props = bt::compile_properties(sources, scope, {});
  if (!props.ok()) return false;
  g.properties = *props.value;
  g.spec.tree = &g.model.tree;
  g.spec.policies = g.model.policies.get();
  g.spec.properties = &g.properties;
  for (std::size_t a = 0; a < g.model.policies->atoms.size(); ++a)
    g.spec.dynamics.push_back(static_cast<Dynamics>(rng() % 5));
  g.spec.repeat = rng() % 2 == 0;
  if (held) hold_n0(rng, g);
  auto created = McModel::create(g.spec);
  if (!created.ok()) return false;
  g.mc = *created.value;
  return to_aiger(*g.mc).ok();
}

// The circuit as Z3 terms: one Boolean per input and latch, gates as conjunctions.
class Circuit {
 public:
  Circuit(z3::context& ctx, const Aig& aig) : ctx_(ctx), aig_(aig) {
    for (std::uint32_t v = 1; v <= aig.max_var(); ++v)
      var_.push_back(ctx.bool_const(("v" + std::to_string(v)).c_str()));
  }
  z3::expr lit(std::uint32_t l) const {
    if (l < 2) return ctx_.bool_val(l == 1);
    z3::expr v = var_[l / 2 - 1];
    return l & 1 ? !v : v;
  }
  z3::expr gates() const {
    z3::expr all = ctx_.bool_val(true);
    for (const auto& a : aig_.ands) all = all && (lit(a.lhs) == (lit(a.rhs0) && lit(a.rhs1)));
    return all;
  }
  z3::expr input(std::size_t i) const { return var_[i]; }
  z3::expr latch(std::size_t l) const { return var_[aig_.inputs + l]; }

 private:
  z3::context& ctx_;
  const Aig& aig_;
  std::vector<z3::expr> var_;
};

// Latches are the state words' bits in order (names "W[b]"), then `valid`: per latch its word
// and bit.
std::vector<std::pair<std::size_t, unsigned>> latch_bits(const Aig& aig) {
  std::vector<std::pair<std::size_t, unsigned>> out;
  std::size_t word = 0;
  for (std::size_t l = 0; l + 1 < aig.latches.size(); ++l) {
    const std::string& n = aig.latch_names[l];
    unsigned bit = static_cast<unsigned>(std::stoul(n.substr(n.rfind('[') + 1)));
    if (bit == 0 && l > 0) ++word;
    out.push_back({word, bit});
  }
  return out;
}

bool bit_of(std::int32_t word, unsigned bit) {
  return (static_cast<std::uint32_t>(word) >> bit) & 1u;
}

TEST(Aiger, ReadsBackWhatItWroteInTextAndBinary) {
  std::mt19937 rng(3);
  Generated g;
  while (!generate(rng, g)) {
  }
  auto text = to_aiger(*g.mc);
  AigerOptions binary;
  binary.binary = true;
  auto bytes = to_aiger(*g.mc, binary);
  ASSERT_TRUE(text.ok() && bytes.ok());
  auto a = parse_aiger(*text.value, "m.aag");
  auto b = parse_aiger(*bytes.value, "m.aig");
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.value->ands.size(), b.value->ands.size());
  for (std::size_t i = 0; i < a.value->ands.size(); ++i) {
    EXPECT_EQ(a.value->ands[i].lhs, b.value->ands[i].lhs);
    EXPECT_EQ(a.value->ands[i].rhs0, b.value->ands[i].rhs0);
    EXPECT_EQ(a.value->ands[i].rhs1, b.value->ands[i].rhs1);
  }
  // The mission's properties, then the built-in ones.
  const auto& outputs = a.value->output_names;
  ASSERT_GE(outputs.size(), 6u);
  EXPECT_EQ(std::vector<std::string>(outputs.begin(), outputs.begin() + 3),
            (std::vector<std::string>{"never-x0-when-a0", "root-succeeds", "answer"}));
  EXPECT_EQ(outputs.back(), "tick-terminates");
  EXPECT_EQ(a.value->latch_names.back(), "valid");
  auto bad = parse_aiger("aag 1 1 0 0 0\n4\n", "bad.aag");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(logic::format(bad.diagnostics[0]),
            "bad.aag:2:1: error: inputs must be numbered 2, 4, ...");
}

// 1,000 random ticks over generated missions: each one, from its state with its facts, its
// successor and its property outcomes, satisfies the circuit read back from the file. With
// `held`, the state's words of n0 are its value and "set" bit: the circuit's latches hold
// value - 0 (the range's lower end) and the bit.
void walk_circuits(unsigned seed, bool held) {
  std::mt19937 rng(seed);
  int steps = 0;
  while (steps < 1000 && !::testing::Test::HasFailure()) {
    Generated g;
    if (!generate(rng, g, held)) continue;
    auto parsed = parse_aiger(*to_aiger(*g.mc).value, "m.aag");
    ASSERT_TRUE(parsed.ok());
    const Aig& aig = *parsed.value;
    z3::context ctx;
    Circuit c(ctx, aig);
    z3::solver solver(ctx);
    solver.add(c.gates());
    auto bits = latch_bits(aig);
    const auto init = g.mc->initial_state();
    std::vector<std::int32_t> state = init;
    for (int walk = 0; walk < 100; ++walk, ++steps) {
      std::vector<std::pair<McTransition, std::vector<std::int32_t>>> all;
      std::vector<std::vector<bt::TickOutcome>> outcomes;
      g.mc->for_each_transition(state, [&](const McTransition& t) {
        all.push_back({t, t.next ? *t.next : std::vector<std::int32_t>()});
        outcomes.push_back(t.monitor->outcomes);
        return true;
      });
      ASSERT_FALSE(all.empty());
      std::size_t pick = rng() % all.size();
      const McTransition& t = all[pick].first;
      const auto& next = all[pick].second;
      z3::expr_vector fixed(ctx);
      for (std::size_t l = 0; l < bits.size(); ++l) {
        auto [w, b] = bits[l];
        fixed.push_back(c.latch(l) == ctx.bool_val(bit_of(state[w], b) != bit_of(init[w], b)));
      }
      fixed.push_back(!c.latch(bits.size()));  // valid
      for (std::uint32_t i = 0; i < aig.inputs; ++i) {
        const std::string& n = aig.input_names[i];
        if (n.rfind("fact ", 0) == 0) {
          std::size_t atom = 0;
          while (g.model.policies->atoms[atom].name != n.substr(5)) ++atom;
          fixed.push_back(c.input(i) == ctx.bool_val((t.valuation >> atom) & 1u));
        } else if (n.rfind("next ", 0) == 0 && !t.last) {
          auto [w, b] = bits[i];  // the next bits come first, in the latches' order
          fixed.push_back(c.input(i) == ctx.bool_val(bit_of(next[w], b)));
        }
      }
      fixed.push_back(c.lit(aig.latches.back().next) == ctx.bool_val(t.last));  // stored negated
      for (std::size_t p = 0; p < aig.outputs.size(); ++p)
        fixed.push_back(c.lit(aig.outputs[p]) ==
                        ctx.bool_val(outcomes[pick][p] != bt::TickOutcome::None));
      ASSERT_EQ(solver.check(fixed), z3::sat) << "tick " << walk << " of\n" << g.model.xml;
      state = t.last ? init : next;
    }
  }
}

TEST(Aiger, EveryExecutorTickIsAStepOfTheCircuitReadBack) {
  walk_circuits(7, false);
}

TEST(Aiger, EveryExecutorTickOfAMissionWithAHeldNumberIsAStepOfTheCircuit) {
  walk_circuits(8, true);
}

// ABC's verdict on the circuit of one property: "proved" (the output never rises) or "hit".
std::string abc_pdr(const std::string& file) {
  std::string command = "berkeley-abc -c \"read_aiger " + file + "; pdr\" 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buffer[512];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  if (out.find("Property proved") != std::string::npos) return "proved";
  if (out.find("was asserted") != std::string::npos) return "hit";
  return "unknown: " + out;
}

bool abc_installed() {
  return std::system("berkeley-abc -h >/dev/null 2>&1 < /dev/null") == 0 ||
         std::system("command -v berkeley-abc >/dev/null 2>&1") == 0;
}

// ABC's pdr on the circuit of each property of `count` generated missions gives the explicit
// engine's verdict. Returns the number of properties checked.
int abc_agrees(unsigned seed, int count, bool held) {
  // A folder of this process's own: runs of the suite from several build trees at once would
  // otherwise write and read each other's files.
  auto dir = std::filesystem::temp_directory_path() /
             ("pdbt-aiger-test-" + std::to_string(static_cast<long>(getpid())));
  std::filesystem::create_directories(dir);
  std::mt19937 rng(seed);
  int checked = 0;
  for (int missions = 0; missions < count;) {
    Generated g;
    if (!generate(rng, g, held)) continue;
    ++missions;
    McResult reference = check_explicit(*g.mc);
    for (std::size_t p = 0; p < g.properties.properties.size(); ++p) {
      AigerOptions one;
      one.property = p;
      one.binary = true;  // ABC's read_aiger reads the binary form only
      auto file = dir / ("m" + std::to_string(missions) + "_" + std::to_string(p) + ".aig");
      std::ofstream(file, std::ios::binary) << *to_aiger(*g.mc, one).value;
      const bool witness = g.properties.properties[p].form == bt::PropertyForm::Reachable;
      const Verdict v = reference.properties[p].verdict;
      const bool hit = witness ? v == Verdict::Holds : v == Verdict::Violated;
      EXPECT_EQ(abc_pdr(file.string()), hit ? "hit" : "proved")
          << g.properties.properties[p].name << " of\n"
          << g.model.xml << "\n"
          << g.model.policy;
      ++checked;
    }
  }
  std::filesystem::remove_all(dir);
  return checked;
}

TEST(Aiger, AbcPdrGivesTheExplicitEnginesVerdictOnGeneratedMissions) {
  if (!abc_installed())
    GTEST_SKIP() << "berkeley-abc is not installed (scripts/setup.sh --tests installs it)";
  // Three properties and at least three built-in ones each.
  EXPECT_GE(abc_agrees(11, 12, false), 12 * 6);
}

TEST(Aiger, AbcPdrGivesTheExplicitEnginesVerdictOnMissionsWithAHeldNumber) {
  if (!abc_installed())
    GTEST_SKIP() << "berkeley-abc is not installed (scripts/setup.sh --tests installs it)";
  EXPECT_GE(abc_agrees(12, 8, true), 8 * 6);
}

}  // namespace
}  // namespace pdbt::mc::test
