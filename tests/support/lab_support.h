// Helpers of the virtual-lab integration tests: run a lab case into a
// temporary folder, read its curve.csv back as a user would, fit the rising
// branch independently of floe's own analysis.
#pragma once

#include "simulation/lab_analysis.h"
#include "simulation/parameters.h"
#include "simulation/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace floe::test
{
  namespace fs = std::filesystem;
  using namespace floe::simulation;
  using Overrides = std::vector<std::pair<std::string, std::string>>;

  class TempDir
  {
  public:
    explicit TempDir(const std::string &tag)
    {
      path_ = fs::temp_directory_path() / ("floe-" + tag + "-" + std::to_string(::getpid()));
      fs::remove_all(path_);
      fs::create_directories(path_);
    }
    ~TempDir()
    {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
    std::string path() const { return path_.string(); }

  private:
    fs::path path_;
  };

  struct Curve
  {
    std::vector<double> displacement, load, strain, stress;
  };

  inline Curve read_curve(const std::string &file)
  {
    Curve c;
    std::ifstream in(file);
    EXPECT_TRUE(in.good()) << "cannot read " << file;
    std::string line;
    std::getline(in, line); // header
    while (std::getline(in, line))
      {
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream s(line);
        double d, f, e, sig, lat;
        if (s >> d >> f >> e >> sig >> lat)
          {
            c.displacement.push_back(d);
            c.load.push_back(f);
            c.strain.push_back(e);
            c.stress.push_back(sig);
          }
      }
    return c;
  }

  /// Least squares of y(x) over the rising branch between lo and hi times
  /// the peak of y (before the peak): slope and coefficient of
  /// determination, computed here from the curve file.
  struct Fit
  {
    double slope = 0, r2 = 0;
    std::size_t n = 0;
  };
  inline Fit fit_rising_branch(const std::vector<double> &x, const std::vector<double> &y, double lo,
                        double hi)
  {
    const std::size_t peak = std::size_t(std::max_element(y.begin(), y.end()) - y.begin());
    std::vector<std::size_t> idx;
    std::size_t k = 0;
    while (k < peak && y[k] < lo * y[peak])
      ++k;
    for (; k <= peak && y[k] <= hi * y[peak]; ++k)
      idx.push_back(k);
    Fit f;
    f.n = idx.size();
    if (f.n < 3)
      return f;
    double mx = 0, my = 0;
    for (auto i : idx)
      mx += x[i], my += y[i];
    mx /= f.n;
    my /= f.n;
    double sxx = 0, sxy = 0, syy = 0;
    for (auto i : idx)
      {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
        syy += (y[i] - my) * (y[i] - my);
      }
    f.slope = sxy / sxx;
    f.r2    = sxy * sxy / (sxx * syy);
    return f;
  }

  struct LabRun
  {
    LabResult   result;
    Curve       curve;
    std::size_t n_bonds = 0, n_intact = 0, n_particles = 0;
    std::size_t n_sph_parts = 0; ///< DS particles with an SPH part (effect 'sph')
  };

  /// The case with `overrides`, writing to `dir` with no progress lines
  /// and no snapshots (what every test run wants).
  inline CaseParameters quiet_case(const std::string &case_file, Overrides overrides,
                                   const TempDir &dir)
  {
    overrides.push_back({"Output/Directory", dir.path()});
    overrides.push_back({"Output/Progress", "false"});
    overrides.push_back({"Output/Snapshot interval", "0"});
    return read_case(case_file, overrides);
  }

  inline LabRun run_lab(const std::string &case_file, Overrides overrides, const std::string &tag)
  {
    TempDir dir(tag);
    const CaseParameters c = quiet_case(case_file, std::move(overrides), dir);
    std::ostringstream info;
    Simulation sim(c, info);
    sim.setup();
    LabRun r;
    r.result      = sim.run();
    r.curve       = read_curve(dir.path() + "/curve.csv");
    r.n_bonds     = sim.bonds().n_bonds();
    r.n_intact    = sim.bonds().n_intact();
    r.n_particles = sim.particles().n_particles();
    r.n_sph_parts = sim.report().n_sph_ds;
    EXPECT_TRUE(fs::exists(dir.path() + "/series.h5"));
    EXPECT_TRUE(fs::exists(dir.path() + "/particles.pvd"));
    return r;
  }

  /// A peak followed by fracture: bonds broke, the load dropped after the
  /// maximum, and the maximum is not at the first or last point.
  inline void expect_peak_with_fracture(const LabRun &r)
  {
    const auto &F = r.curve.load;
    ASSERT_GT(F.size(), 20u);
    const std::size_t peak = std::size_t(std::max_element(F.begin(), F.end()) - F.begin());
    EXPECT_GT(peak, 5u);
    EXPECT_LT(peak + 1, F.size());
    EXPECT_LT(F.back(), 0.9 * F[peak]) << "no post-peak drop";
    EXPECT_LT(r.n_intact, r.n_bonds) << "no broken bonds";
    EXPECT_NEAR(r.result.peak_load, F[peak], 1e-6 * F[peak]);
  }

  inline const std::string source_dir = FLOE_SOURCE_DIR;
} // namespace floe::test
