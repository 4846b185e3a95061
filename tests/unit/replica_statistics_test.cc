// The statistics `floe study --seeds` reports over replicas: checked on
// samples whose mean and deviation are known in closed form, and on a large
// sample of a known normal distribution.
#include "analysis/replica_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using floe::analysis::change_between;
using floe::analysis::mean_interval;
using floe::analysis::one_way_anova;
using floe::analysis::statistics_of;
using floe::analysis::welch_test;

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

TEST(ReplicaStatistics, MeanIntervalUsesStudentsQuantile)
{
  // Nine runs at 95%: t(0.975, 8) = 2.306 in every t table (to 3 decimals).
  std::vector<double> nine{137.5, 122.6, 119.8, 122.6, 127.0, 132.0, 114.4, 111.7, 140.1};
  const auto          s = statistics_of(nine);
  const auto          i = mean_interval(s);
  EXPECT_NEAR(i.t_quantile, 2.306, 0.0005);
  EXPECT_NEAR(i.low, s.mean - i.t_quantile * s.standard_error, 1e-12);
  EXPECT_NEAR(i.high, s.mean + i.t_quantile * s.standard_error, 1e-12);
  // Two degrees of freedom have a closed form: F(t) = 1/2 + t / (2 sqrt(2 + t^2)),
  // so the 97.5% quantile is sqrt(2 a^2 / (1 - a^2)) with a = 0.95.
  const auto three = mean_interval(statistics_of({1.0, 2.0, 4.0}));
  EXPECT_NEAR(three.t_quantile, std::sqrt(2 * 0.95 * 0.95 / (1 - 0.95 * 0.95)), 1e-9);
  EXPECT_THROW(mean_interval(statistics_of({1.0})), std::invalid_argument);
  EXPECT_THROW(mean_interval(s, 1.0), std::invalid_argument);
}

TEST(ReplicaStatistics, WelchTestOnTwoDegreesOfFreedomHasItsClosedForm)
{
  // {0, 2} and {3, 5}: means 1 and 4, each se 1, so t = 3 / sqrt 2 on
  // exactly (1 + 1)^2 / (1 + 1) = 2 Welch-Satterthwaite degrees of freedom,
  // where the two-sided p is 1 - |t| / sqrt(2 + t^2).
  const auto w = welch_test(statistics_of({0.0, 2.0}), statistics_of({3.0, 5.0}));
  EXPECT_NEAR(w.difference, 3.0, 1e-15);
  EXPECT_NEAR(w.standard_error, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(w.t, 3 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(w.degrees_of_freedom, 2.0, 1e-12);
  EXPECT_NEAR(w.p_two_sided, 1 - w.t / std::sqrt(2 + w.t * w.t), 1e-12);
}

TEST(ReplicaStatistics, WelchTestRepeatsAWorkedExample)
{
  // A worked example (senseofstudy.com, "Two-Sample Tests", example 4): n = 20,
  // mean 100, s = 15 against n = 20, mean 95, s = 20 gives t = 0.895 on
  // about 35.2 Welch degrees of freedom (se^2 = 11.25 + 20 = 31.25), p > 0.05.
  floe::analysis::SampleStatistics a, b;
  a.n = b.n = 20;
  a.mean = 95, a.standard_deviation = 20, a.standard_error = 20 / std::sqrt(20.0);
  b.mean = 100, b.standard_deviation = 15, b.standard_error = 15 / std::sqrt(20.0);
  const auto w = welch_test(a, b);
  EXPECT_NEAR(w.standard_error, std::sqrt(31.25), 1e-12);
  // The example rounds the se to 5.59 before dividing (5 / 5.59 = 0.8945),
  // so its t is good to 0.001.
  EXPECT_NEAR(w.t, 0.895, 0.001);
  EXPECT_NEAR(w.degrees_of_freedom, 35.2, 0.05);
  EXPECT_GT(w.p_two_sided, 0.05);
  EXPECT_THROW(welch_test(statistics_of({1.0}), b), std::invalid_argument);
  EXPECT_THROW(welch_test(statistics_of({1.0, 1.0}), statistics_of({2.0, 2.0})),
               std::invalid_argument);
}

TEST(ReplicaStatistics, AnovaOfTheTextbookExampleAndItsClosedFormTail)
{
  // Wikipedia, "One-way analysis of variance", its worked example. Group
  // means 5, 9, 10 about a grand mean of 8: 6 (9 + 1 + 4) = 84 between
  // (2 dof); within 16 + 24 + 28 = 68 (15 dof); so F = 42 / (68/15).
  // For 2 numerator dof the tail has a closed form, P(F' > f) = (1 + 2f/d2)^(-d2/2).
  const auto a = one_way_anova({{6, 8, 4, 5, 3, 4}, {8, 12, 9, 11, 6, 8}, {13, 9, 11, 8, 7, 12}});
  EXPECT_EQ(a.df_between, 2u);
  EXPECT_EQ(a.df_within, 15u);
  EXPECT_NEAR(a.f, 42.0 / (68.0 / 15.0), 1e-12);
  EXPECT_NEAR(a.pooled_standard_deviation, std::sqrt(68.0 / 15.0), 1e-12);
  EXPECT_NEAR(a.p, std::pow(1 + 2 * a.f / 15, -7.5), 1e-12);
}

TEST(ReplicaStatistics, AnovaOfTwoGroupsIsThePooledTSquared)
{
  // With two groups F = t^2 of the pooled-variance t test, and their p agree.
  const std::vector<double> a{6, 8, 4, 5, 3, 4}, b{8, 12, 9, 11, 6, 8};
  const auto sa = statistics_of(a), sb = statistics_of(b);
  const double pooled = ((a.size() - 1) * sa.standard_deviation * sa.standard_deviation +
                         (b.size() - 1) * sb.standard_deviation * sb.standard_deviation) /
                        double(a.size() + b.size() - 2);
  const double t = (sb.mean - sa.mean) / std::sqrt(pooled * (1.0 / a.size() + 1.0 / b.size()));
  const auto   anova = one_way_anova({a, b});
  EXPECT_NEAR(anova.f, t * t, 1e-10);
  EXPECT_EQ(anova.df_within, 10u);
  EXPECT_THROW(one_way_anova({a}), std::invalid_argument);
  EXPECT_THROW(one_way_anova({{1.0}, {2.0}}), std::invalid_argument);
  EXPECT_THROW(one_way_anova({a, {}}), std::invalid_argument);
}
