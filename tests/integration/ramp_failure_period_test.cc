// The periodic bending failure of level ice on a sloping structure (issue
// "Field cases": a small sheet against the cone for a few breaking events,
// the load periodic and its period following v / (breaking length) within
// 30%), on the cone's two-dimensional counterpart, cases/ramp-tall: a
// 20 m strip of three layers of 0.1 m spheres driven against a 60-degree
// ramp, with the deep water's inertia and bond dashpots.
//
// The expected period does not come from floe's ramp run. The strip's
// flexural rigidity per unit width, D_f = EI/b, is measured by floe's
// virtual three-point bending test of a beam of the same lattice (the same
// spheres, bonds, layers, rows and width): D_f = E_b h^3 / 12 = L^3 k /
// (48 b) from its mid-span stiffness k. On water of weight rho_w g per unit
// area the strip is a beam on an elastic foundation with characteristic
// length L_c = (D_f / (rho_w g))^(1/4). Under an end load its bending moment
// peaks at L_b = (pi / (2 sqrt 2)) L_c from the end (Hetenyi 1946), so a
// strip that breaks where the moment peaks, and again each time it has
// advanced that far, fails every L_b / v. The run's failures are counted
// by analysis/failure_events.h from its bond-failure log: bursts of at
// least 20 broken bonds ahead of the ramp's toe and within 2 L_b of it.
//
// A periodic failure is a property of the strip and the ramp, not of where
// the strip happens to start, so the test runs three placements: the
// case's, the strip 5 cm farther forward, and 4 cm sideways on the 1 m
// wide ramp. For each (30%, the tolerance; the quasi-static L_b
// leaves out the water's inertia and the ride-up's friction):
//  - the structure's foremost point, written by the run, is the ramp's toe
//    at x = 0 (the mesh's geometry, to 1e-9 m);
//  - at least four failures in the record: a few breaking events;
//  - periodic: every interval between failures within 50% of L_b / v (no
//    failure missed, none doubled), and the load's own spectrum peaks
//    within 30% of L_b / v;
//  - the median interval within 30% of L_b / v.
// Label 'slow': about 40 minutes on one core (the bending test 20 s).
//
// DISABLED: not met. The case's placement passes (failures 1.88, 2.27 and
// 2.31 s apart against L_b/v = 2.30 s, spectrum 2.39 s), but 5 cm forward
// the intervals are 2.53, 1.34 and 0.57 s, and 4 cm sideways there are
// only three failures (docs/validation.md, "The periodic-load test").
// Run with --gtest_also_run_disabled_tests.
//
// The failure statistics over six further placements (the second test).
// After the first failure the sequence is chaotic: a 5 cm shift, or a small
// change of the model, moves every later failure (docs/validation.md). The
// period of a chaotic but regular failure is then a property of its
// statistics, as a field record's is, not of one run. This test's
// criterion was written down and committed before any of its runs was made
// (docs/validation.md, "The failure statistics over placements"), on six
// placements never run before: the case's shifted by (dx, dy) = (-3, 0),
// (-1, 0), (+1, 0), (+3, 0), (0, -2) and (0, +2) cm, each at 1 m/s for 8 s.
// Pooled over the six runs (a periodic failure gives three intervals a run,
// 18 in all):
//  - at least 12 intervals between failures (two thirds of 18);
//  - periodic failures: at least two thirds of the intervals within 50% of
//    L_b / v (the first test's bound for a failure neither missed nor
//    doubled);
//  - the median interval within 30% of L_b / v (the tolerance);
//  - a periodic load: the peak of the six runs' mean power spectrum (each
//    run's Hann-windowed amplitude spectrum from its first contact, on one
//    grid from 0.3 to 5 Hz in steps of 1/28 Hz, squared and averaged) within
//    30% of L_b / v.
// The same criterion at 0.75 m/s (the third test, also written before its
// runs): four of those placements, (-3, 0), (+3, 0), (0, -2) and (0, +2) cm,
// 12 s each; at least 8 intervals (two thirds of 4 x 3); the spectrum's grid
// from 0.2 Hz (5 s, beyond 1.3 L_b / v) in steps of 1/44 Hz.
// Label 'slow': 73 minutes for the 1 m/s test on a 2-core machine, two runs
// at a time (FLOE_TEST_JOBS), each 8 s run 23-24 minutes; 51 minutes for
// the 0.75 m/s one (each 12 s run about 25 minutes).
// Both are DISABLED: not met. In both the failures' intervals and median
// pass and the load's mean spectrum does not (below).
#include "floe_process.h"
#include "lab_support.h"
#include "test_support.h"

#include "analysis/failure_events.h"
#include "analysis/ice_load_analysis.h"
#include "analysis/series_file.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

using namespace floe::test;

namespace
{
  const std::string ramp_case = source_dir + "/cases/ramp-tall/case.prm";

  /// FLOE_TEST_RAMP_SET="Section/Entry=value;..." changes the model of every
  /// run of these tests, the bending test's included, so that a registered
  /// hypothesis (docs/validation.md) is judged by the same criteria on the
  /// same placements. Unset: the case as committed.
  Overrides model_overrides()
  {
    Overrides o;
    const char *env = std::getenv("FLOE_TEST_RAMP_SET");
    if (!env)
      return o;
    std::istringstream list(env);
    std::string item;
    while (std::getline(list, item, ';'))
      {
        if (item.empty())
          continue;
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
          {
            ADD_FAILURE() << "FLOE_TEST_RAMP_SET: '" << item
                          << "' is not Section/Entry=value (entries separated by ';')";
            continue;
          }
        o.push_back({item.substr(0, eq), item.substr(eq + 1)});
      }
    return o;
  }

  /// The model's overrides, then `o`'s (the test's own entries win).
  Overrides with_model(Overrides o)
  {
    Overrides all = model_overrides();
    static bool printed = false; // once per test binary: the log names the model
    if (!printed)
      for (const auto &[key, value] : all)
        std::cout << "[ model     ] " << key << " = " << value << "\n";
    printed = true;
    all.insert(all.end(), o.begin(), o.end());
    return all;
  }

  /// EI / b of the strip (N m), from a virtual three-point bending test of a
  /// 2.4 m beam of the strip's lattice on supports 2 m apart, loaded slowly
  /// (5 mm/s: the fit of the loading branch has r^2 = 1.000).
  double strip_flexural_rigidity()
  {
    const LabRun r = run_lab(ramp_case,
                             with_model({{"Scene/Test", "three-point bending"},
                                         {"Scene/Effects", "bonds, contact, walls"},
                                         {"Water/Plate added mass", "false"},
                                         {"Specimen/Float", "false"},
                                         {"Specimen/Size", "2.4, 0.52, 0.1633"},
                                         {"Specimen/Position", "0, 0, 0"},
                                         {"Loading/Speed", "0.005"},
                                         {"Loading/Maximum displacement", "0.15"},
                                         {"Loading/Stop fraction", "0.5"},
                                         {"Loading/Span", "2.0"},
                                         {"Loading/Roller radius", "0.1"},
                                         {"Loading/Indenter radius", "0.1"}}),
                             "ramp-strip-bending");
    EXPECT_GT(r.result.fit_r2, 0.99) << "the bending test's loading branch is not linear";
    const double h = 0.1633; // the Size the test's E_b refers to (eq 19)
    return r.result.flexural_modulus * h * h * h / 12.0;
  }

  struct RampRun
  {
    double front = 0;
    floe::analysis::FailureSequence failures;
    double load_period = 0; ///< from the load's spectrum (s)
    std::vector<double> time, load; ///< the load along the drift (N)
  };

  Overrides ramp_overrides(double v, double end_time, double reach, const std::string &position)
  {
    std::ostringstream velocity, end;
    velocity << v << ", 0, 0";
    end << end_time;
    return with_model({{"Loading/Pusher velocity", velocity.str()},
                       {"Time/End time", end.str()},
                       {"Specimen/Position", position},
                       {"Field reference/Failure reach", std::to_string(reach)}});
  }

  /// The failures and the load along the drift of a finished run of case `c`.
  RampRun analyse_ramp_run(const CaseParameters &c, const std::string &directory)
  {
    const floe::analysis::SeriesFile s(directory + "/series.h5");
    RampRun r;
    r.front = s.result("structure_front", std::nan(""));
    floe::analysis::FailureEventOptions o;
    o.front = r.front;
    o.reach = c.field.failure_reach;
    o.gap = c.field.failure_event_gap;
    o.min_bonds = c.field.failure_event_bonds;
    const auto &b = s.bond_breaks();
    r.failures = floe::analysis::find_failure_events(b.time, b.x, o); // the drift is +x

    std::vector<double> load(s.column("time").size(), 0.0);
    for (const auto &g : c.structure.contact_groups)
      {
        const auto &fx = s.column(g + "_Fx");
        for (std::size_t k = 0; k < load.size(); ++k)
          load[k] += fx[k];
      }
    floe::analysis::LoadAnalysisOptions lo; // as the field report analyses the load
    lo.start_time = c.field.analysis_start;
    lo.smoothing_window = c.field.smoothing_window;
    r.load_period = floe::analysis::analyse_load(s.column("time"), load, lo).period_from_spectrum;
    r.time = s.column("time");
    r.load = std::move(load);
    return r;
  }

  RampRun run_ramp(double v, double end_time, double reach, const std::string &position)
  {
    TempDir dir("ramp-period");
    CaseParameters c = quiet_case(ramp_case, ramp_overrides(v, end_time, reach, position), dir);
    c.structure.mesh_directory = dir.path();
    std::ostringstream info;
    Simulation sim(c, info);
    sim.setup();
    sim.run();
    return analyse_ramp_run(c, dir.path());
  }

  /// The runs at `positions`, each a `floe run` of one thread, FLOE_TEST_JOBS
  /// (default 2) at a time: the placements are independent, and separate
  /// processes keep each run's arithmetic that of the committed binary.
  std::vector<RampRun> run_ramps_in_parallel(double v, double end_time, double reach,
                                             const std::vector<std::string> &positions)
  {
    const char *jobs_env = std::getenv("FLOE_TEST_JOBS");
    const std::size_t jobs = jobs_env ? std::max(1, std::atoi(jobs_env)) : 2;
    std::vector<std::unique_ptr<TempDir>> dirs;
    std::vector<CaseParameters> cases;
    std::vector<std::vector<std::string>> args;
    for (std::size_t k = 0; k < positions.size(); ++k)
      {
        dirs.push_back(std::make_unique<TempDir>("ramp-statistics-" + std::to_string(k)));
        Overrides o = ramp_overrides(v, end_time, reach, positions[k]);
        o.push_back({"Output/Directory", dirs.back()->path()});
        o.push_back({"Output/Progress", "false"});
        o.push_back({"Output/Snapshot interval", "0"});
        cases.push_back(read_case(ramp_case, o));
        std::vector<std::string> a{"run", ramp_case, "--threads", "1"};
        for (const auto &[key, value] : o)
          {
            a.push_back("--set");
            a.push_back(key + "=" + value);
          }
        args.push_back(std::move(a));
      }

    std::map<pid_t, std::size_t> running;
    std::size_t next = 0;
    while (next < positions.size() || !running.empty())
      {
        while (next < positions.size() && running.size() < jobs)
          {
            const pid_t pid =
              spawn_floe(args[next], dirs[next]->path() + "/floe.log", dirs[next]->path());
            running[pid] = next++;
          }
        int status = 0;
        const pid_t done = ::wait(&status);
        if (done < 0)
          break;
        const std::size_t k = running.at(done);
        running.erase(done);
        const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (!ok)
          {
            ADD_FAILURE() << "the run at Specimen/Position = " << positions[k] << " failed:\n"
                          << read_text(dirs[k]->path() + "/floe.log");
          }
      }

    std::vector<RampRun> runs;
    for (std::size_t k = 0; k < positions.size(); ++k)
      runs.push_back(analyse_ramp_run(cases[k], dirs[k]->path()));

    // FLOE_TEST_KEEP_RUNS=DIR keeps each run's output (series.h5, its CSV,
    // the log) under DIR/v<speed>-<k> for plots; the analysis is unchanged.
    if (const char *keep = std::getenv("FLOE_TEST_KEEP_RUNS"))
      for (std::size_t k = 0; k < positions.size(); ++k)
        {
          std::ostringstream name;
          name << "v" << v << "-" << k;
          const fs::path target = fs::path(keep) / name.str();
          fs::remove_all(target);
          fs::create_directories(target);
          fs::copy(dirs[k]->path(), target, fs::copy_options::recursive);
          std::cout << "[ kept      ] " << positions[k] << " -> " << target.string() << "\n";
        }
    return runs;
  }

  /// The strip's breaking length L_b (m) on hydrostatic water, from its
  /// measured flexural rigidity.
  double strip_breaking_length()
  {
    const double D_f = strip_flexural_rigidity();
    const double rho_w = 1025, g = 9.81; // the case's water and gravity
    const double L_c = std::pow(D_f / (rho_w * g), 0.25);
    const double L_b = M_PI / (2.0 * std::sqrt(2.0)) * L_c;
    report("strip flexural rigidity EI/b (N m)", D_f, 0);
    report("breaking length L_b (m)", L_b, 0);
    return L_b;
  }

  std::string failure_list(const floe::analysis::FailureSequence &f)
  {
    std::ostringstream events;
    for (const auto &e : f.events)
      events << "  t = " << e.start << " s: " << e.bonds << " bonds, " << e.median_distance
             << " m ahead of the toe\n";
    return events.str();
  }

  void expect_period_follows_breaking_length(double v, double end_time)
  {
    const double L_b = strip_breaking_length();
    const double T_b = L_b / v;

    // The case's placement, 5 cm forward, 4 cm sideways.
    for (const std::string position : {"-19.55, 0.24, -0.2", "-19.50, 0.24, -0.2",
                                       "-19.55, 0.20, -0.2"})
      {
        SCOPED_TRACE("Specimen/Position = " + position);
        const RampRun r = run_ramp(v, end_time, 2.0 * L_b, position);
        EXPECT_NEAR(r.front, 0.0, 1e-9) << "the ramp's toe is at x = 0";
        const auto &f = r.failures;
        SCOPED_TRACE("failures:\n" + failure_list(f));
        EXPECT_GE(f.events.size(), 4u) << "fewer than four bending failures in " << end_time << " s";
        for (const double dt : f.intervals)
          EXPECT_NEAR(dt / T_b, 1.0, 0.5) << "interval " << dt << " s against L_b/v = " << T_b << " s";
        report("period from the failures (s)", f.period, T_b);
        EXPECT_NEAR(f.period / T_b, 1.0, 0.3);
        report("period from the load's spectrum (s)", r.load_period, T_b);
        EXPECT_NEAR(r.load_period / T_b, 1.0, 0.3);
      }
  }

  /// The pre-registered criterion of the header's second test (its numbers
  /// are fixed there and in docs/validation.md; do not tune them to a run).
  struct StatisticsPlan
  {
    double v = 0, end_time = 0;         ///< drift (m/s) and record (s)
    std::vector<std::string> positions; ///< Specimen/Position of each run
    std::size_t min_intervals = 0;      ///< two thirds of what a periodic failure gives
    double f0 = 0, df = 0;              ///< the spectrum's grid (Hz), up to 5 Hz
  };

  void expect_failure_statistics_follow_breaking_length(const StatisticsPlan &plan)
  {
    const double v = plan.v, end_time = plan.end_time;
    const double T_b = strip_breaking_length() / v;
    const double f0 = plan.f0, df = plan.df, f1 = 5.0;
    const std::size_t bins = std::size_t(std::lround((f1 - f0) / df)) + 1;

    std::vector<double> intervals, mean_power(bins, 0.0), frequency;
    const std::vector<std::string> &positions = plan.positions;
    const std::vector<RampRun> runs = run_ramps_in_parallel(v, end_time, 2.0 * T_b * v, positions);
    for (std::size_t p = 0; p < positions.size(); ++p)
      {
        const RampRun &r = runs[p];
        const std::string &position = positions[p];
        std::cout << "[ placement ] Specimen/Position = " << position
                  << ", load spectrum's period " << r.load_period << " s, failures:\n"
                  << failure_list(r.failures);
        EXPECT_NEAR(r.front, 0.0, 1e-9) << "the ramp's toe is at x = 0";
        intervals.insert(intervals.end(), r.failures.intervals.begin(), r.failures.intervals.end());

        // The power spectrum from the first contact, on the common grid.
        std::size_t k0 = 0;
        while (k0 < r.load.size() && r.load[k0] == 0.0)
          ++k0;
        ASSERT_LT(k0 + 3, r.load.size()) << "the strip never loads the ramp";
        const std::vector<double> t(r.time.begin() + long(k0), r.time.end());
        const std::vector<double> load(r.load.begin() + long(k0), r.load.end());
        std::vector<double> amplitude;
        floe::analysis::amplitude_spectrum(t, load, f0, f1, bins, frequency, amplitude);
        for (std::size_t k = 0; k < bins; ++k)
          mean_power[k] += amplitude[k] * amplitude[k] / double(positions.size());
      }

    std::ostringstream all;
    for (const double dt : intervals)
      all << " " << dt;
    std::cout << "[ pooled    ] " << intervals.size() << " intervals (s):" << all.str() << "\n";
    ASSERT_GE(intervals.size(), plan.min_intervals)
      << "fewer than " << plan.min_intervals << " intervals between failures in "
      << positions.size() << " runs";

    std::size_t regular = 0;
    for (const double dt : intervals)
      regular += std::abs(dt / T_b - 1.0) <= 0.5 ? 1 : 0;
    report("intervals within 50% of L_b/v (fraction)", double(regular) / double(intervals.size()),
           2.0 / 3.0);
    EXPECT_GE(3 * regular, 2 * intervals.size())
      << "fewer than two thirds of the intervals are within 50% of L_b/v = " << T_b << " s";

    std::vector<double> sorted = intervals;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    report("median interval (s)", median, T_b);
    EXPECT_NEAR(median / T_b, 1.0, 0.3);

    std::cout << "[ spectrum  ] frequency (Hz), mean power (N^2):\n";
    for (std::size_t k = 0; k < bins; ++k)
      std::cout << "  " << frequency[k] << ", " << mean_power[k] << "\n";
    const auto peak = std::max_element(mean_power.begin(), mean_power.end());
    const double spectral_period = 1.0 / frequency[std::size_t(peak - mean_power.begin())];
    report("period of the mean power spectrum's peak (s)", spectral_period, T_b);
    EXPECT_NEAR(spectral_period / T_b, 1.0, 0.3);
  }
} // namespace

TEST(RampFailurePeriod, DISABLED_StripBreaksOncePerBreakingLengthAtOneMetrePerSecond)
{
  expect_period_follows_breaking_length(1.0, 8.0);
}

// DISABLED: not met (run 2026-12-20, docs/validation.md, "The failure
// statistics over placements"). 18 intervals, 12 of them within 50% of
// L_b/v (two thirds: met, at the bound), the median 1.84 s against
// L_b/v = 2.30 s (-19.8%: met), but the mean power spectrum peaks at 1.10 s
// (-51.9%): the load is not periodic at L_b/v. The criterion stays as it
// was registered. Run with --gtest_also_run_disabled_tests. With ice-ice
// friction 0.1 (FLOE_TEST_RAMP_SET="Particles/Friction=0.1", registered
// 2026-12-24, docs/validation.md "The friction between broken pieces"): 19
// intervals, 11 within 50% (not met), median 1.87 s (met), spectrum 0.63 s
// (not met).
TEST(RampFailurePeriod, DISABLED_FailureStatisticsOverSixPlacementsFollowTheBreakingLength)
{
  // 1 m/s, 8 s: failures from about 0.9 s every 2.3 s, three intervals a run.
  expect_failure_statistics_follow_breaking_length(
    {1.0,
     8.0,
     {"-19.58, 0.24, -0.2", "-19.56, 0.24, -0.2", "-19.54, 0.24, -0.2", "-19.52, 0.24, -0.2",
      "-19.55, 0.22, -0.2", "-19.55, 0.26, -0.2"},
     12,
     0.3,
     1.0 / 28.0});
}

// DISABLED: not met (run 2026-12-20, docs/validation.md, "The failure
// statistics over placements"). 13 intervals (at least 8: met), 10 of them
// within 50% of L_b/v (met), the median 2.69 s against L_b/v = 3.06 s
// (-12.3%: met), but the mean power spectrum peaks at 5.0 s, the grid's
// longest period (+63%): the load is not periodic at L_b/v. The criterion
// stays as it was registered. Run with --gtest_also_run_disabled_tests.
TEST(RampFailurePeriod, DISABLED_FailureStatisticsAtThreeQuartersOfAMetrePerSecond)
{
  // 0.75 m/s, 12 s: failures from about 1.1 s every 3.1 s, three intervals a
  // run; the spectrum's grid reaches 5 s (beyond 1.3 L_b/v = 4.0 s) in steps
  // of a quarter of 1/(11 s).
  expect_failure_statistics_follow_breaking_length({0.75,
                                                    12.0,
                                                    {"-19.58, 0.24, -0.2", "-19.52, 0.24, -0.2",
                                                     "-19.55, 0.22, -0.2", "-19.55, 0.26, -0.2"},
                                                    8,
                                                    0.2,
                                                    1.0 / 44.0});
}
