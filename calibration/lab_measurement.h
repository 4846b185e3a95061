// Measuring a set of particle micro-parameters in floe's virtual lab: the
// uniaxial compression test (paper §3.2) and the three-point bending test
// (§3.3) on specimens scaled to the calibration's section L and diameter D.
// This is the "forward model" that floe's own calibration inverts.
#pragma once

#include "particles/calibration_formulas.h"
#include "simulation/parameters.h"
#include "simulation/virtual_lab.h"

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace floe::calibration
{
  using Overrides = std::vector<std::pair<std::string, std::string>>;

  /// How the lab specimens are made and loaded. The shapes are the paper's
  /// lab specimens scaled to the section L: uniaxial L x L x 2.5 L (paper:
  /// 0.2 x 0.2 x 0.5 m); bending length 28/3 L, section L x L, span 20/3 L
  /// (paper: 1.4 m, 0.15 x 0.15 m, 1.0 m), support and indenter radius D.
  /// The bending specimen's section. lab: the paper's L x L section, the
  /// sphere centres filling the box and the stress on that box. sheet: the
  /// section of the level-ice sheet the calibration is for, L = h: its own
  /// HCP layers (particles::sheet_layers), 19 rows wide, and the stress on
  /// the ice's section (19 row spacings by h). At the field cases' L/D = 2.6
  /// the lab beam is a layer thicker and 4 rows wide, and a sheet calibrated
  /// on it carries 16-22% less than its target in bending
  /// (docs/calibration.md, "What the calibrated sheet carries").
  enum class BendingSection
  {
    lab,
    sheet
  };

  struct LabSpecimens
  {
    std::string uniaxial_case; ///< template case (every other parameter)
    std::string bending_case;
    /// Plate speed (m/s): docs/calibration.md shows 50 mm/s gives the
    /// 10 mm/s result within 1% for the uniaxial test.
    double uniaxial_speed = 0.05;
    /// Indenter speed (m/s): bending needs the paper's 10 mm/s (docs/lab.md).
    double bending_speed = 0.01;
    BendingSection bending_section = BendingSection::lab;
    unsigned int threads = 0;               ///< 0: OpenMP default
    std::string  work_directory = "output/calibration";
  };

  /// The templates shipped with floe: cases/lab-uniaxial and cases/lab-bending
  /// under the current directory, else under the source tree floe was built from.
  LabSpecimens default_specimens();

  /// What the two lab tests measured for one parameter set.
  struct LabMeasurement
  {
    double compressive_modulus  = 0.0; ///< E_c (Pa), eq 11
    double poissons_ratio       = 0.0;
    double compressive_strength = 0.0; ///< sigma_c (Pa)
    double flexural_modulus     = 0.0; ///< E_b (Pa), eq 19
    double flexural_strength    = 0.0; ///< sigma_b (Pa)
    double uniaxial_wall_time = 0.0, bending_wall_time = 0.0; ///< s
    std::size_t uniaxial_particles = 0, bending_particles = 0;
    std::size_t uniaxial_steps = 0, bending_steps = 0;
  };

  /// The case overrides that put m, L, D, mu and rho_SPH into a lab test.
  Overrides lab_overrides(const particles::MicroParameters &m,
                          const particles::CalibrationInputs &in,
                          simulation::LabTest test, const LabSpecimens &s,
                          const std::string &output_directory);

  /// Run one lab test; returns its analysis and fills wall time, particles, steps.
  simulation::LabResult run_lab_test(const particles::MicroParameters &m,
                                     const particles::CalibrationInputs &in,
                                     simulation::LabTest test, const LabSpecimens &s,
                                     const std::string &output_directory, double &wall_time,
                                     std::size_t &particles, std::size_t &steps);

  /// Run both tests (uniaxial first; bending only if want_bending).
  LabMeasurement measure(const particles::MicroParameters &m,
                         const particles::CalibrationInputs &in, const LabSpecimens &s,
                         const std::string &tag, bool want_bending = true);
} // namespace floe::calibration
