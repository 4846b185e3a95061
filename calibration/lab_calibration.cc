#include "calibration/lab_calibration.h"

#include "calibration/calibration_cache.h"
#include "calibration/fitted_formulas.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace floe::calibration
{
  namespace
  {
    using Vec = Eigen::Vector3d;
    using Mat = Eigen::Matrix3d;


    particles::MicroParameters from_unknowns(const Vec &x, const particles::CalibrationInputs &in,
                                             double z, double beta)
    {
      particles::MicroParameters m;
      m.youngs_modulus      = in.ice.compressive_modulus; // E = E_c, as the paper (§4.2)
      m.bond_modulus        = std::exp(x[0]);
      m.normal_strength     = std::exp(x[1]);
      m.shear_strength      = std::exp(x[2]);
      m.stiffness_ratio     = z;
      m.sph_mass            = in.sph_density * M_PI * std::pow(in.diameter, 3) / 6.0;
      m.moment_contribution = beta;
      return m;
    }

    Vec outputs(const LabMeasurement &r)
    {
      return Vec(std::log(r.compressive_modulus), std::log(r.compressive_strength),
                 std::log(r.flexural_strength));
    }

    void print_iteration(std::ostream &log, unsigned int k, const CalibrationIteration &it)
    {
      const auto pct = [](double e) {
        std::ostringstream s;
        s << std::showpos << std::fixed << std::setprecision(1) << 100.0 * e << "%";
        return s.str();
      };
      log << std::setprecision(4) << "  " << std::setw(2) << k << "  b_c " << std::setw(7)
          << it.trial.bond_modulus / 1e6 << " MPa  z " << std::setw(6) << it.trial.stiffness_ratio
          << "  b_n " << std::setw(7) << it.trial.normal_strength / 1e6 << " MPa  b_s "
          << std::setw(7) << it.trial.shear_strength / 1e6 << " MPa  ->  E_c " << std::setw(6)
          << it.measured.compressive_modulus / 1e6 << " (" << pct(it.error_Ec) << ")  sigma_c "
          << std::setw(6) << it.measured.compressive_strength / 1e6 << " ("
          << pct(it.error_sigma_c) << ")  sigma_b " << std::setw(6)
          << it.measured.flexural_strength / 1e6 << " (" << pct(it.error_sigma_b) << ")  ["
          << std::setprecision(3) << it.measured.uniaxial_wall_time + it.measured.bending_wall_time
          << " s]" << std::endl;
    }
  } // namespace

  double CalibrationIteration::max_error() const
  {
    return std::max({std::abs(error_Ec), std::abs(error_sigma_c), std::abs(error_sigma_b)});
  }

  const CalibrationIteration &LabCalibrationResult::verification() const
  {
    if (history.empty())
      throw std::logic_error("calibration has no lab measurement");
    return *std::min_element(history.begin(), history.end(),
                             [](const CalibrationIteration &a, const CalibrationIteration &b) {
                               return a.max_error() < b.max_error();
                             });
  }

  namespace
  {
    /// One Broyden iteration at the z of `first` (the fitted formulas'
    /// start), its measurements appended to result.history.
    void iterate_at(const FittedCalibration &first, const particles::CalibrationInputs &in,
                    const LabCalibrationSettings &s, const Vec &target,
                    LabCalibrationResult &result, std::ostream &log)
    {
      const double z = first.parameters.stiffness_ratio;
      Vec x(std::log(first.parameters.bond_modulus), std::log(first.parameters.normal_strength),
            std::log(first.parameters.shear_strength));
      Mat J = first.jacobian;
      log << std::setprecision(6) << "floe calibrate --method floe: iterating the virtual lab (uniaxial "
          << s.specimens.uniaxial_speed * 1e3 << " mm/s, bending " << s.specimens.bending_speed * 1e3
          << " mm/s, L = " << in.section << " m, D = " << in.diameter << " m, beta = "
          << s.moment_contribution << ", z = " << z << "), stop at " << 100 * s.tolerance << "%"
          << (s.specimens.bending_section == BendingSection::sheet ? "; bending the sheet's section"
                                                                   : "")
          << std::endl;
      Vec y_prev = Vec::Zero(), x_prev = Vec::Zero();
      for (unsigned int k = 0; k < s.max_iterations; ++k)
        {
          CalibrationIteration it;
          it.trial    = from_unknowns(x, in, z, s.moment_contribution);
          it.measured = measure(it.trial, in, s.specimens, "iteration-" + std::to_string(k));
          it.error_Ec = it.measured.compressive_modulus / in.ice.compressive_modulus - 1.0;
          it.error_sigma_c = it.measured.compressive_strength / in.ice.compressive_strength - 1.0;
          it.error_sigma_b = it.measured.flexural_strength / in.ice.flexural_strength - 1.0;
          result.history.push_back(it);
          print_iteration(log, k, it);
          if (it.max_error() <= s.tolerance)
            break;

          const Vec y = outputs(it.measured);
          if (k > 0)
            {
              // Broyden's rank-one update from the last step (good Broyden).
              const Vec dx = x - x_prev, dy = y - y_prev;
              if (dx.squaredNorm() > 0.0)
                J += (dy - J * dx) * dx.transpose() / dx.squaredNorm();
            }
          Vec step = J.fullPivLu().solve(target - y);
          if (!step.allFinite())
            step = first.jacobian.fullPivLu().solve(target - y);
          // Trust region: at most a factor 2 per iteration, so one noisy
          // bending result cannot throw the iteration far from the fit.
          for (int d = 0; d < 3; ++d)
            step[d] = std::clamp(step[d], -std::log(2.0), std::log(2.0));
          x_prev = x;
          y_prev = y;
          x += step;
          // b_n <= b_s <= (6z - 0.3) b_n: where the specimen fails in shear and
          // sigma_c follows b_s (docs/calibration.md).
          x[2] = std::clamp(x[2], x[1], x[1] + std::log(6.0 * z - 0.3));
        }
    }
  } // namespace

  LabCalibrationResult calibrate_by_lab(const particles::CalibrationInputs &in,
                                        const LabCalibrationSettings &s, std::ostream &log)
  {
    const auto t0 = std::chrono::steady_clock::now();
    // The fitted formulas check the inputs and give the start and the Jacobian.
    const FittedCalibration start = fitted_calibration(in, s.moment_contribution);

    const std::string key = cache_key(in, s);
    if (!s.cache_directory.empty())
      if (auto cached = read_cached(s.cache_directory, key))
        {
          log << "floe calibrate --method floe: cached result for these inputs ("
              << cache_file(s.cache_directory, key) << ")" << std::endl;
          cached->from_cache = true;
          cached->wall_time =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          return *cached;
        }

    const Vec target(std::log(in.ice.compressive_modulus), std::log(in.ice.compressive_strength),
                     std::log(in.ice.flexural_strength));
    LabCalibrationResult result;
    iterate_at(start, in, s, target, result, log);
    // The fitted formulas choose z for the lab's bending section. On the
    // sheet's own section sigma_b per b_n is lower, so the lowest z that
    // reaches sigma_c/sigma_b there can be higher (docs/calibration.md): on
    // that section, where z was not given and the lab did not converge, try
    // z 0.05 higher, up to three times and 0.95.
    for (int retry = 0; retry < 3 && !in.stiffness_ratio &&
                        s.specimens.bending_section == BendingSection::sheet &&
                        result.verification().max_error() > s.acceptance;
         ++retry)
      {
        particles::CalibrationInputs raised = in;
        raised.stiffness_ratio = result.history.back().trial.stiffness_ratio + 0.05;
        if (*raised.stiffness_ratio > 0.95)
          break;
        log << "  not within " << 100 * s.acceptance << "% at z = "
            << result.history.back().trial.stiffness_ratio << ": again at z = "
            << *raised.stiffness_ratio << std::endl;
        iterate_at(fitted_calibration(raised, s.moment_contribution), in, s, target, result, log);
      }

    const CalibrationIteration &best = result.verification();
    result.parameters = best.trial;
    result.converged  = best.max_error() <= s.acceptance;
    result.wall_time  = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (result.converged && !s.cache_directory.empty())
      write_cached(s.cache_directory, key, result);
    return result;
  }

  std::string default_cache_directory()
  {
    if (const char *d = std::getenv("FLOE_CACHE_DIR"))
      return d;
    if (const char *d = std::getenv("XDG_CACHE_HOME"))
      return std::string(d) + "/floe";
    if (const char *d = std::getenv("HOME"))
      return std::string(d) + "/.cache/floe";
    return "output/cache";
  }
} // namespace floe::calibration
