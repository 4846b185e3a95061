// The calibration's bending specimen on the sheet's own section
// (calibration::BendingSection::sheet, Ice/Bending section = sheet): it must
// be the section the field sheet is built with, and its flexural strength
// must be the beam formula on that section, so that the sheet carries the
// calibrated sigma_b in bending (docs/calibration.md, "What the calibrated
// sheet carries").
//  - Geometry: the JZ20-2 sheet (h = 0.32 m, D = 121.6 mm) is 3 HCP layers
//    (Ice/Thickness, read from the field case itself); the specimen must
//    have the same 3 layers, with 19 rows in every layer (the box takes in
//    the B layer's offset of a third of a row, so no layer loses its last
//    row) and each row's spheres along the beam.
//  - Stress: sigma_b = 3 F L / (2 b h^2) with b = 19 row spacings (the width
//    those rows stand for in the sheet) and h = 0.32 m, the ice's thickness;
//    measure() must report that for the peak load F of the same run (the
//    lab is deterministic at one thread), and E_b scaled alike.
//  - The lab section is left as it was: an h x h box, the stress on it.
#include "lab_support.h"

#include "calibration/lab_measurement.h"
#include "particles/hcp_lattice.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace
{
  using namespace floe::simulation;
  using namespace floe::test;
  namespace fc = floe::calibration;

  // floe's JZ20-2 calibration on the sheet's section (cached by floe
  // calibrate --bending-section sheet); any bonded set would do for the
  // geometry and the conversion.
  floe::particles::MicroParameters sheet_set()
  {
    floe::particles::MicroParameters m;
    m.youngs_modulus      = 1.0e9;
    m.bond_modulus        = 610.5e6;
    m.stiffness_ratio     = 0.69;
    m.normal_strength     = 0.1443e6;
    m.shear_strength      = 0.3325e6;
    m.moment_contribution = 0.0;
    return m;
  }

  floe::particles::CalibrationInputs jz20_2_inputs()
  {
    floe::particles::CalibrationInputs in;
    in.section     = 0.32;
    in.diameter    = 0.1216;
    in.sph_density = 100;
    return in;
  }

  TEST(SheetSection, BendingSpecimenIsTheSheetsSection)
  {
    fc::LabSpecimens s = fc::default_specimens();
    s.bending_section  = fc::BendingSection::sheet;
    s.threads          = 1;
    const auto in      = jz20_2_inputs();
    const double D = in.diameter, h = in.section, row = D * std::sqrt(3.0) / 2.0;

    // The field case's own sheet.
    const CaseParameters field = read_case(source_dir + "/cases/jz20-2-cone/case.prm");
    ASSERT_EQ(field.sheet_layers, 3u);

    TempDir dir("sheet-section");
    const CaseParameters c = quiet_case(
      s.bending_case,
      fc::lab_overrides(sheet_set(), in, LabTest::three_point_bending, s, "unused"), dir);
    std::ostringstream info;
    Simulation sim(c, info);
    sim.setup();
    const auto &p = sim.particles();
    std::set<long> layers;
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      layers.insert(std::lround(p.position[i].z() / (D * std::sqrt(2.0 / 3.0))));
    EXPECT_EQ(layers.size(), field.sheet_layers);
    for (long k : layers)
      {
        std::set<long> rows;
        for (std::size_t i = 0; i < p.n_particles(); ++i)
          if (std::lround(p.position[i].z() / (D * std::sqrt(2.0 / 3.0))) == k)
            rows.insert(std::lround((p.position[i].y() - (k % 2 ? row / 3.0 : 0.0)) / row));
        EXPECT_EQ(rows.size(), 19u) << "layer " << k;
      }
    const LabResult r = sim.run();
    ASSERT_GT(r.peak_load, 0.0);
    ASSERT_LT(sim.bonds().n_intact(), sim.bonds().n_bonds()) << "the beam did not break";

    const fc::LabMeasurement m = fc::measure(sheet_set(), in, s, "sheet-section-test");
    const double span = 20.0 / 3.0 * h, b = 19.0 * row;
    EXPECT_NEAR(m.flexural_strength, 3.0 * r.peak_load * span / (2.0 * b * h * h),
                1e-9 * m.flexural_strength);
    // eq 19 on the same section: E_b = L^3 (dF/dw) / (4 b h^3), the slope
    // from the run's own modulus on its box.
    const double slope = r.flexural_modulus * 4.0 * c.size[1] * std::pow(c.size[2], 3) /
                         std::pow(span, 3);
    EXPECT_NEAR(m.flexural_modulus, std::pow(span, 3) * slope / (4.0 * b * h * h * h),
                1e-9 * m.flexural_modulus);
    std::printf("  sheet section: %zu particles, F = %.2f kN, sigma_b = %.4f MPa on 19 rows x h, "
                "E_b = %.0f MPa\n",
                p.n_particles(), r.peak_load / 1e3, m.flexural_strength / 1e6,
                m.flexural_modulus / 1e6);
  }

  TEST(SheetSection, LabSectionIsThePapers)
  {
    const fc::LabSpecimens s = fc::default_specimens(); // BendingSection::lab
    const auto o = fc::lab_overrides(sheet_set(), jz20_2_inputs(), LabTest::three_point_bending, s,
                                     "unused");
    const auto size = std::find_if(o.begin(), o.end(),
                                   [](const auto &e) { return e.first == "Specimen/Size"; });
    ASSERT_NE(size, o.end());
    EXPECT_EQ(size->second, "2.986666667, 0.32, 0.32");
  }
} // namespace
