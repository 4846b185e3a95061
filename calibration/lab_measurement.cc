#include "calibration/lab_measurement.h"

#include "particles/hcp_lattice.h"
#include "simulation/simulation.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <filesystem>
#include <sstream>

#ifndef FLOE_SOURCE_DIR
#  define FLOE_SOURCE_DIR "."
#endif

namespace floe::calibration
{
  namespace
  {
    std::string number(double v)
    {
      std::ostringstream s;
      s.precision(10);
      s << v;
      return s.str();
    }

    std::string find_case(const std::string &relative)
    {
      if (std::filesystem::exists(relative))
        return relative;
      return std::string(FLOE_SOURCE_DIR) + "/" + relative;
    }

    /// The bending specimen's section (BendingSection): the box that holds
    /// the sphere centres, and the section its stress is taken on.
    struct SheetBeam
    {
      double box_width = 0, box_height = 0, stress_width = 0, stress_height = 0;
      SheetBeam(double L, double D, BendingSection section)
      {
        if (section == BendingSection::lab)
          {
            box_width = box_height = stress_width = stress_height = L;
            return;
          }
        const particles::SheetLayers layers = particles::sheet_layers(L, D);
        if (layers.n < 2 || layers.misfit > 0.25 * D * std::sqrt(2.0 / 3.0))
          throw std::invalid_argument(
            "the sheet's bending section needs L = h close to a whole number (at least 2) of "
            "HCP layers of D (h = (n - 1) D sqrt(2/3) + D)");
        // 19 rows; the box takes in the B layers' offset (a third of a row)
        // so that every layer has 19 rows, each standing for one row spacing.
        const double row = D * std::sqrt(3.0) / 2.0;
        box_width     = (18.0 * row + row / 3.0) * (1 + 1e-6);
        box_height    = layers.centres;
        stress_width  = 19.0 * row;
        stress_height = L;
      }
    };

    /// Deliberately silent: the calibration prints one line per lab run.
    struct NullBuffer : std::streambuf
    {
      int overflow(int c) override { return c; }
    };
  } // namespace

  LabSpecimens default_specimens()
  {
    LabSpecimens s;
    s.uniaxial_case = find_case("cases/lab-uniaxial/case.prm");
    s.bending_case  = find_case("cases/lab-bending/case.prm");
    return s;
  }

  Overrides lab_overrides(const particles::MicroParameters &m,
                          const particles::CalibrationInputs &in, simulation::LabTest test,
                          const LabSpecimens &s, const std::string &output_directory)
  {
    const double L = in.section, D = in.diameter;
    Overrides o = {
      {"Specimen/Particle diameter", number(D)},
      {"Particles/Young's modulus", number(m.youngs_modulus)},
      {"Particles/SPH density", number(in.sph_density)},
      {"Bonds/Bond modulus", number(m.bond_modulus)},
      {"Bonds/Stiffness ratio", number(m.stiffness_ratio)},
      {"Bonds/Normal strength", number(m.normal_strength)},
      {"Bonds/Shear strength", number(m.shear_strength)},
      {"Bonds/Moment contribution", number(m.moment_contribution)},
      {"Walls/Friction", number(in.friction)},
      {"Output/Directory", output_directory},
      {"Output/Progress", "false"},
      {"Output/Snapshot interval", "0"},
    };
    if (test == simulation::LabTest::uniaxial_compression)
      {
        o.push_back({"Specimen/Size", number(L) + ", " + number(L) + ", " + number(2.5 * L)});
        o.push_back({"Loading/Speed", number(s.uniaxial_speed)});
        // 1.2% strain, as the paper's 6 mm on 0.5 m; the run stops after the peak.
        o.push_back({"Loading/Maximum displacement", number(0.03 * L)});
      }
    else
      {
        const double span = 20.0 / 3.0 * L;
        const SheetBeam beam(L, D, s.bending_section);
        o.push_back({"Specimen/Size", number(28.0 / 3.0 * L) + ", " + number(beam.box_width) +
                                        ", " + number(beam.box_height)});
        o.push_back({"Loading/Span", number(span)});
        o.push_back({"Loading/Roller radius", number(D)});
        o.push_back({"Loading/Indenter radius", number(D)});
        o.push_back({"Loading/Speed", number(s.bending_speed)});
        // The beam breaks at a deflection of 1.5-3 mm on a 1 m span (docs/lab.md);
        // a beam that crushes slowly under the rollers instead stops at 0.5%.
        o.push_back({"Loading/Maximum displacement", number(0.005 * span)});
      }
    return o;
  }

  simulation::LabResult run_lab_test(const particles::MicroParameters &m,
                                     const particles::CalibrationInputs &in,
                                     simulation::LabTest test, const LabSpecimens &s,
                                     const std::string &output_directory, double &wall_time,
                                     std::size_t &particles, std::size_t &steps)
  {
    const bool        uniaxial = test == simulation::LabTest::uniaxial_compression;
    const std::string file     = uniaxial ? s.uniaxial_case : s.bending_case;
    simulation::CaseParameters c =
      simulation::read_case(file, lab_overrides(m, in, test, s, output_directory));
    if (c.test != test)
      throw std::invalid_argument(file + " is not a " +
                                  std::string(uniaxial ? "uniaxial compression" : "three-point bending") +
                                  " case (Scene/Test)");
    c.threads = s.threads;
    NullBuffer   null_buffer;
    std::ostream quiet(&null_buffer);
    simulation::Simulation sim(c, quiet);
    sim.setup();
    const auto t0 = std::chrono::steady_clock::now();
    const simulation::LabResult r = sim.run();
    wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    particles = sim.report().n_particles;
    steps     = sim.step_number();
    return r;
  }

  LabMeasurement measure(const particles::MicroParameters &m,
                         const particles::CalibrationInputs &in, const LabSpecimens &s,
                         const std::string &tag, bool want_bending)
  {
    LabMeasurement out;
    const std::string dir = s.work_directory + "/" + tag;
    const simulation::LabResult u =
      run_lab_test(m, in, simulation::LabTest::uniaxial_compression, s, dir + "/uniaxial",
                   out.uniaxial_wall_time, out.uniaxial_particles, out.uniaxial_steps);
    out.compressive_modulus  = u.compressive_modulus;
    out.poissons_ratio       = u.poissons_ratio;
    out.compressive_strength = u.compressive_strength;
    if (want_bending)
      {
        const simulation::LabResult b =
          run_lab_test(m, in, simulation::LabTest::three_point_bending, s, dir + "/bending",
                       out.bending_wall_time, out.bending_particles, out.bending_steps);
        // eq 19 and sigma_b = 3 F L / (2 b h^2) on the section the stress is
        // taken on: the lab's box, or the sheet's own (SheetBeam).
        const SheetBeam beam(in.section, in.diameter, s.bending_section);
        const double    w = beam.stress_width, h = beam.stress_height;
        out.flexural_modulus =
          b.flexural_modulus * beam.box_width * std::pow(beam.box_height, 3) / (w * h * h * h);
        out.flexural_strength =
          b.flexural_strength * beam.box_width * beam.box_height * beam.box_height / (w * h * h);
      }
    return out;
  }
} // namespace floe::calibration
