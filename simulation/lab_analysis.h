// Reading the virtual lab curves: the elastic modulus from the linear part
// (eq 11 uniaxial, eq 19 bending), the peak strength, Poisson's ratio.
#pragma once

#include <vector>

namespace floe::simulation
{
  /// Least-squares slope and intercept of y(x) over the points whose y lies
  /// in [lo, hi] x max(y) and that come before the maximum. Returns the
  /// number of points used (0 if fewer than 3 qualified).
  struct LinearFit
  {
    double      slope = 0.0, intercept = 0.0, r2 = 0.0;
    std::size_t n_points = 0;
  };
  LinearFit fit_loading_branch(const std::vector<double> &x,
                               const std::vector<double> &y, double lo = 0.1,
                               double hi = 0.5);
  /// Plain least squares of y(x) over indices [first, last).
  LinearFit fit_linear(const std::vector<double> &x, const std::vector<double> &y,
                       std::size_t first, std::size_t last);

  /// Index of the largest value of y.
  std::size_t index_of_peak(const std::vector<double> &y);
} // namespace floe::simulation
