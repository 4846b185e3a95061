// The virtual lab end to end (paper §3.2 uniaxial compression, §3.3
// three-point bending): a coarse specimen is built from the case file,
// loaded through its walls, and its load-displacement curve (curve.csv, as a
// user reads it) must show a linear elastic part and a peak with broken
// bonds after it. The uniaxial modulus is compared with the paper.
#include "lab_support.h"

#include <cstdio>

namespace
{
  using namespace floe::simulation;
  using namespace floe::test;

  // Coarse uniaxial compression: D = 40 mm (528 particles, 5 x 5 x 14),
  // plate at 0.05 m/s. The axial period of the specimen (2 l / c, c =
  // sqrt(E/rho) ~ 1300 m/s) is ~0.8 ms against ~30 ms to the peak, so the
  // test is quasi-static even at 5x the paper's speed.
  TEST(LabIntegration, CoarseUniaxialCompression)
  {
    const LabRun r = run_lab(source_dir + "/cases/lab-uniaxial/case.prm",
                             {{"Specimen/Particle diameter", "0.04"}, {"Loading/Speed", "0.05"}},
                             "uniaxial");
    EXPECT_EQ(r.result.test, LabTest::uniaxial_compression);

    // Linear elastic part: 10%..50% of the peak, fitted here from curve.csv.
    const Fit fit = fit_rising_branch(r.curve.strain, r.curve.stress, 0.1, 0.5);
    ASSERT_GE(fit.n, 5u);
    EXPECT_GT(fit.r2, 0.99);
    EXPECT_GT(r.result.fit_r2, 0.99);
    // The reported modulus is the slope of that branch (eq 11).
    EXPECT_NEAR(r.result.compressive_modulus / fit.slope, 1.0, 0.02);

    // E_c against the paper (Table 2: 1200 MPa at D = 20 mm with these
    // micro-parameters; eq 28 with z = 0.3 gives the same: b_c / 0.6296).
    // The paper's own size correction (eq 31, s = (lambda/(lambda-1))^2 with
    // lambda = 0.2 m / D) predicts 1200 x (1.2346 / 1.5625) = 948 MPa at D = 40
    // mm: a coarse specimen has more surface spheres with missing bonds.
    // floe's contact and bond implementation is not LS-DYNA's either. A
    // factor 1.5 around 1200 MPa (800..1800 MPa) holds both the size effect
    // and an implementation difference of tens of percent, and still fails
    // for a wrong bond stiffness (p_n off by 2x) or a wrong area or length.
    const double E_c = r.result.compressive_modulus;
    EXPECT_GT(E_c, 1200e6 / 1.5);
    EXPECT_LT(E_c, 1200e6 * 1.5);

    // Lateral expansion under compression, below the isotropic bound 0.5.
    EXPECT_GT(r.result.poissons_ratio, 0.0);
    EXPECT_LT(r.result.poissons_ratio, 0.5);
    expect_peak_with_fracture(r);
    std::printf("  uniaxial D = 40 mm: E_c = %.0f MPa (own fit %.0f, r2 %.5f), nu = %.3f, "
                "sigma_c = %.2f MPa, %zu of %zu bonds broken\n",
                E_c / 1e6, fit.slope / 1e6, fit.r2, r.result.poissons_ratio,
                r.result.compressive_strength / 1e6, r.n_bonds - r.n_intact, r.n_bonds);
  }

  // Coarse three-point bending: D = 40 mm, a 0.72 x 0.15 x 0.15 m beam on
  // a 0.48 m span (12 D; supports and indenter sit over lattice columns) at
  // the paper's 10 mm/s. The bonds carry no damping, so the beam rings at
  // its first bending mode; on this short span that mode has a period of ~3
  // ms against ~90 ms to the peak (quasi-static). The paper's 1.0 m span
  // takes ~8x more particle-steps: see the slow suite.
  TEST(LabIntegration, CoarseThreePointBending)
  {
    const LabRun r = run_lab(source_dir + "/cases/lab-bending/case.prm",
                             {{"Specimen/Particle diameter", "0.04"},
                              {"Specimen/Size", "0.72, 0.15, 0.15"},
                              {"Loading/Span", "0.48"},
                              {"Loading/Speed", "0.01"}},
                             "bending");
    EXPECT_EQ(r.result.test, LabTest::three_point_bending);
    const Fit fit = fit_rising_branch(r.curve.displacement, r.curve.load, 0.1, 0.5);
    ASSERT_GE(fit.n, 5u);
    EXPECT_GT(fit.r2, 0.99);
    EXPECT_GT(r.result.fit_r2, 0.99);
    // eq 19 for a b x h section: E_b = L^3 dF/dw / (4 b h^3).
    const double L = 0.48, b = 0.15, h = 0.15;
    EXPECT_NEAR(r.result.flexural_modulus / (std::pow(L, 3) * fit.slope / (4 * b * h * h * h)),
                1.0, 0.02);
    EXPECT_GT(r.result.flexural_modulus, 0.0);
    expect_peak_with_fracture(r);
    std::printf("  bending D = 40 mm, span 0.48 m: E_b = %.0f MPa (r2 %.5f), sigma_b = %.2f MPa, "
                "%zu of %zu bonds broken\n",
                r.result.flexural_modulus / 1e6, fit.r2, r.result.flexural_strength / 1e6,
                r.n_bonds - r.n_intact, r.n_bonds);
  }
} // namespace
