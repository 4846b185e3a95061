// The virtual lab at the paper's resolution (label 'slow': minutes on one
// core, not part of CI's `ctest -LE slow`).
#include "lab_support.h"

#include <cstdio>

namespace
{
  using namespace floe::simulation;
  using namespace floe::test;

  // The README's main job, unchanged: the paper's 0.2 x 0.2 x 0.5 m specimen
  // of 3,906 particles at D = 20 mm, plate at 10 mm/s (paper §3.2, Tables 1
  // and 2: E_c = 1200 MPa, sigma_c = 4 MPa with these micro-parameters).
  // At the paper's own resolution no size correction applies; what remains
  // is LS-DYNA's implementation against floe's (damping, contact details):
  // E_c, a stiffness, to 20%; sigma_c, set by the first bond failures and
  // their cascade, to 30%.
  TEST(LabSlow, PaperUniaxialCompression)
  {
    const LabRun r = run_lab(source_dir + "/cases/lab-uniaxial/case.prm", {}, "uniaxial-full");
    EXPECT_EQ(r.n_particles, 3906u);
    const Fit fit = fit_rising_branch(r.curve.strain, r.curve.stress, 0.1, 0.5);
    EXPECT_GT(fit.r2, 0.99);
    EXPECT_NEAR(r.result.compressive_modulus / 1200e6, 1.0, 0.2);
    EXPECT_NEAR(r.result.compressive_strength / 4e6, 1.0, 0.3);
    EXPECT_GT(r.result.poissons_ratio, 0.0);
    EXPECT_LT(r.result.poissons_ratio, 0.5);
    expect_peak_with_fracture(r);
    std::printf("  uniaxial D = 20 mm: E_c = %.0f MPa, sigma_c = %.2f MPa, nu = %.3f, r2 %.5f\n",
                r.result.compressive_modulus / 1e6, r.result.compressive_strength / 1e6,
                r.result.poissons_ratio, fit.r2);
  }

  // Three-point bending on the paper's beam and span (1.4 m, 1.0 m, 10 mm/s)
  // at D = 40 mm. The first bending mode rings with a ~12 ms period against
  // ~0.3 s to the peak; the elastic branch must still be linear.
  TEST(LabSlow, PaperGeometryBendingCoarse)
  {
    const LabRun r = run_lab(source_dir + "/cases/lab-bending/case.prm",
                             {{"Specimen/Particle diameter", "0.04"}}, "bending-paper");
    const Fit fit = fit_rising_branch(r.curve.displacement, r.curve.load, 0.1, 0.5);
    EXPECT_GT(fit.r2, 0.99);
    EXPECT_GT(r.result.fit_r2, 0.99);
    expect_peak_with_fracture(r);
    std::printf("  bending D = 40 mm, span 1.0 m: E_b = %.0f MPa, sigma_b = %.2f MPa, r2 %.5f\n",
                r.result.flexural_modulus / 1e6, r.result.flexural_strength / 1e6, fit.r2);
  }
} // namespace
