#include "analysis/replica_statistics.h"

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

  MeanInterval mean_interval(const SampleStatistics &s, double confidence)
  {
    if (s.n < 2)
      throw std::invalid_argument("a confidence interval of the mean needs two runs or more, got " +
                                  std::to_string(s.n));
    if (!(confidence > 0 && confidence < 1))
      throw std::invalid_argument("a confidence level lies between 0 and 1, got " +
                                  std::to_string(confidence));
    const boost::math::students_t t(double(s.n - 1));
    MeanInterval i;
    i.t_quantile = boost::math::quantile(t, 0.5 * (1 + confidence));
    i.low        = s.mean - i.t_quantile * s.standard_error;
    i.high       = s.mean + i.t_quantile * s.standard_error;
    return i;
  }

  WelchTest welch_test(const SampleStatistics &a, const SampleStatistics &b)
  {
    if (a.n < 2 || b.n < 2)
      throw std::invalid_argument("Welch's test needs two runs or more in each sample, got " +
                                  std::to_string(a.n) + " and " + std::to_string(b.n));
    const double va = a.standard_error * a.standard_error, vb = b.standard_error * b.standard_error;
    if (!(va + vb > 0))
      throw std::invalid_argument("Welch's test needs some spread in the samples; both have none");
    WelchTest w;
    w.difference     = b.mean - a.mean;
    w.standard_error = std::sqrt(va + vb);
    w.t              = w.difference / w.standard_error;
    // Welch-Satterthwaite: (va + vb)^2 / (va^2/(na-1) + vb^2/(nb-1)).
    w.degrees_of_freedom =
      (va + vb) * (va + vb) / (va * va / double(a.n - 1) + vb * vb / double(b.n - 1));
    const boost::math::students_t t(w.degrees_of_freedom);
    w.p_two_sided = 2 * boost::math::cdf(boost::math::complement(t, std::abs(w.t)));
    return w;
  }

  OneWayAnova one_way_anova(const std::vector<std::vector<double>> &groups)
  {
    if (groups.size() < 2)
      throw std::invalid_argument("an analysis of variance needs two groups or more, got " +
                                  std::to_string(groups.size()));
    std::size_t total = 0;
    double      sum   = 0;
    for (const auto &g : groups)
      {
        if (g.empty())
          throw std::invalid_argument("an analysis of variance got an empty group");
        total += g.size();
        for (double x : g)
          sum += x;
      }
    if (total <= groups.size())
      throw std::invalid_argument("an analysis of variance needs a group with two runs or more");
    const double grand = sum / double(total);
    double       between = 0, within = 0;
    for (const auto &g : groups)
      {
        const auto s = statistics_of(g);
        between += double(s.n) * (s.mean - grand) * (s.mean - grand);
        for (double x : g)
          within += (x - s.mean) * (x - s.mean);
      }
    if (!(within > 0))
      throw std::invalid_argument("an analysis of variance needs some spread within the groups");
    OneWayAnova r;
    r.df_between = groups.size() - 1;
    r.df_within  = total - groups.size();
    const double ms_within = within / double(r.df_within);
    r.f                         = (between / double(r.df_between)) / ms_within;
    r.pooled_standard_deviation = std::sqrt(ms_within);
    const boost::math::fisher_f f(double(r.df_between), double(r.df_within));
    r.p = boost::math::cdf(boost::math::complement(f, r.f));
    return r;
  }
} // namespace floe::analysis
