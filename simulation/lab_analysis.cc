#include "simulation/lab_analysis.h"

#include <algorithm>
#include <cmath>

namespace floe::simulation
{
  std::size_t index_of_peak(const std::vector<double> &y)
  {
    return y.empty() ? 0 : std::size_t(std::max_element(y.begin(), y.end()) - y.begin());
  }

  LinearFit fit_linear(const std::vector<double> &x, const std::vector<double> &y,
                       std::size_t first, std::size_t last)
  {
    LinearFit f;
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    std::size_t n = 0;
    for (std::size_t k = first; k < last; ++k, ++n)
      {
        sx += x[k];
        sy += y[k];
        sxx += x[k] * x[k];
        sxy += x[k] * y[k];
        syy += y[k] * y[k];
      }
    if (n < 3)
      return f;
    const double den = n * sxx - sx * sx;
    if (den == 0.0)
      return f;
    f.slope     = (n * sxy - sx * sy) / den;
    f.intercept = (sy - f.slope * sx) / n;
    const double ss_tot = syy - sy * sy / n;
    double ss_res = 0;
    for (std::size_t k = first; k < last; ++k)
      ss_res += std::pow(y[k] - f.slope * x[k] - f.intercept, 2);
    f.r2       = ss_tot > 0 ? 1.0 - ss_res / ss_tot : 1.0;
    f.n_points = n;
    return f;
  }

  LinearFit fit_loading_branch(const std::vector<double> &x,
                               const std::vector<double> &y, double lo, double hi)
  {
    const std::size_t peak = index_of_peak(y);
    if (y.empty() || y[peak] <= 0.0)
      return {};
    // First crossing of lo*peak, then last point below hi*peak before the peak.
    std::size_t first = 0;
    while (first < peak && y[first] < lo * y[peak])
      ++first;
    std::size_t last = first;
    while (last <= peak && y[last] <= hi * y[peak])
      ++last;
    return fit_linear(x, y, first, last);
  }
} // namespace floe::simulation
