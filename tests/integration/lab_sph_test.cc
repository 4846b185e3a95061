// The SPH parts of the DS particles barely change the ice's lab properties
// (paper §3.2-3.3 and conclusion 1: "Incorporating SPH particles with fluid
// properties into the DEM model has little effect on the main mechanical
// parameters of sea ice"). floe's calibration measures its lab specimens
// with the SPH parts' mass but without their forces, and the field cases'
// SPH variants (and the paper's full model) rely on that. So: the JZ20-2
// calibration's own specimens (L = h = 0.32 m, D = 121.6 mm) measured with
// and without the SPH forces must give the same E_c, sigma_c and sigma_b.
#include "lab_support.h"

#include "calibration/lab_measurement.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
  using namespace floe::simulation;
  using namespace floe::test;

  // floe's calibration of the JZ20-2 ice (cases/jz20-2-cone, subsection Ice:
  // E_c 1000 MPa, sigma_c 1.46 MPa, sigma_b 0.6 MPa at L = 0.32 m, D =
  // 121.6 mm; docs/calibration.md). These are the test's inputs, the set
  // the field case runs with.
  floe::particles::MicroParameters jz20_2_calibration()
  {
    floe::particles::MicroParameters m;
    m.youngs_modulus      = 1.0e9;
    m.bond_modulus        = 623.01e6;
    m.stiffness_ratio     = 0.64;
    m.normal_strength     = 0.12011e6;
    m.shear_strength      = 0.33347e6;
    m.moment_contribution = 0.0;
    return m;
  }

  /// One of the calibration's lab tests on the JZ20-2 set, with nodes of
  /// DEM density rho_dem plus the SPH part's 100 kg/m^3, with or without
  /// the SPH parts' forces.
  LabRun run_calibration_lab(LabTest test, bool sph_forces, double rho_dem)
  {
    floe::particles::CalibrationInputs in;
    in.section     = 0.32;
    in.diameter    = 0.1216;
    in.friction    = 0.014;
    in.sph_density = 100; // Table 4: rho_SPH, its mass on every node in both runs
    const auto s = floe::calibration::default_specimens();
    const bool uniaxial = test == LabTest::uniaxial_compression;
    auto o = floe::calibration::lab_overrides(jz20_2_calibration(), in, test, s, "unused");
    o.push_back({"Particles/DEM density", std::to_string(rho_dem)});
    o.push_back({"Scene/Effects", sph_forces ? "bonds, contact, walls, sph" : "bonds, contact, walls"});
    // The overrides apply in order, so quiet_case's (lab_support.h) own
    // Output/Directory, appended after these, replaces "unused".
    LabRun r = run_lab(uniaxial ? s.uniaxial_case : s.bending_case, o,
                       std::string(uniaxial ? "sph-uniaxial" : "sph-bending") +
                         (sph_forces ? "-on" : "-off"));
    // The SPH part is on every DS particle in the 'on' runs, on none in the others.
    EXPECT_EQ(r.n_sph_parts, sph_forces ? r.n_particles : 0u);
    // Each run fractures (a pair that never broke would agree trivially).
    expect_peak_with_fracture(r);
    return r;
  }

  // The paper quantifies "little": for the same sigma_c the DS model needs a
  // bond strength 2% below the pure DEM's (0.94 against 0.96 MPa, §3.2), for
  // the same sigma_b 5% below (0.57 against 0.60 MPa, §3.3). So each property
  // within 5% with and without the SPH forces.
  //
  // The uniaxial test is steady: E_c +2.7..3.0% and sigma_c -0.5..-1.2% with
  // the SPH forces at every DEM density from 700 to 1000 kg/m^3. One bending
  // run is not: the undamped beam rings at 10 mm/s, and its peak moves by
  // +-6% with the nodes' mass alone (0.584..0.658 MPa without SPH over those
  // densities), which a quasi-static strength does not depend on. So the
  // bending compares the mean over five densities, which samples that
  // scatter; the uniaxial test runs at Table 4's 800 kg/m^3.
  TEST(LabSph, SphPartsBarelyChangeTheCalibratedIce)
  {
    const LabRun u_off = run_calibration_lab(LabTest::uniaxial_compression, false, 800);
    const LabRun u_on  = run_calibration_lab(LabTest::uniaxial_compression, true, 800);
    double sigma_b_off = 0, sigma_b_on = 0;
    const std::vector<double> densities = {700, 800, 850, 900, 1000};
    for (const double rho : densities)
      {
        sigma_b_off += run_calibration_lab(LabTest::three_point_bending, false, rho)
                         .result.flexural_strength / densities.size();
        sigma_b_on += run_calibration_lab(LabTest::three_point_bending, true, rho)
                        .result.flexural_strength / densities.size();
      }

    const double dE = u_on.result.compressive_modulus / u_off.result.compressive_modulus - 1;
    const double dc = u_on.result.compressive_strength / u_off.result.compressive_strength - 1;
    const double db = sigma_b_on / sigma_b_off - 1;
    EXPECT_LT(std::abs(dE), 0.05);
    EXPECT_LT(std::abs(dc), 0.05);
    EXPECT_LT(std::abs(db), 0.05);
    // The 'off' runs are the calibrated ice: E_c 1000, sigma_c 1.46 and
    // sigma_b 0.6 MPa within the calibration's 5% acceptance.
    EXPECT_NEAR(u_off.result.compressive_modulus / 1.0e9, 1.0, 0.05);
    EXPECT_NEAR(u_off.result.compressive_strength / 1.46e6, 1.0, 0.05);
    EXPECT_NEAR(sigma_b_off / 0.6e6, 1.0, 0.05);
    std::printf("  SPH forces on/off: E_c %.0f/%.0f MPa (%+.1f%%), sigma_c %.3f/%.3f MPa (%+.1f%%), "
                "sigma_b (mean of %zu) %.3f/%.3f MPa (%+.1f%%)\n",
                u_on.result.compressive_modulus / 1e6, u_off.result.compressive_modulus / 1e6, 100 * dE,
                u_on.result.compressive_strength / 1e6, u_off.result.compressive_strength / 1e6, 100 * dc,
                densities.size(), sigma_b_on / 1e6, sigma_b_off / 1e6, 100 * db);
  }
} // namespace
