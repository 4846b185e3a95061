// The numbers a field comparison is made of (paper §5, Table 6): the
// maximum ice load, the mean of the load peaks and the dominant load period,
// from a sampled load history F(t). Ice on a cone loads and unloads once per
// bending failure (paper Fig. 22: crack, ride-up, slide-down), so the load
// is a train of peaks; its period is measured two ways that must agree
// within their resolution: from the times between the peaks and from the
// maximum of the amplitude spectrum.
#pragma once

#include <vector>

namespace floe::analysis
{
  struct LoadAnalysisOptions
  {
    /// Centred moving-average window (s) applied before peak picking: it
    /// removes the contact chatter of single particles (a few ms) and keeps
    /// the failure cycles (about a second).
    double smoothing_window = 0.1;
    /// Window (s) of the held maximum: the largest mean of the load over
    /// any window this long. The largest sample can be a spike of a few
    /// milliseconds (the last ones before a sheet fails); this is the load
    /// the ice holds for the window. 0: not computed.
    double hold_time = 0.05;
    /// A peak counts when it rises above both neighbouring valleys by at least
    /// this fraction of the smoothed maximum (topographic prominence).
    double peak_prominence = 0.25;
    /// Analyse from this time (s); below it the record is ignored. A negative
    /// value starts at the first sample with a non-zero load.
    double start_time = -1;
    /// Spectrum band (Hz). min_frequency <= 0: two cycles in the window.
    double min_frequency = 0;
    double max_frequency = 5;
  };

  struct LoadPeak
  {
    double time = 0;       ///< s
    double value = 0;      ///< smoothed load at the peak (N)
    double raw_value = 0;  ///< largest raw load within the smoothing window (N)
    double prominence = 0; ///< N
  };

  struct LoadAnalysis
  {
    double start = 0, end = 0;      ///< analysed window (s)
    std::size_t samples = 0;
    double maximum = 0;             ///< largest raw sample (N)
    double time_of_maximum = 0;     ///< s
    double smoothed_maximum = 0;    ///< largest smoothed value (N)
    /// Largest centred moving average over hold_time, over the samples whose
    /// whole window lies in the analysed one (N); 0 when the window is
    /// shorter than hold_time or hold_time is 0.
    double held_maximum = 0;
    double time_of_held_maximum = 0; ///< centre of that window (s)
    double mean = 0;                ///< time average over the window (N)
    std::vector<LoadPeak> peaks;    ///< of the smoothed load, in time order
    double mean_peak = 0;           ///< mean raw value of the peaks (N)
    /// Median time between successive peaks (s); 0 with fewer than 2 peaks.
    double period_from_peaks = 0;
    /// Spread of those intervals: standard deviation / mean; 0 if < 3 peaks.
    double period_scatter = 0;
    /// 1 / frequency of the largest spectral amplitude in the band (s); 0 if
    /// the window is too short for the band.
    double period_from_spectrum = 0;
    /// How far that period stands out: the largest amplitude over the
    /// largest other local maximum of the spectrum (an end bin counts when it
    /// exceeds its neighbour). 1 is a tie, 0 when there is no other maximum.
    /// A spectrum of a few cycles has several peaks of about the same
    /// height, and its "dominant" period is then only the tallest of them.
    double spectrum_peak_ratio = 0;
    /// Whether the largest amplitude is an end bin of the band. At the low
    /// end (two cycles in the window) it is a trend or a period the record
    /// is too short to resolve, not a period found.
    bool spectrum_peak_at_band_edge = false;
    std::vector<double> frequency, amplitude; ///< one-sided amplitude spectrum (Hz, N)

    /// Whether the load has a period to report: at least three peaks, so at
    /// least two intervals. One interval repeats nothing; the field summary
    /// then says "not periodic" and the study table leaves the periods out.
    bool periodic() const { return peaks.size() >= 3; }
  };

  /// Centred moving average: the mean of the samples within +-window/2 of
  /// each sample time (the ends use the samples that exist).
  std::vector<double> moving_average(const std::vector<double> &t, const std::vector<double> &f,
                                     double window);

  /// Amplitude spectrum |F(f)| of f(t) - mean with a Hann window, evaluated
  /// directly (a DFT on the sample times, so the samples need not be evenly
  /// spaced) at `n` frequencies from f0 to f1. A pure sine of amplitude A
  /// gives A at its frequency.
  void amplitude_spectrum(const std::vector<double> &t, const std::vector<double> &f, double f0,
                          double f1, std::size_t n, std::vector<double> &frequency,
                          std::vector<double> &amplitude);

  /// Everything above for one load history (t ascending, same length as f).
  /// Throws std::invalid_argument on mismatched or too short input.
  LoadAnalysis analyse_load(const std::vector<double> &t, const std::vector<double> &f,
                            const LoadAnalysisOptions &options = {});
} // namespace floe::analysis
