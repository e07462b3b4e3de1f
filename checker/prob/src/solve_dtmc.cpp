// DTMC solvers by Eigen (solvers.hpp).
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

#include "solvers.hpp"

namespace pdbt::prob::detail {
namespace {

using Matrix = Eigen::SparseMatrix<double>;
using Vector = Eigen::VectorXd;

// Solves a x = b: SparseLU when small enough, else (or when LU fails) BiCGSTAB.
Vector solve(const Matrix& a, const Vector& b, const SolveOptions& options, Answer& answer) {
  Vector x;
  bool solved = false;
  if (static_cast<std::size_t>(a.rows()) <= options.direct_limit) {
    Eigen::SparseLU<Matrix> lu;
    lu.analyzePattern(a);
    lu.factorize(a);
    if (lu.info() == Eigen::Success) {
      x = lu.solve(b);
      solved = lu.info() == Eigen::Success;
      answer.method = "sparse LU";
    }
  }
  if (!solved) {
    Eigen::BiCGSTAB<Matrix> iterative;
    iterative.setTolerance(options.epsilon);
    iterative.setMaxIterations(
        static_cast<Eigen::Index>(std::min<std::size_t>(options.max_iterations, 1'000'000)));
    iterative.compute(a);
    x = iterative.solve(b);
    answer.method = "BiCGSTAB";
    answer.iterations = static_cast<std::size_t>(iterative.iterations());
    answer.converged = iterative.info() == Eigen::Success;
  }
  answer.error_bound = b.size() ? (a * x - b).cwiseAbs().maxCoeff() : 0.0;
  return x;
}

std::vector<double> to_std(const Vector& x) {
  return std::vector<double>(x.data(), x.data() + x.size());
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
  const auto n = static_cast<Eigen::Index>(u.states.size());
  std::vector<Eigen::Triplet<double>> entries;
  Vector b = Vector::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    entries.emplace_back(i, i, 1.0);
    const std::size_t c = chain.first_choice(u.states[static_cast<std::size_t>(i)]);
    for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
      if (e->labels & target) {
        b[i] += e->p;
      } else if (e->target != kEnd) {
        const auto t = static_cast<std::size_t>(e->target);
        if (one[t])
          b[i] += e->p;
        else if (u.index[t] >= 0)
          entries.emplace_back(i, u.index[t], -e->p);
      }
    }
  }
  Matrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  a.makeCompressed();
  Vector x = solve(a, b, options, answer);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = std::clamp(x[i], 0.0, 1.0);
  return to_std(x);
}

std::vector<double> solve_dtmc_ticks(const Chain& chain, std::uint32_t target, const Undecided& u,
                                     Answer& answer) {
  // Here u numbers the states that hit the target almost surely; their non-hitting edges stay
  // among them.
  const auto n = static_cast<Eigen::Index>(u.states.size());
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index i = 0; i < n; ++i) {
    entries.emplace_back(i, i, 1.0);
    const std::size_t c = chain.first_choice(u.states[static_cast<std::size_t>(i)]);
    for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
      if (!(e->labels & target) && e->target != kEnd)
        entries.emplace_back(i, u.index[static_cast<std::size_t>(e->target)], -e->p);
    }
  }
  Matrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  a.makeCompressed();
  SolveOptions options;
  return to_std(solve(a, Vector::Ones(n), options, answer));
}

}  // namespace pdbt::prob::detail
