// The load-history analysis against signals whose maximum, peaks and period
// are known in closed form.
#include "analysis/ice_load_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace floe::analysis;

namespace
{
  std::vector<double> times(double dt, double T)
  {
    std::vector<double> t;
    for (std::size_t i = 0; double(i) * dt <= T; ++i)
      t.push_back(double(i) * dt);
    return t;
  }

  /// A bending-failure load train: the load rises linearly for 80% of each
  /// period to the cycle's peak and falls to zero in the remaining 20%
  /// (the sheet loads the cone, breaks, the pieces slide off).
  double sawtooth(double t, double period, const std::vector<double> &peaks)
  {
    const std::size_t k = std::size_t(t / period);
    const double      phase = t / period - double(k);
    const double      top = peaks[k % peaks.size()];
    return phase < 0.8 ? top * phase / 0.8 : top * (1.0 - phase) / 0.2;
  }
} // namespace

TEST(IceLoadAnalysis, SineAmplitudeAndPeriodFromSpectrum)
{
  // A sine of amplitude 40 kN at 1/2.43 Hz on a 100 kN mean over 20 s: the
  // Hann-windowed amplitude spectrum peaks at the sine's frequency with its
  // amplitude (exact for a whole number of cycles, within the window's
  // scalloping loss of 0.5% on a grid of 4 points per 1/T otherwise).
  const double period = 2.43;
  const auto   t = times(1e-3, 20.0);
  std::vector<double> f;
  for (double ti : t)
    f.push_back(1e5 + 4e4 * std::sin(2 * M_PI * ti / period));
  LoadAnalysisOptions o;
  o.start_time = 0;
  const LoadAnalysis a = analyse_load(t, f, o);
  EXPECT_NEAR(a.period_from_spectrum, period, 0.01 * period);
  double peak = 0;
  for (double v : a.amplitude)
    peak = std::max(peak, v);
  EXPECT_NEAR(peak, 4e4, 0.02 * 4e4);
  EXPECT_NEAR(a.maximum, 1.4e5, 1.0);
  // 8.23 cycles: the partial one shifts the time average by
  // A T/(2 pi t_end) (1 - cos(2 pi t_end / T)) exactly (trapezoid rule: 1e-3 N).
  EXPECT_NEAR(a.mean, 1e5 + 4e4 * period / (2 * M_PI * 20.0) * (1 - std::cos(2 * M_PI * 20.0 / period)), 1.0);
  // Peaks every period: 8 of them in 20 s, the median interval the period.
  EXPECT_EQ(a.peaks.size(), 8u);
  EXPECT_NEAR(a.period_from_peaks, period, 2e-3);
  EXPECT_LT(a.period_scatter, 1e-3);
}

TEST(IceLoadAnalysis, SawtoothLoadTrainWithChatter)
{
  // Eight failure cycles of 2.43 s with different peak loads, plus contact
  // chatter: a 4 ms, +-15 kN square ripple (single particles hitting the
  // cone). The smoothing window (0.1 s) removes the ripple for peak picking;
  // the raw maximum keeps it: largest peak 175.8 kN + 15 kN at most.
  const double period = 2.43;
  const std::vector<double> tops = {150e3, 120e3, 175.8e3, 140e3, 160e3, 130e3, 165e3, 145e3};
  const auto t = times(1e-3, 8 * period - 1e-3);
  std::vector<double> f;
  for (double ti : t)
    f.push_back(sawtooth(ti, period, tops) + (int(ti / 0.004) % 2 ? 15e3 : -15e3));
  LoadAnalysisOptions o;
  o.start_time = 0;
  const LoadAnalysis a = analyse_load(t, f, o);
  ASSERT_EQ(a.peaks.size(), tops.size());
  EXPECT_NEAR(a.period_from_peaks, period, 0.01 * period);
  EXPECT_LT(a.period_scatter, 0.02);
  EXPECT_NEAR(a.period_from_spectrum, period, 0.03 * period);
  EXPECT_LE(a.maximum, 175.8e3 + 15e3 + 1.0);
  EXPECT_GE(a.maximum, 175.8e3 + 15e3 - 0.02 * 175.8e3);
  double mean_top = 0;
  for (double v : tops)
    mean_top += v;
  mean_top /= double(tops.size());
  // Each raw peak is its cycle's top plus the ripple, less the rise missed
  // within the 0.1 s window of the smoothed peak's time (the slope times
  // 0.1 s is at most 9 kN).
  EXPECT_NEAR(a.mean_peak, mean_top + 15e3, 10e3);
}

TEST(IceLoadAnalysis, APeriodNeedsThreePeaks)
{
  // Two failure cycles give one interval, which repeats nothing: not
  // periodic, though the median interval is defined. Three cycles give two
  // equal intervals: periodic, with the cycle's period.
  const double period = 2.43;
  LoadAnalysisOptions o;
  o.start_time = 0;
  for (std::size_t cycles : {2u, 3u})
    {
      const auto t = times(1e-3, double(cycles) * period - 1e-3);
      std::vector<double> f;
      for (double ti : t)
        f.push_back(sawtooth(ti, period, {150e3}));
      const LoadAnalysis a = analyse_load(t, f, o);
      ASSERT_EQ(a.peaks.size(), cycles);
      EXPECT_EQ(a.periodic(), cycles >= 3) << cycles << " cycles";
      EXPECT_NEAR(a.period_from_peaks, period, 0.01 * period);
    }
}

TEST(IceLoadAnalysis, HeldMaximumAveragesASpikeAway)
{
  // A sheet holding 30 kN for 0.4 s with a 10 ms spike to 50 kN in its
  // middle (the last milliseconds before a failure), sampled every 1 ms.
  // The maximum is the spike; held for 50 ms the load is the window's
  // mean, (40 ms x 30 kN + 10 ms x 50 kN) / 50 ms = 34 kN, within one
  // sample's share (20 kN / 50 = 0.4 kN) of the window's edges. Three
  // samples of 400 kN at the record's end count only in windows that lie
  // inside the record (1.2 MN / 51 samples = 24 kN); the half window at
  // the last sample would make them 1.2 MN / 26 = 46 kN.
  const auto t = times(1e-3, 0.6);
  std::vector<double> f;
  for (double ti : t)
    f.push_back(ti < 0.1 || ti > 0.5 ? 0.0 : (ti >= 0.2995 && ti < 0.3095 ? 50e3 : 30e3));
  for (std::size_t k = t.size() - 3; k < t.size(); ++k)
    f[k] = 400e3; // a spike on the last three samples
  LoadAnalysisOptions o;
  o.start_time = 0;
  o.hold_time = 0.05;
  const LoadAnalysis a = analyse_load(t, f, o);
  EXPECT_DOUBLE_EQ(a.maximum, 400e3);
  EXPECT_NEAR(a.held_maximum, 34e3, 0.4e3);
  EXPECT_NEAR(a.time_of_held_maximum, 0.304, 0.026); // a window that holds the spike
  // Longer than the spike's neighbourhood: 0.4 s x 30 kN + 10 ms x 20 kN over 0.4 s.
  o.hold_time = 0.4;
  EXPECT_NEAR(analyse_load(t, f, o).held_maximum, 30e3 + 20e3 * 0.01 / 0.4, 0.1e3);
  // Off, and a window longer than the record: not computed.
  o.hold_time = 0;
  EXPECT_EQ(analyse_load(t, f, o).held_maximum, 0.0);
  o.hold_time = 1.0;
  EXPECT_EQ(analyse_load(t, f, o).held_maximum, 0.0);
}

TEST(IceLoadAnalysis, UnevenSamplingAndStartAtFirstLoad)
{
  // Samples at irregular spacing (0.5 to 1.5 ms), no load for the first
  // 3 s (the sheet has not reached the structure): the window starts at the
  // first non-zero load and the period is still found.
  const double period = 1.7;
  std::vector<double> t, f;
  double ti = 0;
  for (std::size_t i = 0; ti < 3.0 + 10 * period; ++i)
    {
      t.push_back(ti);
      f.push_back(ti < 3.0 ? 0.0 : 5e4 * (1.0 - std::cos(2 * M_PI * (ti - 3.0) / period)));
      ti += 1e-3 * (1.0 + 0.5 * std::sin(0.37 * double(i)));
    }
  const LoadAnalysis a = analyse_load(t, f);
  EXPECT_GT(a.start, 3.0);
  EXPECT_LT(a.start, 3.002);
  EXPECT_NEAR(a.period_from_spectrum, period, 0.01 * period);
  EXPECT_NEAR(a.period_from_peaks, period, 0.005 * period);
  EXPECT_NEAR(a.maximum, 1e5, 10.0);
}

TEST(IceLoadAnalysis, RefusesBadInput)
{
  EXPECT_THROW(analyse_load({0, 1, 2}, {0, 1}), std::invalid_argument);
  EXPECT_THROW(analyse_load({0, 1, 2}, {0, 0, 0}), std::invalid_argument);
}

TEST(IceLoadAnalysis, SpectrumPeakRatioIsTheAmplitudeRatioOfTwoSines)
{
  // 30 kN at 0.5 Hz and 15 kN at 2 Hz over 40 s: both frequencies lie on the
  // grid (f0 = 2/T = 0.05 Hz, step 1/(4T)) and are whole numbers of cycles,
  // so the Hann spectrum gives each its amplitude and the ratio is 2; their
  // main lobes (4/T = 0.1 Hz wide) are 1.5 Hz apart. Tolerance 1%: each
  // sine's leakage into the other's bin, 40 and more bins of 1/T away, where
  // Hann's side lobes have fallen below 1e-5 of the main lobe.
  const auto t = times(1e-2, 40.0);
  std::vector<double> f;
  for (double ti : t)
    f.push_back(5e4 + 3e4 * std::sin(2 * M_PI * 0.5 * ti) + 1.5e4 * std::sin(2 * M_PI * 2.0 * ti));
  LoadAnalysisOptions o;
  o.start_time = 0;
  const LoadAnalysis a = analyse_load(t, f, o);
  EXPECT_NEAR(a.period_from_spectrum, 2.0, 0.01);
  EXPECT_NEAR(a.spectrum_peak_ratio, 2.0, 0.02);
  EXPECT_FALSE(a.spectrum_peak_at_band_edge);
}

TEST(IceLoadAnalysis, SpectrumPeakAtTheBandsLowEndIsFlagged)
{
  // A sine of period 60 s in a 20 s record is mostly a trend: its spectrum
  // falls from the band's lowest frequency (2/T = 0.1 Hz) on, and the
  // "period" there is the band's end, 10 s, not the sine's. The flag says so.
  const auto t = times(1e-2, 20.0);
  std::vector<double> f;
  for (double ti : t)
    f.push_back(5e4 + 3e4 * std::sin(2 * M_PI * ti / 60.0));
  LoadAnalysisOptions o;
  o.start_time = 0;
  const LoadAnalysis a = analyse_load(t, f, o);
  EXPECT_TRUE(a.spectrum_peak_at_band_edge);
  EXPECT_NEAR(a.period_from_spectrum, 10.0, 1e-6);
}
