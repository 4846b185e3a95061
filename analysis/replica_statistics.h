// A field run's maximum load is one sample of a scattered quantity: a
// random packing, the added-mass grid's origin and round-off move it by
// about ±6% (docs/validation.md, "The added-mass grid"). So a change that
// a study reads from one run per value (the sheet's width, a model) can be
// scatter. These are the statistics `floe study --seeds` reports over the
// runs of one value (replicas that differ only in the packing's seed), and
// the change between two values' means with its standard error.
#pragma once

#include <cstddef>
#include <vector>

namespace floe::analysis
{
  struct SampleStatistics
  {
    std::size_t n = 0;
    double mean = 0;
    /// Sample standard deviation (divisor n - 1); 0 for n < 2.
    double standard_deviation = 0;
    /// Standard error of the mean, sd / sqrt(n); 0 for n < 2.
    double standard_error = 0;
    double minimum = 0, maximum = 0;
  };

  /// The statistics of a sample; n = 0 gives all zeros.
  SampleStatistics statistics_of(const std::vector<double> &sample);

  struct MeanChange
  {
    /// (to.mean - from.mean) / from.mean; 0 when from.mean is 0.
    double relative = 0;
    /// Standard error of that change for independent samples,
    /// sqrt(se_from^2 + se_to^2) / |from.mean| (first order in the errors).
    double relative_standard_error = 0;
    /// relative / relative_standard_error: how many standard errors the
    /// change is; 0 when the error is 0 (single runs: no scatter known).
    double in_standard_errors = 0;
  };

  /// The change from one value's mean to the next value's.
  MeanChange change_between(const SampleStatistics &from, const SampleStatistics &to);
} // namespace floe::analysis
