// The virtual direct-tension test (Scene/Test = uniaxial tension,
// simulation/virtual_lab.h): a coarse copy of cases/lab-tension (the paper's
// lab specimen and parameters turned to be pulled along its HCP rows; D =
// 40 mm, 546 particles, about 1 s a run) checked against what a linear
// elastic-brittle bonded lattice must do, whatever its geometry:
//  - the bonds are linear up to their strength (eqs 15-16) and, pulled
//    apart, the spheres do not touch, so the load at every strain scales
//    with the bond modulus b_c, and the strain at failure with b_n / b_c:
//    twice b_n doubles sigma_t at the same E_t; twice b_c doubles E_t at the
//    same sigma_t;
//  - the bonds have no rate in them, so a quasi-static test does not depend
//    on the loading speed: a quarter and four times the 10 mm/s give the
//    same E_t and sigma_t (the 1-D dynamic stress rho c v is 0.7% of
//    sigma_t at 10 mm/s, 3% at 40 mm/s, and the specimen starts in the
//    homogeneous stretching the grips drive, so no impulse adds to it);
//  - the grips' work goes into the specimen's energy (kinetic + bond +
//    released + dissipated): exactly before fracture, to first order in the
//    time step through it (below).
// Tolerance 1% on the scalings: the measured deviations are below 0.3%
// (docs/lab.md, "Direct tension"); a load that took an impulse, an inertia
// term or a contact force would break them.
#include "lab_support.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace
{
  using namespace floe::simulation;
  using namespace floe::test;

  const std::string tension_case = source_dir + "/cases/lab-tension/case.prm";

  LabRun pull(Overrides o, const std::string &tag)
  {
    o.push_back({"Specimen/Particle diameter", "0.04"});
    LabRun r = run_lab(tension_case, o, "tension-" + tag);
    EXPECT_EQ(r.result.test, LabTest::uniaxial_tension);
    // A linear branch, fitted here from curve.csv, that the reported
    // modulus is the slope of, and a peak with fracture after it.
    const Fit fit = fit_rising_branch(r.curve.strain, r.curve.stress, 0.1, 0.5);
    EXPECT_GE(fit.n, 5u);
    EXPECT_GT(fit.r2, 0.999);
    EXPECT_NEAR(r.result.tensile_modulus / fit.slope, 1.0, 0.01);
    expect_peak_with_fracture(r);
    std::printf("  tension [%s]: E_t = %.1f MPa, sigma_t = %.4f MPa at strain %.6f, nu = %.3f\n",
                tag.c_str(), r.result.tensile_modulus / 1e6, r.result.tensile_strength / 1e6,
                r.result.strain_at_peak, r.result.poissons_ratio);
    return r;
  }

  TEST(LabTension, StrengthAndModulusScaleWithTheBonds)
  {
    const LabRun base = pull({}, "base");
    // The case's b_n = b_s = 0.94 MPa, b_c = 755 MPa.
    const LabRun strong =
      pull({{"Bonds/Normal strength", "1.88e6"}, {"Bonds/Shear strength", "1.88e6"}}, "2bn");
    const LabRun stiff = pull({{"Bonds/Bond modulus", "1510e6"}}, "2bc");
    const auto &b = base.result;
    EXPECT_NEAR(strong.result.tensile_strength / b.tensile_strength, 2.0, 0.02);
    EXPECT_NEAR(strong.result.tensile_modulus / b.tensile_modulus, 1.0, 0.01);
    EXPECT_NEAR(stiff.result.tensile_modulus / b.tensile_modulus, 2.0, 0.02);
    EXPECT_NEAR(stiff.result.tensile_strength / b.tensile_strength, 1.0, 0.01);
    EXPECT_NEAR(stiff.result.strain_at_peak / b.strain_at_peak, 0.5, 0.005);
    // Pulled, the lattice narrows: 0 < nu < 0.5.
    EXPECT_GT(b.poissons_ratio, 0.0);
    EXPECT_LT(b.poissons_ratio, 0.5);
  }

  TEST(LabTension, RandomPackingScalesWithTheBondsAsItsCalibrationAssumes)
  {
    // tools/calibrate_random_sheet.py rescales b_c to E and b_n, b_s to the
    // strength, assuming both scale linearly as in HCP. A random packing's
    // bonded pairs sit at gaps up to 0.1 D, and pulled apart they do not
    // touch, so the same scaling must hold. (0.5: a 5 D wide box holds less
    // than the sheet's 0.55.)
    const Overrides random = {{"Specimen/Lattice", "random"}, {"Specimen/Packing fraction", "0.5"}};
    const auto      with   = [&](Overrides o) {
      o.insert(o.end(), random.begin(), random.end());
      return o;
    };
    const LabRun base   = pull(with({}), "random-base");
    const LabRun strong = pull(
      with({{"Bonds/Normal strength", "1.88e6"}, {"Bonds/Shear strength", "1.88e6"}}), "random-2bn");
    const LabRun stiff = pull(with({{"Bonds/Bond modulus", "1510e6"}}), "random-2bc");
    const auto  &b     = base.result;
    // Fewer bonds than HCP's: a softer specimen.
    EXPECT_LT(b.tensile_modulus, pull({}, "hcp").result.tensile_modulus);
    EXPECT_NEAR(strong.result.tensile_strength / b.tensile_strength, 2.0, 0.02);
    EXPECT_NEAR(strong.result.tensile_modulus / b.tensile_modulus, 1.0, 0.01);
    EXPECT_NEAR(stiff.result.tensile_modulus / b.tensile_modulus, 2.0, 0.02);
    EXPECT_NEAR(stiff.result.tensile_strength / b.tensile_strength, 1.0, 0.01);
  }

  TEST(LabTension, QuasiStaticStrengthDoesNotDependOnTheSpeed)
  {
    const LabRun base = pull({}, "speed-base");
    for (const char *speed : {"0.0025", "0.04"})
      {
        const LabRun r = pull({{"Loading/Speed", speed}}, std::string("speed-") + speed);
        EXPECT_NEAR(r.result.tensile_strength / base.result.tensile_strength, 1.0, 0.01) << speed;
        EXPECT_NEAR(r.result.tensile_modulus / base.result.tensile_modulus, 1.0, 0.01) << speed;
      }
  }

  /// Energy imbalance over grip work after `travel` (m) of the moving grip
  /// at `safety` x the critical step, from the start's energy (the
  /// homogeneous stretching's kinetic energy).
  double imbalance_after(double travel, double safety, const std::string &tag)
  {
    TempDir dir("tension-energy-" + tag);
    const CaseParameters c = quiet_case(tension_case,
                                        {{"Specimen/Particle diameter", "0.04"},
                                         {"Loading/Stop fraction", "0"},
                                         {"Loading/Maximum displacement", std::to_string(travel)},
                                         {"Time/Safety factor", std::to_string(safety)}},
                                        dir);
    std::ostringstream info;
    Simulation sim(c, info);
    sim.setup();
    const double initial = sim.energy().total();
    EXPECT_GT(initial, 0.0);
    sim.run();
    const auto e = sim.energy();
    EXPECT_GT(e.wall_work, 0.0);
    const double imbalance = e.imbalance(initial) / e.wall_work;
    std::printf("  tension energy [%s]: grip work %.3f J, released %.3f J by %zu breaks, "
                "imbalance %.5f of the work\n",
                tag.c_str(), e.wall_work, e.released_by_breaks,
                sim.bonds().n_bonds() - sim.bonds().n_intact(), imbalance);
    return imbalance;
  }

  // The grips' work is booked like a wall's (VelocityBand::constrain, eq 8).
  // Before the peak (0.3 mm of the 0.43 mm to it) nothing breaks, and what
  // the grips did is in the bonds and the motion to within the leapfrog's
  // own error: 0.03% measured, bound 0.1%. Through fracture the specimen
  // releases half the work in a few steps (330 bonds): the bonds breaking at
  // a step instead of an instant leave a first-order error (4.7% at 0.8 x
  // critical, 2.7% at 0.4, 1.3% at 0.2 measured), so the bound there is its
  // order: halving the step must cut it by 0.4..0.7 (2 would be first order
  // exactly), which a grip that leaked work would not do.
  TEST(LabTension, GripWorkGoesIntoTheSpecimen)
  {
    const double before_peak = imbalance_after(0.0003, 0.8, "elastic");
    EXPECT_LT(std::abs(before_peak), 1e-3);
    const double coarse = imbalance_after(0.0006, 0.8, "broken-0.8");
    const double fine   = imbalance_after(0.0006, 0.4, "broken-0.4");
    EXPECT_GT(std::abs(coarse), 0.0);
    EXPECT_GT(fine / coarse, 0.4);
    EXPECT_LT(fine / coarse, 0.7);
  }
} // namespace
