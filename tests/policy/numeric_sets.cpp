#include "numeric_sets.hpp"

#include <z3++.h>

#include <algorithm>
#include <map>
#include <set>

namespace pdbt::reference {

namespace {
int uniform(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

std::string comparison(std::mt19937& rng, int numbers, bool multi) {
  static const char* kOps[] = {"<", "<=", ">", ">=", "==", "!="};
  static const char* kRealConstants[] = {"0", "1", "2.5", "5", "7.5", "10"};
  std::string op = kOps[uniform(rng, 0, 5)];
  if (multi && numbers == 2 && uniform(rng, 0, 2) == 0) {
    static const char* kTerms[] = {"x - y", "2 * x + y", "x + y", "y - 3 * x"};
    return std::string(kTerms[uniform(rng, 0, 3)]) + " " + op + " " +
           std::to_string(uniform(rng, -2, 12));
  }
  if (numbers == 1 || uniform(rng, 0, 1) == 0) {
    return "x " + op + " " + std::to_string(uniform(rng, 0, 10));
  }
  return "y " + op + " " + kRealConstants[uniform(rng, 0, 5)];
}

// A set draws its comparisons from a pool of at most 5, so that z3_situations can enumerate
// every valuation of them.
struct Pool {
  int booleans = 0;
  std::vector<std::string> comparisons;
};

std::string literal(std::mt19937& rng, const Pool& pool) {
  if (pool.booleans > 0 && uniform(rng, 0, 3) == 0) {
    return std::string(uniform(rng, 0, 1) ? "!" : "") + "b" +
           std::to_string(uniform(rng, 0, pool.booleans - 1));
  }
  const std::string& c = pool.comparisons[static_cast<std::size_t>(
      uniform(rng, 0, static_cast<int>(pool.comparisons.size()) - 1))];
  return uniform(rng, 0, 4) == 0 ? "!(" + c + ")" : c;
}

std::string condition(std::mt19937& rng, const Pool& pool) {
  int n = uniform(rng, 1, 3);
  std::string out = literal(rng, pool);
  for (int i = 1; i < n; ++i) out += (uniform(rng, 0, 2) == 0 ? " | " : " & ") + literal(rng, pool);
  return out;
}

std::string head(std::mt19937& rng) {
  static const char* kModalities[] = {"O", "F", "P"};
  std::string out;
  int n = uniform(rng, 1, 2);
  for (int i = 0; i < n; ++i) {
    out += (i ? " & " : "") + std::string(kModalities[uniform(rng, 0, 2)]) + " a" +
           std::to_string(uniform(rng, 0, 2));
  }
  return out;
}

// Every valuation of the Boolean (non-comparison) atoms.
std::vector<logic::Valuation> boolean_valuations(const logic::PolicySet& set) {
  std::vector<int> free;
  for (std::size_t a = 0; a < set.atoms.size(); ++a) {
    if (!set.comparison_of(static_cast<int>(a))) free.push_back(static_cast<int>(a));
  }
  std::vector<logic::Valuation> out;
  for (std::uint32_t bits = 0; bits < (1u << free.size()); ++bits) {
    logic::Valuation v(set.atoms.size(), false);
    for (std::size_t i = 0; i < free.size(); ++i)
      v[static_cast<std::size_t>(free[i])] = (bits >> i) & 1u;
    out.push_back(v);
  }
  return out;
}

std::vector<logic::Rational> grid_of(const logic::PolicySet& set, int number) {
  const logic::NumberVar& var = set.numbers[static_cast<std::size_t>(number)];
  std::vector<logic::Rational> points;
  if (var.kind == logic::NumberKind::Int) {
    for (auto v = var.min->num(); v <= var.max->num(); ++v) points.emplace_back(v);
    return points;
  }
  std::set<logic::Rational, std::less<>> thresholds{*var.min, *var.max};
  for (const auto& c : set.comparisons) {
    for (const auto& t : c.comparison.terms) {
      if (t.variable == number) thresholds.insert(c.comparison.bound / t.coefficient);
    }
  }
  std::vector<logic::Rational> sorted(thresholds.begin(), thresholds.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    points.push_back(sorted[i]);
    if (i + 1 < sorted.size()) points.push_back((sorted[i] + sorted[i + 1]) / logic::Rational(2));
  }
  return points;
}
}  // namespace

std::string random_numeric_policy_text(std::mt19937& rng, bool multi) {
  int booleans = uniform(rng, 0, 2), numbers = uniform(rng, 1, 2), levels = uniform(rng, 1, 2);
  Pool pool{booleans, {}};
  for (int i = uniform(rng, 2, 5); i > 0; --i)
    pool.comparisons.push_back(comparison(rng, numbers, multi));
  std::string out;
  if (booleans > 0) out += booleans == 1 ? "atoms { b0 }\n" : "atoms { b0, b1 }\n";
  out += "actions { a0, a1, a2 }\nnumbers {\n  x: int [0, 10];\n";
  if (numbers == 2) out += "  y: real [0, 10];\n";
  out += "}\n";
  if (levels == 2) out += "levels { low < high }\n";
  if (uniform(rng, 0, 3) == 0) out += "constraint " + condition(rng, pool) + ";\n";
  int policies = uniform(rng, 1, 6);
  for (int p = 0; p < policies; ++p) {
    out += "policy p" + std::to_string(p);
    if (levels == 2) out += uniform(rng, 0, 1) ? " at high" : " at low";
    out += ": " + condition(rng, pool) + " -> " + head(rng) + ";\n";
  }
  return out;
}

std::vector<logic::Valuation> grid_situations(const logic::PolicySet& set) {
  logic::Evaluator ev(set);
  std::vector<std::vector<logic::Rational>> grids;
  for (std::size_t n = 0; n < set.numbers.size(); ++n)
    grids.push_back(grid_of(set, static_cast<int>(n)));
  std::vector<logic::Valuation> out;
  std::vector<std::size_t> at(grids.size(), 0);
  for (bool more = true; more;) {
    logic::NumberValues values;
    for (std::size_t n = 0; n < grids.size(); ++n) values.push_back(grids[n][at[n]]);
    for (const auto& v : boolean_valuations(set)) {
      if (ev.is_situation(v, values)) out.push_back(ev.with_numbers(v, values));
    }
    more = false;
    for (std::size_t n = 0; n < at.size() && !more; ++n) {
      if (++at[n] < grids[n].size()) {
        more = true;
      } else {
        at[n] = 0;
      }
    }
  }
  return out;
}

std::vector<logic::Valuation> z3_situations(const logic::PolicySet& set) {
  z3::context ctx;
  std::vector<z3::expr> vars;
  z3::solver solver(ctx);
  for (const auto& n : set.numbers) {
    z3::expr x = ctx.real_const(n.name.c_str());
    if (n.kind == logic::NumberKind::Int) solver.add(z3::is_int(x));
    solver.add(ctx.real_val(n.min->num(), n.min->den()) <= x);
    solver.add(x <= ctx.real_val(n.max->num(), n.max->den()));
    vars.push_back(x);
  }
  std::vector<z3::expr> defs;
  for (const auto& c : set.comparisons) {
    z3::expr sum = ctx.real_val(0);
    for (const auto& t : c.comparison.terms) {
      sum = sum + ctx.real_val(t.coefficient.num(), t.coefficient.den()) *
                      vars[static_cast<std::size_t>(t.variable)];
    }
    z3::expr b = ctx.real_val(c.comparison.bound.num(), c.comparison.bound.den());
    const z3::expr cmp[] = {sum<b, sum <= b, sum> b, sum >= b, sum == b, sum != b};
    defs.push_back(cmp[static_cast<int>(c.comparison.op)]);
  }
  logic::Evaluator ev(set);
  std::vector<logic::Valuation> out;
  for (std::uint32_t bits = 0; bits < (1u << defs.size()); ++bits) {
    z3::expr_vector assumptions(ctx);
    for (std::size_t i = 0; i < defs.size(); ++i)
      assumptions.push_back((bits >> i) & 1u ? defs[i] : !defs[i]);
    if (solver.check(assumptions) != z3::sat) continue;
    for (auto v : boolean_valuations(set)) {
      for (std::size_t i = 0; i < defs.size(); ++i) {
        v[static_cast<std::size_t>(set.comparisons[i].atom)] = (bits >> i) & 1u;
      }
      if (ev.is_situation(v)) out.push_back(v);
    }
  }
  return out;
}

}  // namespace pdbt::reference
