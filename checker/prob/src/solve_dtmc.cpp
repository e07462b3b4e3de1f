// DTMC solvers by Eigen (solvers.hpp).
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "fixpoint.hpp"

#include "solvers.hpp"

namespace pdbt::prob::detail {
namespace {

using Matrix = Eigen::SparseMatrix<double>;
using Vector = Eigen::VectorXd;

// (I - A) y = r for several right-hand sides with one factorisation: SparseLU when small
// enough, else (or when LU fails) BiCGSTAB.
class LinearSolver {
 public:
  LinearSolver(Matrix a, const SolveOptions& options, Answer& answer)
      : a_(std::move(a)), answer_(answer) {
    if (static_cast<std::size_t>(a_.rows()) <= options.direct_limit) {
      lu_ = std::make_unique<Eigen::SparseLU<Matrix>>();
      lu_->analyzePattern(a_);
      lu_->factorize(a_);
      if (lu_->info() == Eigen::Success) {
        answer.method = "sparse LU";
        return;
      }
      lu_.reset();
    }
    iterative_ = std::make_unique<Eigen::BiCGSTAB<Matrix>>();
    iterative_->setTolerance(options.epsilon);
    iterative_->setMaxIterations(
        static_cast<Eigen::Index>(std::min<std::size_t>(options.max_iterations, 1'000'000)));
    iterative_->compute(a_);
    answer.method = "BiCGSTAB";
  }

  Vector solve(const Vector& b) {
    if (lu_) return lu_->solve(b);
    Vector x = iterative_->solve(b);
    answer_.iterations += static_cast<std::size_t>(iterative_->iterations());
    return x;
  }

 private:
  Matrix a_;  // BiCGSTAB keeps a reference to it
  Answer& answer_;
  std::unique_ptr<Eigen::SparseLU<Matrix>> lu_;
  std::unique_ptr<Eigen::BiCGSTAB<Matrix>> iterative_;
};

Matrix identity_minus(const LinearFixpoint& f) {
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t i = 0; i < f.size(); ++i) {
    entries.emplace_back(i, i, static_cast<double>(1 - f.stay[i]));
    for (std::size_t k = f.row_begin[i]; k < f.row_begin[i + 1]; ++k)
      entries.emplace_back(i, f.column[k], -f.weight[k]);
  }
  const auto n = static_cast<Eigen::Index>(f.size());
  Matrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  a.makeCompressed();
  return a;
}

std::vector<double> to_std(const Vector& x) {
  return std::vector<double>(x.data(), x.data() + x.size());
}

Wide to_wide(const Vector& x) {
  return Wide(x.data(), x.data() + x.size());
}

// Iterative refinement in mixed precision: the residual in long double, the correction by the
// same factorisation in double, accumulated in long double; while the residual shrinks (at
// its rounding floor a correction is noise).
Wide refined(const LinearFixpoint& f, LinearSolver& solver, const Vector& start) {
  Wide x = to_wide(start);
  constexpr int kRounds = 3;
  double previous = kInfinity;
  for (int round = 0; round < kRounds; ++round) {
    const Wide r = fixpoint_residual(f, x);
    Vector d(start.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      d[static_cast<Eigen::Index>(i)] = static_cast<double>(r[i]);
    const double largest = d.cwiseAbs().maxCoeff();
    if (!(largest < previous / 2)) break;
    previous = largest;
    const Vector correction = solver.solve(d);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += correction[static_cast<Eigen::Index>(i)];
  }
  return x;
}

double round_up(long double v) {
  const double d = static_cast<double>(v);
  return d < v ? std::nextafter(d, kInfinity) : d;
}

// Solves v = c + A v and encloses the solution (fixpoint.hpp); values clamped to [floor,
// ceiling], where the true solution lies. Returns the enclosures' midpoints; answer's
// error_bound is the half-width at unknown `initial`, infinite (and converged false) when no
// enclosure was certified.
std::vector<double> solve_enclosed(const LinearFixpoint& f, std::size_t initial, double floor,
                                   double ceiling, const SolveOptions& options, Answer& answer) {
  if (f.size() == 0) return {};
  LinearSolver solver(identity_minus(f), options, answer);
  Vector c(static_cast<Eigen::Index>(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i)
    c[static_cast<Eigen::Index>(i)] = static_cast<double>(f.constant[i]);
  const Wide x = refined(f, solver, solver.solve(c));
  // The shape: the expected number of steps before leaving, the solution of (I - A) w = 1.
  Vector w = solver.solve(Vector::Ones(c.size()));
  for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = std::max(w[i], 1.0);
  const Enclosure box = certify(f, x, to_std(w), ceiling - floor);
  answer.converged = box.certified;
  if (!box.certified) {
    answer.error_bound = kInfinity;
    std::vector<double> v(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      v[i] = std::clamp(static_cast<double>(x[i]), floor, ceiling);
    return v;
  }
  std::vector<double> mid(f.size());
  long double half = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const long double lo = std::max<long double>(box.lo[i], floor);
    const long double hi = std::min<long double>(box.hi[i], ceiling);
    mid[i] = static_cast<double>((lo + hi) / 2);
    if (i == initial) half = std::max(hi - mid[i], mid[i] - lo);
  }
  // Outward: the subtractions above round to nearest.
  answer.error_bound = round_up(half * (1 + 2 * std::numeric_limits<long double>::epsilon()));
  return mid;
}

}  // namespace

Undecided undecided(const StateSet& zero, const StateSet& one) {
  Undecided u;
  u.index.assign(zero.size(), -1);
  for (std::size_t s = 0; s < zero.size(); ++s) {
    if (zero[s] || one[s]) continue;
    u.index[s] = static_cast<int>(u.states.size());
    u.states.push_back(s);
  }
  return u;
}

std::vector<double> solve_dtmc_reach(const Chain& chain, std::uint32_t target, const StateSet& one,
                                     const Undecided& u, const SolveOptions& options,
                                     Answer& answer) {
  LinearFixpoint f;
  for (std::size_t s : u.states) {
    long double b = 0;
    int terms = 0;
    const std::size_t c = chain.first_choice(s);
    for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
      const auto t = static_cast<std::size_t>(e->target);
      if ((e->labels & target) || (e->target != kEnd && one[t])) {
        b += e->p;
        ++terms;
      } else if (e->target != kEnd && u.index[t] >= 0) {
        f.add(u.index[t], e->p);
      }
    }
    f.end_row(b, terms);
  }
  const auto initial = static_cast<std::size_t>(u.index[static_cast<std::size_t>(chain.initial)]);
  return solve_enclosed(f, initial, 0.0, 1.0, options, answer);
}

std::vector<double> solve_dtmc_ticks(const Chain& chain, std::uint32_t target, const Undecided& u,
                                     Answer& answer) {
  // Here u numbers the states that hit the target almost surely; their non-hitting edges stay
  // among them.
  LinearFixpoint f;
  for (std::size_t s : u.states) {
    const std::size_t c = chain.first_choice(s);
    for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
      if (!(e->labels & target) && e->target != kEnd)
        f.add(u.index[static_cast<std::size_t>(e->target)], e->p);
    }
    f.end_row(1, 1);
  }
  const auto initial = static_cast<std::size_t>(u.index[static_cast<std::size_t>(chain.initial)]);
  return solve_enclosed(f, initial, 1.0, kInfinity, SolveOptions{}, answer);
}

}  // namespace pdbt::prob::detail
