#pragma once
// A linear fixpoint system v = c + A v over n unknowns (A >= 0 with rows of a sub-stochastic
// matrix whose states leave the system almost surely, so the fixpoint is unique), and a sound
// enclosure of that fixpoint around an approximate solution.
//
// Why the enclosure is sound: F(v) = c + A v is monotone. If lo <= hi, lo <= F(lo) and
// F(hi) <= hi, F maps the box [lo, hi] into itself, so it has a fixpoint there
// (Knaster-Tarski); the fixpoint being unique, the true solution lies in [lo, hi]. The two
// inequalities are checked in long double with an outward margin for the rounding of every
// sum, so a rounding error cannot make them pass.
#include <cstddef>
#include <vector>

namespace pdbt::prob::detail {

struct LinearFixpoint {
  std::vector<std::size_t> row_begin{0};  // entries of row i: [row_begin[i], row_begin[i + 1])
  std::vector<int> column;
  std::vector<double> weight;
  std::vector<long double> constant;  // c_i, summed in long double
  // A_ii apart: on a chain that mostly stays, v_i - A_ii v_i cancels, and (1 - A_ii) v_i
  // does not (1 - A_ii is exact for A_ii >= 1/2).
  std::vector<long double> stay;
  std::vector<int> summed_terms;  // how many doubles were summed into c_i and A_ii

  std::size_t size() const { return constant.size(); }
  /// An entry of the row being built; j may be the row itself (a self-loop).
  void add(int j, double p) {
    if (static_cast<std::size_t>(j) == size()) {
      row_stay_ += p;
      ++row_terms_;
      return;
    }
    column.push_back(j);
    weight.push_back(p);
  }
  void end_row(long double c, int terms) {
    constant.push_back(c);
    stay.push_back(row_stay_);
    summed_terms.push_back(terms + row_terms_);
    row_begin.push_back(column.size());
    row_stay_ = 0;
    row_terms_ = 0;
  }

 private:
  long double row_stay_ = 0;
  int row_terms_ = 0;
};

// Vectors in long double: a double vector's own rounding leaves a residual of an ulp per row,
// which an ill-conditioned system multiplies into a wide box.
using Wide = std::vector<long double>;

/// c + A x - x per row (the residual of x; refines a linear solve).
Wide fixpoint_residual(const LinearFixpoint& f, const Wide& x);

/// The certified box: per unknown, the true solution lies in [lo, hi].
struct Enclosure {
  bool certified = false;
  Wide lo, hi;
};

/// Tries lo = x - eps * shape, hi = x + eps * shape for geometrically growing eps (shape > 0,
/// ideally the solution of (I - A) w = 1, so that a uniform eps makes up for the residual in
/// every row) until both inequalities hold, or eps * shape exceeds `width` at some unknown.
Enclosure certify(const LinearFixpoint& f, const Wide& x, const std::vector<double>& shape,
                  double width);

}  // namespace pdbt::prob::detail
