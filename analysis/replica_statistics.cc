#include "analysis/replica_statistics.h"

#include <algorithm>
#include <cmath>

namespace floe::analysis
{
  SampleStatistics statistics_of(const std::vector<double> &sample)
  {
    SampleStatistics s;
    s.n = sample.size();
    if (s.n == 0)
      return s;
    double sum = 0;
    for (double x : sample)
      sum += x;
    s.mean    = sum / double(s.n);
    s.minimum = *std::min_element(sample.begin(), sample.end());
    s.maximum = *std::max_element(sample.begin(), sample.end());
    if (s.n < 2)
      return s;
    // Two passes: the deviations from the mean, not sum(x^2) - n mean^2,
    // which cancels for loads of 1e5 N that differ by a few per cent.
    double squares = 0;
    for (double x : sample)
      squares += (x - s.mean) * (x - s.mean);
    s.standard_deviation = std::sqrt(squares / double(s.n - 1));
    s.standard_error     = s.standard_deviation / std::sqrt(double(s.n));
    return s;
  }

  MeanChange change_between(const SampleStatistics &from, const SampleStatistics &to)
  {
    MeanChange c;
    if (from.mean == 0)
      return c;
    c.relative = (to.mean - from.mean) / from.mean;
    c.relative_standard_error =
      std::sqrt(from.standard_error * from.standard_error + to.standard_error * to.standard_error) /
      std::abs(from.mean);
    if (c.relative_standard_error > 0)
      c.in_standard_errors = c.relative / c.relative_standard_error;
    return c;
  }
} // namespace floe::analysis
