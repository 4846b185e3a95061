// floe calibrate --method paper: the paper's formulas (eqs 27-32 as read in
// DESIGN.md) must reproduce the paper's own parameter tables.
#include "particles/calibration_formulas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace floe::particles;

namespace
{
  void expect_rel(double got, double want, double tol, const char *what)
  {
    EXPECT_NEAR(got / want, 1.0, tol) << what << ": got " << got << ", paper " << want;
  }
} // namespace

// Table 4 (JZ20-2 cone): E_c = 1000 MPa, sigma_b = 0.6 MPa, z = 0.363,
// L = 320 mm, D = 121.6 mm -> b_c 1276 MPa, b_n 0.50, b_s 0.94,
// m_SPH 9.42e-5 t with rho_SPH = 1e-10 t/mm^3. Within 1% (the table rounds).
TEST(CalibrationFormulas, Table4)
{
  CalibrationInputs in;
  in.ice.compressive_modulus = 1000e6;
  in.ice.flexural_strength   = 0.6e6;
  in.stiffness_ratio         = 0.363;
  in.section                 = 0.320;
  in.diameter                = 0.1216;
  in.sph_density             = 100.0;
  const MicroParameters m = paper_calibration(in);
  expect_rel(m.bond_modulus, 1276e6, 0.01, "b_c");
  expect_rel(m.normal_strength, 0.50e6, 0.01, "b_n");
  expect_rel(m.shear_strength, 0.94e6, 0.01, "b_s");
  expect_rel(m.sph_mass, 9.42e-5 * 1e3, 0.01, "m_SPH");
  EXPECT_DOUBLE_EQ(m.youngs_modulus, 1000e6); // E = E_c
}

// Table 7 (JZ9-3 leg): E_c = 1000 MPa, sigma_b = 0.8 MPa, z = 0.34,
// L = 180 mm, D = 68.4 mm -> b_c 1294, b_n 0.684, b_s 1.19 MPa within 1%.
// Its m_SPH of 1.70e-5 t is 1.4% above rho_SPH pi D^3/6 = 1.676e-5 t (the
// formula Table 4 obeys to 0.1%); the table's value is checked to 1.5% and
// the discrepancy is the paper's rounding or a different D, not floe's.
TEST(CalibrationFormulas, Table7)
{
  CalibrationInputs in;
  in.ice.compressive_modulus  = 1000e6;
  in.ice.compressive_strength = 2.3e6;
  in.ice.flexural_strength    = 0.8e6;
  in.stiffness_ratio          = 0.34;
  in.section                  = 0.180;
  in.diameter                 = 0.0684;
  in.sph_density              = 100.0;
  const MicroParameters m = paper_calibration(in);
  expect_rel(m.bond_modulus, 1294e6, 0.01, "b_c");
  expect_rel(m.normal_strength, 0.684e6, 0.01, "b_n");
  expect_rel(m.shear_strength, 1.19e6, 0.01, "b_s");
  expect_rel(m.sph_mass, 1.70e-5 * 1e3, 0.015, "m_SPH");
  expect_rel(m.sph_mass, 100.0 * M_PI * std::pow(0.0684, 3) / 6.0, 1e-12, "m_SPH formula");
}

// Table 3: E_c = 1200 MPa, sigma_b = 1.4 MPa, uncorrected eqs 28-29; the
// b_c / b_n pairs within 2% for z in the formulas' range 0.2-0.6. (The
// table's z = 0.1 row lies outside that range; eq 29 misses its b_n by 4.9%,
// and floe refuses z = 0.1.)
TEST(CalibrationFormulas, Table3)
{
  const double z[]  = {0.2, 0.3, 0.4, 0.5, 0.6};
  const double bc[] = {807, 755, 712, 664, 644};
  const double bn[] = {0.682, 0.590, 0.541, 0.505, 0.495};
  for (int k = 0; k < 5; ++k)
    {
      CalibrationInputs in;
      in.ice.compressive_modulus = 1200e6;
      in.ice.flexural_strength   = 1.4e6;
      in.stiffness_ratio         = z[k];
      in.diameter                = 0.02;
      in.size_corrected          = false;
      const MicroParameters m = paper_calibration(in);
      expect_rel(m.bond_modulus, bc[k] * 1e6, 0.02, "b_c");
      expect_rel(m.normal_strength, bn[k] * 1e6, 0.02, "b_n");
      EXPECT_NEAR(m.shear_strength, (6 * z[k] - 0.3) * m.normal_strength, 1e-9);
    }
}

// eq 27: z = 0.31 e - 0.39 from e = sigma_c / sigma_b.
TEST(CalibrationFormulas, StiffnessRatioFromStrengthRatio)
{
  CalibrationInputs in;
  in.ice                = {1000e6, 2.3e6, 0.8e6};
  in.section            = 0.18;
  in.diameter           = 0.0684;
  const MicroParameters m = paper_calibration(in);
  EXPECT_NEAR(m.stiffness_ratio, 0.31 * 2.3 / 0.8 - 0.39, 1e-12);
}

namespace
{
  std::string error_of(const CalibrationInputs &in)
  {
    try
      {
        paper_calibration(in);
      }
    catch (const std::invalid_argument &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(CalibrationFormulas, RefusesInputsOutsideTheFormulas)
{
  CalibrationInputs base;
  base.ice      = {1000e6, 2.3e6, 0.8e6};
  base.section  = 0.18;
  base.diameter = 0.0684;
  ASSERT_EQ(error_of(base), "");

  CalibrationInputs low_z = base;
  low_z.stiffness_ratio = 0.1;
  EXPECT_NE(error_of(low_z).find("0.2 <= z <= 0.6"), std::string::npos) << error_of(low_z);

  CalibrationInputs high_e = base; // e = 5 -> z = 1.16
  high_e.ice.compressive_strength = 4.0e6;
  EXPECT_NE(error_of(high_e).find("0.2 <= z <= 0.6"), std::string::npos) << error_of(high_e);

  CalibrationInputs small_l = base;
  small_l.section = 0.05;
  EXPECT_NE(error_of(small_l).find("L/D"), std::string::npos) << error_of(small_l);

  CalibrationInputs negative = base;
  negative.ice.flexural_strength = -0.8e6;
  EXPECT_NE(error_of(negative).find("flexural strength"), std::string::npos) << error_of(negative);

  CalibrationInputs negative_c = base;
  negative_c.ice.compressive_strength = -1;
  EXPECT_NE(error_of(negative_c).find("compressive strength"), std::string::npos)
    << error_of(negative_c);
}
