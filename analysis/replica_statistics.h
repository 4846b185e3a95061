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

  // The tests a registered criterion over replicas needs (docs/validation.md,
  // "The width test's runs"): until 2026-12-22 they were done by hand from
  // the runs' maxima. Distributions from Boost.Math (Student's t, Fisher's F).

  /// Two-sided confidence interval of a sample's mean: mean -/+ t * se, with
  /// t the (1 + confidence)/2 quantile of Student's t on n - 1 degrees of
  /// freedom (2.306 for nine runs at 95%).
  struct MeanInterval
  {
    double low = 0, high = 0;
    double t_quantile = 0;
  };

  /// Throws std::invalid_argument for n < 2 or a confidence outside (0, 1).
  MeanInterval mean_interval(const SampleStatistics &s, double confidence = 0.95);

  /// Welch's t test of two independent samples with unequal spreads:
  /// difference = mean(b) - mean(a), its standard error sqrt(se_a^2 + se_b^2),
  /// t = difference / standard error on the Welch-Satterthwaite degrees of
  /// freedom, and the two-sided p of |t|.
  struct WelchTest
  {
    double difference = 0, standard_error = 0, t = 0;
    double degrees_of_freedom = 0;
    double p_two_sided = 1;
  };

  /// Throws std::invalid_argument unless both samples have n >= 2 and some
  /// spread between them (se_a + se_b > 0).
  WelchTest welch_test(const SampleStatistics &a, const SampleStatistics &b);

  /// One-way analysis of variance: do k groups share one mean? F = (between-
  /// group mean square) / (within-group mean square) on (k - 1, N - k)
  /// degrees of freedom, p = P(F' > F). With two groups F is the square of
  /// the pooled-variance t.
  struct OneWayAnova
  {
    double      f = 0;
    std::size_t df_between = 0, df_within = 0;
    double      p = 1;
    /// sqrt(within-group mean square): the spread common to the groups.
    double pooled_standard_deviation = 0;
  };

  /// Throws std::invalid_argument for fewer than two groups, an empty group,
  /// no within-group degrees of freedom (N = k) or no spread within groups.
  OneWayAnova one_way_anova(const std::vector<std::vector<double>> &groups);
} // namespace floe::analysis
