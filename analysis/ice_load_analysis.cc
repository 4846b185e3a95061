#include "analysis/ice_load_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace floe::analysis
{
  std::vector<double> moving_average(const std::vector<double> &t, const std::vector<double> &f,
                                     double window)
  {
    const std::size_t n = t.size();
    std::vector<double> s(n, 0.0);
    if (window <= 0)
      return f;
    std::size_t lo = 0, hi = 0; // samples [lo, hi) lie within the window
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        while (hi < n && t[hi] <= t[i] + 0.5 * window)
          sum += f[hi++];
        while (t[lo] < t[i] - 0.5 * window)
          sum -= f[lo++];
        s[i] = sum / double(hi - lo);
      }
    return s;
  }

  void amplitude_spectrum(const std::vector<double> &t, const std::vector<double> &f, double f0,
                          double f1, std::size_t n, std::vector<double> &frequency,
                          std::vector<double> &amplitude)
  {
    const std::size_t m = t.size();
    frequency.assign(n, 0.0);
    amplitude.assign(n, 0.0);
    if (m < 3 || n == 0)
      return;
    const double T = t.back() - t.front();
    // Hann window times the sample's share of the record (midpoint rule).
    std::vector<double> weight(m);
    double weight_sum = 0, mean = 0, dt_sum = 0;
    for (std::size_t i = 0; i < m; ++i)
      {
        const double dt = 0.5 * (t[std::min(i + 1, m - 1)] - t[i == 0 ? 0 : i - 1]);
        mean += f[i] * dt;
        dt_sum += dt;
        const double hann = 0.5 * (1.0 - std::cos(2.0 * M_PI * (t[i] - t.front()) / T));
        weight[i] = hann * dt;
        weight_sum += weight[i];
      }
    mean /= dt_sum;
    for (std::size_t k = 0; k < n; ++k)
      {
        const double fk = n == 1 ? f0 : f0 + (f1 - f0) * double(k) / double(n - 1);
        double re = 0, im = 0;
        for (std::size_t i = 0; i < m; ++i)
          {
            const double phase = 2.0 * M_PI * fk * (t[i] - t.front());
            const double x = weight[i] * (f[i] - mean);
            re += x * std::cos(phase);
            im -= x * std::sin(phase);
          }
        frequency[k] = fk;
        // A sine of amplitude A contributes A/2 * weight_sum: scale back to A.
        amplitude[k] = 2.0 * std::hypot(re, im) / weight_sum;
      }
  }

  namespace
  {
    /// Topographic prominence of the local maximum at i: its height above the
    /// higher of the two lowest valleys that separate it from higher ground.
    double prominence(const std::vector<double> &s, std::size_t i, std::size_t first,
                      std::size_t last)
    {
      double left_min = s[i], right_min = s[i];
      for (std::size_t j = i; j-- > first;)
        {
          if (s[j] > s[i])
            break;
          left_min = std::min(left_min, s[j]);
        }
      for (std::size_t j = i + 1; j < last; ++j)
        {
          if (s[j] > s[i])
            break;
          right_min = std::min(right_min, s[j]);
        }
      return s[i] - std::max(left_min, right_min);
    }
  } // namespace

  LoadAnalysis analyse_load(const std::vector<double> &t, const std::vector<double> &f,
                            const LoadAnalysisOptions &o)
  {
    if (t.size() != f.size())
      throw std::invalid_argument("analyse_load: " + std::to_string(t.size()) + " times but " +
                                  std::to_string(f.size()) + " loads");
    LoadAnalysis a;
    // The window: from the start time (or the first non-zero load) to the end.
    std::size_t first = 0;
    if (o.start_time >= 0)
      while (first < t.size() && t[first] < o.start_time)
        ++first;
    else
      while (first < f.size() && f[first] == 0.0)
        ++first;
    if (t.size() - first < 3)
      throw std::invalid_argument("analyse_load: fewer than 3 samples with load to analyse");
    const std::vector<double> tw(t.begin() + first, t.end()), fw(f.begin() + first, f.end());
    const std::size_t n = tw.size();
    a.start = tw.front();
    a.end = tw.back();
    a.samples = n;

    const auto max_it = std::max_element(fw.begin(), fw.end());
    a.maximum = *max_it;
    a.time_of_maximum = tw[std::size_t(max_it - fw.begin())];
    double integral = 0;
    for (std::size_t i = 1; i < n; ++i)
      integral += 0.5 * (fw[i] + fw[i - 1]) * (tw[i] - tw[i - 1]);
    a.mean = a.end > a.start ? integral / (a.end - a.start) : fw.front();

    if (o.hold_time > 0 && a.end - a.start >= o.hold_time)
      {
        const std::vector<double> held = moving_average(tw, fw, o.hold_time);
        for (std::size_t i = 0; i < n; ++i)
          if (tw[i] - 0.5 * o.hold_time >= a.start && tw[i] + 0.5 * o.hold_time <= a.end &&
              held[i] > a.held_maximum)
            {
              a.held_maximum = held[i];
              a.time_of_held_maximum = tw[i];
            }
      }

    const std::vector<double> s = moving_average(tw, fw, o.smoothing_window);
    a.smoothed_maximum = *std::max_element(s.begin(), s.end());
    const double threshold = o.peak_prominence * a.smoothed_maximum;
    for (std::size_t i = 1; i + 1 < n; ++i)
      {
        if (!(s[i] > s[i - 1] && s[i] >= s[i + 1]))
          continue;
        const double p = prominence(s, i, 0, n);
        if (p < threshold)
          continue;
        LoadPeak k;
        k.time = tw[i];
        k.value = s[i];
        k.prominence = p;
        for (std::size_t j = i; j-- > 0 && tw[j] >= tw[i] - o.smoothing_window;)
          k.raw_value = std::max(k.raw_value, fw[j]);
        for (std::size_t j = i; j < n && tw[j] <= tw[i] + o.smoothing_window; ++j)
          k.raw_value = std::max(k.raw_value, fw[j]);
        a.peaks.push_back(k);
      }
    if (!a.peaks.empty())
      {
        double sum = 0;
        for (const auto &k : a.peaks)
          sum += k.raw_value;
        a.mean_peak = sum / double(a.peaks.size());
      }
    if (a.peaks.size() >= 2)
      {
        std::vector<double> dt;
        for (std::size_t k = 1; k < a.peaks.size(); ++k)
          dt.push_back(a.peaks[k].time - a.peaks[k - 1].time);
        std::vector<double> sorted = dt;
        std::sort(sorted.begin(), sorted.end());
        const std::size_t h = sorted.size() / 2;
        a.period_from_peaks = sorted.size() % 2 ? sorted[h] : 0.5 * (sorted[h - 1] + sorted[h]);
        if (dt.size() >= 2)
          {
            const double mean = std::accumulate(dt.begin(), dt.end(), 0.0) / double(dt.size());
            double var = 0;
            for (double d : dt)
              var += (d - mean) * (d - mean);
            a.period_scatter = std::sqrt(var / double(dt.size() - 1)) / mean;
          }
      }

    const double T = a.end - a.start;
    const double f0 = o.min_frequency > 0 ? o.min_frequency : 2.0 / T;
    if (T > 0 && f0 < o.max_frequency)
      {
        // Four grid points per 1/T (the Hann main lobe is 4/T wide).
        const std::size_t bins = std::size_t(std::ceil(4.0 * (o.max_frequency - f0) * T)) + 1;
        amplitude_spectrum(tw, fw, f0, o.max_frequency, std::min<std::size_t>(bins, 20000),
                           a.frequency, a.amplitude);
        const auto peak = std::max_element(a.amplitude.begin(), a.amplitude.end());
        const std::size_t top = std::size_t(peak - a.amplitude.begin());
        a.period_from_spectrum = 1.0 / a.frequency[top];
        a.spectrum_peak_at_band_edge = top == 0 || top + 1 == a.amplitude.size();
        const std::vector<double> &A = a.amplitude;
        // The largest other local maximum; an end bin counts when it exceeds
        // its one neighbour, and of a plateau only its first bin counts.
        double next = 0;
        if (A.size() > 1)
          for (std::size_t i = 0; i < A.size(); ++i)
            {
              const bool rises_to = i == 0 || A[i] > A[i - 1];
              const bool falls_after = i + 1 == A.size() || A[i] >= A[i + 1];
              if (i != top && rises_to && falls_after)
                next = std::max(next, A[i]);
            }
        a.spectrum_peak_ratio = next > 0 ? A[top] / next : 0;
      }
    return a;
  }
} // namespace floe::analysis
