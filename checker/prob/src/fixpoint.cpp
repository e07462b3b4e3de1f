// Sound enclosure of a linear fixpoint (fixpoint.hpp).
#include "fixpoint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdbt::prob::detail {
namespace {

constexpr long double kUnit = std::numeric_limits<long double>::epsilon() / 2;

// G(v)_i = c_i + sum_{j != i} A_ij v_j - (1 - A_ii) v_i as computed, and a bound on its rounding
// error: a sum of m rounded products and additions is off by at most gamma_m = m u / (1 - m u)
// times the sum of the terms' magnitudes (Higham, Accuracy and Stability, 3.1); doubled for the
// margin's own rounding. The constant's own summation is counted through its number of terms.
struct Gain {
  long double value = 0, error = 0;
};

Gain gain(const LinearFixpoint& f, std::size_t i, const Wide& v) {
  long double sum = f.constant[i], magnitude = std::fabs(f.constant[i]);
  for (std::size_t k = f.row_begin[i]; k < f.row_begin[i + 1]; ++k) {
    const long double term =
        static_cast<long double>(f.weight[k]) * v[static_cast<std::size_t>(f.column[k])];
    sum += term;
    magnitude += std::fabs(term);
  }
  const long double leave = (1 - f.stay[i]) * v[i];
  sum -= leave;
  magnitude += std::fabs(leave);
  const auto m =
      static_cast<long double>(f.row_begin[i + 1] - f.row_begin[i] + f.summed_terms[i] + 4);
  return {sum, 2 * m * kUnit / (1 - m * kUnit) * magnitude};
}

// lo <= F(lo): every computed gain is non-negative even after its worst rounding.
bool below_fixpoint(const LinearFixpoint& f, const Wide& lo) {
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Gain g = gain(f, i, lo);
    if (!(g.value - g.error >= 0)) return false;  // NaN fails too
  }
  return true;
}

bool above_fixpoint(const LinearFixpoint& f, const Wide& hi) {
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Gain g = gain(f, i, hi);
    if (!(g.value + g.error <= 0)) return false;
  }
  return true;
}

}  // namespace

Wide fixpoint_residual(const LinearFixpoint& f, const Wide& x) {
  Wide r(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) r[i] = gain(f, i, x).value;
  return r;
}

Enclosure certify(const LinearFixpoint& f, const Wide& x, const std::vector<double>& shape,
                  double width) {
  // With w - A w close to 1, G(x - eps w) is about G(x) + eps: start eps at the residual plus
  // its rounding margin, and grow it while the shape or the residual are not quite right.
  long double start = std::numeric_limits<double>::min();
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Gain g = gain(f, i, x);
    start = std::max(start, std::fabs(g.value) + g.error);
  }
  Enclosure box;
  box.lo.resize(f.size());
  box.hi.resize(f.size());
  constexpr int kRounds = 40;  // eps grows by 8^40 at most: beyond, the solution is useless
  long double eps = 2 * start;
  for (int round = 0; round < kRounds; ++round, eps *= 8) {
    bool too_wide = !std::isfinite(eps);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const long double d = eps * shape[i];
      too_wide = too_wide || !(d <= width);
      box.lo[i] = x[i] - d;
      box.hi[i] = x[i] + d;
    }
    if (too_wide) return box;
    if (below_fixpoint(f, box.lo) && above_fixpoint(f, box.hi)) {
      box.certified = true;
      return box;
    }
  }
  return box;
}

}  // namespace pdbt::prob::detail
