// The statistics `floe study --seeds` reports over replicas: checked on
// samples whose mean and deviation are known in closed form, and on a large
// sample of a known normal distribution.
#include "analysis/replica_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using floe::analysis::change_between;
using floe::analysis::statistics_of;

TEST(ReplicaStatistics, TextbookSampleHasItsMeanAndSampleDeviation)
{
  // {2, 4, 4, 4, 5, 5, 7, 9}: mean 5, squared deviations 32, so the
  // sample standard deviation is sqrt(32 / 7).
  const auto s = statistics_of({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.standard_deviation, std::sqrt(32.0 / 7.0), 1e-14);
  EXPECT_NEAR(s.standard_error, std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-14);
  EXPECT_EQ(s.minimum, 2.0);
  EXPECT_EQ(s.maximum, 9.0);
}

TEST(ReplicaStatistics, LoadsThatDifferByLittleKeepTheirDeviation)
{
  // Three loads of about 1e5 N, 1 N apart: deviation exactly 1 N, which a
  // one-pass sum of squares would lose to cancellation at this size.
  const auto s = statistics_of({1e5 + 1, 1e5 + 2, 1e5 + 3});
  EXPECT_DOUBLE_EQ(s.mean, 1e5 + 2);
  EXPECT_NEAR(s.standard_deviation, 1.0, 1e-9);
}

TEST(ReplicaStatistics, OneRunHasNoScatterAndNoneIsEmpty)
{
  const auto one = statistics_of({137.3});
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.mean, 137.3);
  EXPECT_EQ(one.standard_deviation, 0.0);
  EXPECT_EQ(one.standard_error, 0.0);
  const auto none = statistics_of({});
  EXPECT_EQ(none.n, 0u);
  EXPECT_EQ(none.mean, 0.0);
  // A change between single runs has no standard error to count it in.
  const auto c = change_between(one, statistics_of({140.0}));
  EXPECT_NEAR(c.relative, (140.0 - 137.3) / 137.3, 1e-15);
  EXPECT_EQ(c.in_standard_errors, 0.0);
}

TEST(ReplicaStatistics, LargeNormalSampleRecoversItsDistribution)
{
  // 20,000 draws of N(100, 5): the sample deviation's own standard error is
  // about 5 / sqrt(2 n) = 0.025, the mean's 5 / sqrt(n) = 0.035; 5 of each.
  std::mt19937                     rng(7);
  std::normal_distribution<double> normal(100.0, 5.0);
  std::vector<double>              x(20000);
  for (double &v : x)
    v = normal(rng);
  const auto s = statistics_of(x);
  EXPECT_NEAR(s.mean, 100.0, 5 * 0.035);
  EXPECT_NEAR(s.standard_deviation, 5.0, 5 * 0.025);
  EXPECT_NEAR(s.standard_error, 5.0 / std::sqrt(20000.0), 5 * 0.025 / std::sqrt(20000.0));
}

TEST(ReplicaStatistics, ChangeBetweenMeansCountsItsStandardError)
{
  // Means 100 and 105, each with standard error 2: a change of 5%, whose
  // standard error is sqrt(2^2 + 2^2) / 100 = 2.83%, so 1.77 of them.
  floe::analysis::SampleStatistics a, b;
  a.n = b.n = 3;
  a.mean = 100;
  b.mean = 105;
  a.standard_error = b.standard_error = 2;
  const auto c = change_between(a, b);
  EXPECT_NEAR(c.relative, 0.05, 1e-15);
  EXPECT_NEAR(c.relative_standard_error, std::sqrt(8.0) / 100, 1e-15);
  EXPECT_NEAR(c.in_standard_errors, 0.05 / (std::sqrt(8.0) / 100), 1e-12);
}

TEST(ReplicaStatistics, SameDistributionRarelyLooksChangedWithManyRuns)
{
  // Pairs of samples of 30 from one distribution: the change between their
  // means, in its standard errors, is nearly standard normal, so about 5% of
  // 2,000 pairs lie beyond 1.96. Binomial scatter of that fraction: 0.5%;
  // allowed 1.5% (and 30 runs' t is within 0.2% of the normal's).
  std::mt19937                     rng(11);
  std::normal_distribution<double> normal(137.3, 4.0);
  int                              beyond = 0;
  const int                        pairs  = 2000;
  for (int k = 0; k < pairs; ++k)
    {
      std::vector<double> a(30), b(30);
      for (double &v : a)
        v = normal(rng);
      for (double &v : b)
        v = normal(rng);
      if (std::abs(change_between(statistics_of(a), statistics_of(b)).in_standard_errors) > 1.96)
        ++beyond;
    }
  EXPECT_NEAR(double(beyond) / pairs, 0.05, 0.015);
}
