// The policy checker's only translation unit that includes z3++.h (6 s of compile time each);
// mc/ has its own Z3 use behind checker/mc/src/symbolic_encoder.hpp.
#include <z3++.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "pdbt/logic/numbers.hpp"
#include "pdbt/policy/encoding.hpp"

namespace pdbt::policy {

namespace {
using Clock = std::chrono::steady_clock;

// Union-find over vocabulary atoms: background formulas that share atoms form one component.
struct Components {
  std::vector<int> parent;
  int find(int a) {
    while (parent[static_cast<std::size_t>(a)] != a) {
      auto& p = parent[static_cast<std::size_t>(a)];
      p = parent[static_cast<std::size_t>(p)];
      a = p;
    }
    return a;
  }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};
}  // namespace

// Queries run on small solvers that hold only the background components a query touches, one per
// set of components, kept and asked incrementally (push/pop, assumptions). One solver holding the
// whole background costs time proportional to all of it on every check (Z3 assigns every variable
// and builds a model over all of them), which made each query of a 10,000-policy set ten times
// dearer than at 1,000 policies.
struct Solver::Impl {
  explicit Impl(SolverOptions o) : options(o) {
    if (options.budget_ms > 0) {
      deadline = Clock::now() + std::chrono::milliseconds(options.budget_ms);
      timeout_set = options.budget_ms;
    }
  }

  SolverOptions options;
  z3::context ctx;
  std::vector<z3::expr> terms;
  std::vector<std::string> atom_names;
  std::unordered_map<std::string, int> atom_ids;
  std::vector<Term> atom_terms;
  std::unordered_map<unsigned, int> atom_of_ast;   // Z3 ast id of an atom constant -> atom
  std::unordered_map<unsigned, int> atom_of_decl;  // Z3 ast id of its declaration -> atom

  std::vector<z3::expr> indicators;        // per background formula
  std::vector<z3::expr> bg_formulas;       // per background formula
  std::vector<std::vector<int>> bg_atoms;  // per background formula
  Components components;
  std::unordered_map<int, std::vector<int>> bg_by_component;  // root -> background ids
  bool components_dirty = false;

  std::optional<z3::model> model;
  std::vector<std::int8_t> model_values;  // per atom, read from `model` on demand; -1 = not yet
  bool model_read = false;
  std::unordered_set<int> touched_roots;  // components the last query touched
  bool all_touched = false;               // the last query was check_background
  std::vector<bool> base_model;           // per atom: check_background's model
  std::vector<std::int8_t> sort;          // per vocabulary index: 0 atom, 1 int, 2 real
  std::vector<bool> derived;              // per vocabulary index: a comparison atom
  std::vector<std::optional<logic::Rational>> base_numbers;  // check_background's numbers
  std::uint64_t queries = 0;
  bool out_of_time = false;
  std::optional<Clock::time_point> deadline;
  std::int64_t timeout_set = 0;

  Term add(z3::expr e) {
    terms.push_back(std::move(e));
    return Term{static_cast<std::int32_t>(terms.size() - 1)};
  }
  const z3::expr& get(Term t) const { return terms.at(static_cast<std::size_t>(t.id)); }

  // The solver holding exactly the background formulas `background` (guarded by their
  // indicators, which a query assumes), made on first use. The cache is bounded: when full it is
  // dropped and refilled, which only costs re-asserting small backgrounds.
  std::map<std::vector<int>, std::unique_ptr<z3::solver>> slices;
  z3::solver& slice_solver(const std::vector<int>& background) {
    auto it = slices.find(background);
    if (it != slices.end()) return *it->second;
    if (slices.size() >= 64) slices.clear();
    auto s = std::make_unique<z3::solver>(ctx, z3::solver::simple());
    for (int b : background) {
      const auto i = static_cast<std::size_t>(b);
      s->add(z3::implies(indicators[i], bg_formulas[i]));
    }
    return *slices.emplace(background, std::move(s)).first->second;
  }
  z3::expr_vector guards_of(const std::vector<int>& background) {
    z3::expr_vector out(ctx);
    for (int b : background) out.push_back(indicators[static_cast<std::size_t>(b)]);
    return out;
  }

  // Before each query: Unknown when the budget is gone; else Z3's timeout is what is left.
  bool budget_left(z3::solver& s) {
    if (!deadline) return true;
    auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
    if (left <= 0) return false;
    z3::params p(ctx);
    p.set("timeout", static_cast<unsigned>(std::max<std::int64_t>(1, left)));
    s.set(p);
    return true;
  }

  void support_of(const z3::expr& root, std::vector<int>& out) const {
    std::unordered_set<unsigned> seen;
    std::vector<z3::expr> stack{root};
    while (!stack.empty()) {
      z3::expr e = stack.back();
      stack.pop_back();
      if (!seen.insert(e.id()).second) continue;
      if (e.is_const()) {
        auto it = atom_of_ast.find(e.id());
        if (it != atom_of_ast.end()) out.push_back(it->second);
        continue;
      }
      if (e.is_app()) {
        for (unsigned i = 0; i < e.num_args(); ++i) stack.push_back(e.arg(i));
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  void rebuild_components() {
    if (!components_dirty) return;
    bg_by_component.clear();
    for (std::size_t b = 0; b < indicators.size(); ++b) {
      int root = bg_atoms[b].empty() ? -1 : components.find(bg_atoms[b].front());
      bg_by_component[root].push_back(static_cast<int>(b));
    }
    components_dirty = false;
  }

  // The background ids relevant to a query over `atoms` (plus the atom-free ones), and marks
  // the touched atoms.
  std::vector<int> relevant_background(const std::vector<int>& atoms) {
    rebuild_components();
    std::unordered_set<int> roots{-1};
    for (int a : atoms) roots.insert(components.find(a));
    std::vector<int> out;
    for (int root : roots) {
      auto it = bg_by_component.find(root);
      if (it != bg_by_component.end()) out.insert(out.end(), it->second.begin(), it->second.end());
    }
    std::sort(out.begin(), out.end());
    touched_roots = std::move(roots);
    all_touched = false;
    return out;
  }

  Answer run(z3::solver& solver, const z3::expr_vector& assumptions) {
    if (!budget_left(solver)) {
      out_of_time = true;
      return Answer::Unknown;
    }
    ++queries;
    switch (solver.check(assumptions)) {
      case z3::sat:
        return Answer::Sat;
      case z3::unsat:
        return Answer::Unsat;
      default:
        out_of_time = true;
        return Answer::Unknown;
    }
  }

  z3::expr literal(const AtomValue& v) {
    const z3::expr& a = get(atom_terms.at(static_cast<std::size_t>(v.atom)));
    return v.value ? a : !a;
  }
};

Solver::Solver(SolverOptions options) : impl_(std::make_unique<Impl>(options)) {}
Solver::~Solver() = default;

void Solver::reset(SolverOptions options) {
  Impl& m = *impl_;
  m.options = options;
  m.terms.clear();
  m.atom_names.clear();
  m.atom_ids.clear();
  m.atom_terms.clear();
  m.atom_of_ast.clear();
  m.atom_of_decl.clear();
  m.slices.clear();
  m.indicators.clear();
  m.bg_formulas.clear();
  m.bg_atoms.clear();
  m.components.parent.clear();
  m.bg_by_component.clear();
  m.components_dirty = false;
  m.model.reset();
  m.model_read = false;
  m.touched_roots.clear();
  m.all_touched = false;
  m.base_model.clear();
  m.sort.clear();
  m.derived.clear();
  m.base_numbers.clear();
  m.queries = 0;
  m.out_of_time = false;
  m.deadline.reset();
  m.timeout_set = 0;
  if (options.budget_ms > 0) {
    m.deadline = Clock::now() + std::chrono::milliseconds(options.budget_ms);
    m.timeout_set = options.budget_ms;
  }
}

int Solver::atom(std::string_view name) {
  std::string key(name);
  auto it = impl_->atom_ids.find(key);
  if (it != impl_->atom_ids.end()) return it->second;
  int id = static_cast<int>(impl_->atom_names.size());
  impl_->atom_names.push_back(key);
  impl_->atom_ids.emplace(key, id);
  z3::expr c = impl_->ctx.bool_const(("a!" + key).c_str());
  impl_->atom_of_ast.emplace(c.id(), id);
  impl_->atom_of_decl.emplace(c.decl().id(), id);
  impl_->atom_terms.push_back(impl_->add(c));
  impl_->components.parent.push_back(id);
  impl_->base_model.push_back(false);
  impl_->sort.push_back(0);
  impl_->derived.push_back(false);
  impl_->base_numbers.emplace_back();
  return id;
}

int Solver::number(std::string_view name, bool integer) {
  Impl& m = *impl_;
  std::string key = "#" + std::string(name);  // '#' cannot start an atom's name
  auto it = m.atom_ids.find(key);
  if (it != m.atom_ids.end()) return it->second;
  int id = static_cast<int>(m.atom_names.size());
  m.atom_names.push_back(key);
  m.atom_ids.emplace(key, id);
  std::string z3_name = "n!" + std::string(name);
  z3::expr c = integer ? m.ctx.int_const(z3_name.c_str()) : m.ctx.real_const(z3_name.c_str());
  m.atom_of_ast.emplace(c.id(), id);
  m.atom_of_decl.emplace(c.decl().id(), id);
  m.atom_terms.push_back(m.add(c));
  m.components.parent.push_back(id);
  m.base_model.push_back(false);
  m.sort.push_back(integer ? 1 : 2);
  m.derived.push_back(false);
  m.base_numbers.emplace_back();
  return id;
}

bool Solver::is_number(int index) const {
  return impl_->sort.at(static_cast<std::size_t>(index)) != 0;
}
void Solver::mark_derived(int atom) {
  impl_->derived.at(static_cast<std::size_t>(atom)) = true;
}
bool Solver::is_derived(int atom) const {
  return impl_->derived.at(static_cast<std::size_t>(atom));
}

namespace {
logic::Rational lcm(const logic::Rational& scale, std::int64_t den) {
  return scale * logic::Rational(den / std::gcd(scale.num(), den));
}

z3::expr compare(const z3::expr& lhs, logic::CmpOp op, const z3::expr& rhs) {
  switch (op) {
    case logic::CmpOp::Less:
      return lhs < rhs;
    case logic::CmpOp::LessEq:
      return lhs <= rhs;
    case logic::CmpOp::Greater:
      return lhs > rhs;
    case logic::CmpOp::GreaterEq:
      return lhs >= rhs;
    case logic::CmpOp::Equal:
      return lhs == rhs;
    case logic::CmpOp::NotEqual:
      return lhs != rhs;
  }
  throw std::logic_error("compare: unknown operator");
}

std::optional<logic::Rational> rational_of(const z3::expr& value) {
  try {
    if (!value.is_numeral()) return std::nullopt;
    if (value.is_int()) return logic::Rational(value.get_numeral_int64());
    return logic::Rational(value.numerator().get_numeral_int64(),
                           value.denominator().get_numeral_int64());
  } catch (const z3::exception&) {
    return std::nullopt;
  }
}
}  // namespace

// Over integers only, the comparison is scaled by the common denominator so that it stays in
// LIA (battery < 19.5 becomes 2 * battery < 39); with a real number it is LRA, where integer
// numbers are converted (to_real) and coefficients are exact rationals.
Term Solver::comparison(const logic::LinearComparison& c, const std::vector<int>& number_map) {
  Impl& m = *impl_;
  auto index = [&](const logic::LinearTerm& t) {
    return static_cast<std::size_t>(number_map.at(static_cast<std::size_t>(t.variable)));
  };
  auto var = [&](const logic::LinearTerm& t) { return m.get(m.atom_terms.at(index(t))); };
  bool integral = true;
  for (const auto& t : c.terms) integral = integral && m.sort.at(index(t)) == 1;
  logic::Rational scale(1);
  if (integral) {
    try {
      for (const auto& t : c.terms) scale = lcm(scale, t.coefficient.den());
      scale = lcm(scale, c.bound.den());
    } catch (const std::overflow_error&) {
      integral = false;
    }
  }
  z3::expr sum = integral ? m.ctx.int_val(0) : m.ctx.real_val(0);
  try {
    for (const auto& t : c.terms) {
      if (integral) {
        sum = sum + m.ctx.int_val((t.coefficient * scale).num()) * var(t);
      } else {
        z3::expr x = var(t).is_int() ? z3::to_real(var(t)) : var(t);
        sum = sum + m.ctx.real_val(t.coefficient.num(), t.coefficient.den()) * x;
      }
    }
    z3::expr bound = integral ? m.ctx.int_val((c.bound * scale).num())
                              : m.ctx.real_val(c.bound.num(), c.bound.den());
    return m.add(compare(sum, c.op, bound));
  } catch (const std::overflow_error&) {
    throw std::logic_error("comparison: coefficients too large to scale");
  }
}

Term Solver::within(int number, const std::optional<logic::Rational>& min,
                    const std::optional<logic::Rational>& max) {
  Impl& m = *impl_;
  const z3::expr& x = m.get(atom_term(number));
  auto value = [&](const logic::Rational& r) {
    return x.is_int() ? m.ctx.int_val(r.num()) : m.ctx.real_val(r.num(), r.den());
  };
  z3::expr_vector parts(m.ctx);
  // An int's bounds are integers (the parser checks), so int_val is exact.
  if (min) parts.push_back(value(*min) <= x);
  if (max) parts.push_back(x <= value(*max));
  if (parts.empty()) return constant(true);
  return m.add(z3::mk_and(parts));
}

std::optional<logic::Rational> Solver::model_number(int number) const {
  Impl& m = *impl_;
  auto a = static_cast<std::size_t>(number);
  if (!m.all_touched && !m.touched_roots.count(m.components.find(number)))
    return m.base_numbers.at(a);
  if (!m.model) throw std::logic_error("model_number without a model");
  return rational_of(m.model->eval(m.get(m.atom_terms.at(a)), true));
}

int Solver::atom_count() const {
  return static_cast<int>(impl_->atom_names.size());
}
const std::string& Solver::atom_name(int atom) const {
  return impl_->atom_names.at(static_cast<std::size_t>(atom));
}

Term Solver::atom_term(int atom) {
  return impl_->atom_terms.at(static_cast<std::size_t>(atom));
}
Term Solver::constant(bool value) {
  return impl_->add(impl_->ctx.bool_val(value));
}
Term Solver::negate(Term t) {
  return impl_->add(!impl_->get(t));
}

Term Solver::all_of(const std::vector<Term>& terms) {
  if (terms.empty()) return constant(true);
  if (terms.size() == 1) return terms.front();
  z3::expr_vector v(impl_->ctx);
  for (Term t : terms) v.push_back(impl_->get(t));
  return impl_->add(z3::mk_and(v));
}

Term Solver::any_of(const std::vector<Term>& terms) {
  if (terms.empty()) return constant(false);
  if (terms.size() == 1) return terms.front();
  z3::expr_vector v(impl_->ctx);
  for (Term t : terms) v.push_back(impl_->get(t));
  return impl_->add(z3::mk_or(v));
}

Term Solver::implies(Term lhs, Term rhs) {
  return impl_->add(z3::implies(impl_->get(lhs), impl_->get(rhs)));
}
Term Solver::equivalent(Term lhs, Term rhs) {
  return impl_->add(impl_->get(lhs) == impl_->get(rhs));
}

Term Solver::translate(const logic::Expr& formula, const std::vector<int>& atom_map) {
  std::vector<Term> kids;
  for (const auto& child : formula.children()) kids.push_back(translate(child, atom_map));
  switch (formula.op()) {
    case logic::Op::True:
      return constant(true);
    case logic::Op::False:
      return constant(false);
    case logic::Op::Atom:
      return atom_term(atom_map.at(static_cast<std::size_t>(formula.atom_index())));
    case logic::Op::Not:
      return negate(kids.at(0));
    case logic::Op::And:
      return all_of(kids);
    case logic::Op::Or:
      return any_of(kids);
    case logic::Op::Implies:
      return implies(kids.at(0), kids.at(1));
    case logic::Op::Iff:
      return equivalent(kids.at(0), kids.at(1));
  }
  throw std::logic_error("translate: unknown operator");
}

std::vector<int> Solver::support(Term t) const {
  std::vector<int> out;
  impl_->support_of(impl_->get(t), out);
  return out;
}

int Solver::add_background(Term formula) {
  Impl& m = *impl_;
  int id = static_cast<int>(m.indicators.size());
  z3::expr ind = m.ctx.bool_const(("bg!" + std::to_string(id)).c_str());
  m.indicators.push_back(ind);
  m.bg_formulas.push_back(m.get(formula));
  std::vector<int> atoms;
  m.support_of(m.get(formula), atoms);
  for (std::size_t i = 1; i < atoms.size(); ++i) m.components.unite(atoms[i - 1], atoms[i]);
  m.bg_atoms.push_back(std::move(atoms));
  m.components_dirty = true;
  return id;
}

Answer Solver::check_background() {
  Impl& m = *impl_;
  z3::solver solver(m.ctx, z3::solver::simple());  // once: the whole background
  for (const auto& f : m.bg_formulas) solver.add(f);
  Answer answer = m.run(solver, z3::expr_vector(m.ctx));
  if (answer != Answer::Sat) return answer;
  z3::model model = solver.get_model();
  for (std::size_t a = 0; a < m.atom_names.size(); ++a) {
    z3::expr value = model.eval(m.get(m.atom_terms[a]), true);
    if (m.sort[a] == 0) {
      m.base_model[a] = value.is_true();
    } else {
      m.base_numbers[a] = rational_of(value);
    }
  }
  m.model = model;
  m.model_read = false;
  m.all_touched = true;
  return answer;
}

Answer Solver::check(Term goal) {
  Impl& m = *impl_;
  std::vector<int> atoms;
  m.support_of(m.get(goal), atoms);
  std::vector<int> background = m.relevant_background(atoms);
  z3::solver& solver = m.slice_solver(background);
  solver.push();
  solver.add(m.get(goal));
  Answer answer = m.run(solver, m.guards_of(background));
  if (answer == Answer::Sat) {
    m.model = solver.get_model();
    m.model_read = false;
  }
  solver.pop();
  return answer;
}

bool Solver::model_value(Term t) const {
  if (!impl_->model) throw std::logic_error("model_value without a model");
  return impl_->model->eval(impl_->get(t), true).is_true();
}

bool Solver::model_atom(int atom) const {
  Impl& m = *impl_;
  auto a = static_cast<std::size_t>(atom);
  if (!m.all_touched && !m.touched_roots.count(m.components.find(atom))) return m.base_model.at(a);
  if (!m.model) throw std::logic_error("model_atom without a model");
  if (!m.model_read) {
    // One pass over the model's constants; atoms it leaves out are unconstrained: false.
    m.model_values.assign(m.atom_names.size(), 0);
    for (unsigned i = 0; i < m.model->num_consts(); ++i) {
      z3::func_decl d = m.model->get_const_decl(i);
      auto it = m.atom_of_decl.find(d.id());
      if (it != m.atom_of_decl.end()) {
        m.model_values[static_cast<std::size_t>(it->second)] =
            m.model->get_const_interp(d).is_true();
      }
    }
    m.model_read = true;
  }
  return m.model_values.at(a) != 0;
}

bool Solver::background_model_atom(int atom) const {
  return impl_->base_model.at(static_cast<std::size_t>(atom));
}

std::vector<AtomValue> Solver::model_assignment(const std::vector<int>& atoms) const {
  std::vector<AtomValue> out;
  out.reserve(atoms.size());
  for (int a : atoms) out.push_back({a, model_atom(a)});
  return out;
}

Implicant Solver::minimise(Term property, std::vector<AtomValue> start) {
  Impl& m = *impl_;
  Implicant result;
  std::sort(start.begin(), start.end(), [](auto& a, auto& b) { return a.atom < b.atom; });
  std::vector<int> atoms;
  m.support_of(m.get(property), atoms);
  for (const auto& v : start) atoms.push_back(v.atom);
  std::vector<int> background = m.relevant_background(atoms);

  z3::expr_vector guards = m.guards_of(background);
  z3::solver& solver = m.slice_solver(background);
  solver.push();
  solver.add(!m.get(property));
  // One "witness & background & !property" query; on Unsat, keeps only the witness literals in
  // the core (an unsat core of a sub-witness is still a proof, so this never loses soundness).
  auto refute = [&](const std::vector<AtomValue>& witness, std::vector<AtomValue>* kept,
                    std::vector<int>* used_background) {
    z3::expr_vector assumptions(m.ctx);
    for (const auto& g : guards) assumptions.push_back(g);
    for (const auto& v : witness) assumptions.push_back(m.literal(v));
    Answer answer = m.run(solver, assumptions);
    if (answer != Answer::Unsat) return answer;
    std::unordered_set<unsigned> core;
    for (const auto& e : solver.unsat_core()) core.insert(e.id());
    if (kept) {
      kept->clear();
      for (const auto& v : witness) {
        if (core.count(m.literal(v).id())) kept->push_back(v);
      }
    }
    if (used_background) {
      used_background->clear();
      for (int b : background) {
        if (core.count(m.indicators[static_cast<std::size_t>(b)].id())) {
          used_background->push_back(b);
        }
      }
    }
    return answer;
  };

  std::vector<AtomValue> witness;
  result.answer = refute(start, &witness, &result.background);
  for (std::size_t i = 0; result.answer == Answer::Unsat && i < witness.size();) {
    std::vector<AtomValue> trial = witness;
    trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(i));
    std::vector<AtomValue> kept;
    std::vector<int> used;
    Answer answer = refute(trial, &kept, &used);
    if (answer == Answer::Unknown) result.answer = Answer::Unknown;
    if (answer == Answer::Unsat) {
      // Drop the atom and whatever the core shows unneeded; atoms before i were already
      // found necessary and stay necessary for any subset, so keep scanning from i.
      witness = kept;
      result.background = used;
    } else {
      ++i;
    }
  }
  solver.pop();
  result.literals = std::move(witness);
  return result;
}

std::optional<std::vector<int>> Solver::background_core(Term property,
                                                        const std::vector<AtomValue>& witness) {
  Impl& m = *impl_;
  std::vector<int> atoms;
  m.support_of(m.get(property), atoms);
  for (const auto& v : witness) atoms.push_back(v.atom);
  std::vector<int> background = m.relevant_background(atoms);
  z3::solver& solver = m.slice_solver(background);
  z3::expr_vector assumptions = m.guards_of(background);
  for (const auto& v : witness) assumptions.push_back(m.literal(v));
  solver.push();
  solver.add(!m.get(property));
  Answer answer = m.run(solver, assumptions);
  std::optional<std::vector<int>> out;
  if (answer == Answer::Unsat) {
    std::unordered_set<unsigned> core;
    for (const auto& e : solver.unsat_core()) core.insert(e.id());
    out.emplace();
    for (int b : background) {
      if (core.count(m.indicators[static_cast<std::size_t>(b)].id())) out->push_back(b);
    }
  }
  solver.pop();
  return out;
}

std::uint64_t Solver::queries() const {
  return impl_->queries;
}
bool Solver::ran_out_of_time() const {
  return impl_->out_of_time;
}
bool Solver::expired() const {
  return impl_->deadline && Clock::now() >= *impl_->deadline;
}

}  // namespace pdbt::policy
