// Stability suite: the bonded ice block of cases/block-on-cantilever
// (110 particles, D = 20 mm) dropped 5 mm onto the steel cantilever near
// its tip, two-way coupled, for 0.1 s: it strikes, bounces and strikes
// again (issue "Hard cases stay numerically stable": "a block dropped onto
// a plate"). Nothing drives the scene, so the work put in is zero and the
// energy to measure against is what the fall released, the largest drop of
// the block's gravity potential over the run (about 20 mJ). Bounds, at
// every recorded row (every 0.1 ms):
//  - the energy held (particles' kinetic, bond, contact and surface-contact
//    springs, gravity, the structure's kinetic + strain) never exceeds its
//    initial value by more than 2% of that release;
//  - held + lost (the contacts' dashpots and friction, released bonds, the
//    structure's Rayleigh damping) stays within 2% of the initial energy;
//  - every position and velocity is finite.
// Four runs: one particle step per structure step (k = 1) and the case's
// k = 10, undamped, and k = 10 with the case's 2% Rayleigh damping; and the
// steel-stiff contact against soft ice (below), where the surface contact
// sets the critical step. Before
// the two fixes of docs/reliability.md ("The block on the plate") the
// balance was +4.4% (k = 1) and +7.5% (k = 10).
#include "analysis/series_file.h"
#include "lab_support.h"
#include "simulation/parameters.h"
#include "simulation/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
  struct DropCase
  {
    const char *name, *substeps, *damping_ratio;
    const char *bond_modulus = "755e6"; ///< the case's ice
    const char *lowest_centre = "0.065"; ///< 5 mm above the beam
    const char *end_time = "0.1";
  };

  class BlockDrop : public ::testing::TestWithParam<DropCase>
  {};

  TEST_P(BlockDrop, EnergyBalanceClosesWithinTwoPercent)
  {
    const DropCase k = GetParam();
    const floe::test::TempDir dir(std::string("block-drop-") + k.name);
    auto c = floe::test::quiet_case(
      FLOE_SOURCE_DIR "/cases/block-on-cantilever/case.prm",
      {{"Coupling/Substeps", k.substeps},
       {"Structure/Damping/Damping ratio", k.damping_ratio},
       {"Bonds/Bond modulus", k.bond_modulus},
       {"Specimen/Position", std::string("1.86, 0.02, ") + k.lowest_centre},
       {"Time/End time", k.end_time}},
      dir);
    c.structure.mesh_directory = dir.path();
    std::ostringstream info;
    floe::simulation::Simulation sim(c, info);
    sim.setup();
    if (std::string(k.name) == "soft_ice")
      // The point of the case: the steel contact (f_s k_n) is the stiffest
      // spring of the scene and sets the step, not the bonds.
      EXPECT_EQ(sim.report().critical.limited_by, "walls");
    sim.run();

    const floe::analysis::SeriesFile s(dir.path() + "/series.h5");
    const auto &g = s.column("gravity_energy");
    double released = 0.0;
    for (double x : g)
      released = std::max(released, g.front() - x);
    ASSERT_GT(released, 0.0) << "the block did not fall";
    double held0 = 0.0, worst_gain = -1e300, worst_closure = 0.0;
    for (std::size_t r = 0; r < g.size(); ++r)
      {
        double held = 0.0;
        for (const char *q : {"kinetic_energy", "bond_energy", "contact_energy",
                              "wall_contact_energy", "gravity_energy", "structure_energy"})
          held += s.column(q)[r];
        if (r == 0)
          held0 = held;
        worst_gain = std::max(worst_gain, (held - held0) / released);
        const double closure = s.column("energy_imbalance")[r] / released;
        if (std::abs(closure) > std::abs(worst_closure))
          worst_closure = closure;
      }
    const double structure_peak = *std::max_element(s.column("structure_energy").begin(),
                                                    s.column("structure_energy").end());
    if (std::getenv("FLOE_TEST_VERBOSE"))
      std::printf("  [floe] block drop %s: released %.4g J, held - initial at "
                  "most %+.4f of it, worst closure %+.4f, structure took up to %.3g J\n",
                  k.name, released, worst_gain, worst_closure,
                  structure_peak);
    EXPECT_LT(worst_gain, 0.02) << "the block and beam gained energy nobody put in";
    EXPECT_LT(std::abs(worst_closure), 0.02);
    // The beam must have been struck hard enough for the coupling to count:
    // at least 5% of the fall's energy went into it.
    EXPECT_GT(structure_peak, 0.05 * released);
    const auto &p = sim.particles();
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      {
        ASSERT_TRUE(p.position[i].allFinite()) << "particle " << i;
        ASSERT_TRUE(p.velocity[i].allFinite()) << "particle " << i;
      }
  }

  // soft_ice: steel-stiff contact against soft ice (the issue's "E = 210 GPa
  // structure, f_s = 152.38 against soft ice"): bonds ten times softer than
  // the case's (Bond modulus 75.5 MPa), dropped 55 mm (1.0 m/s at impact).
  INSTANTIATE_TEST_SUITE_P(Stability, BlockDrop,
                           ::testing::Values(DropCase{"k1_undamped", "1", "0"},
                                             DropCase{"k10_undamped", "10", "0"},
                                             DropCase{"k10_damped", "10", "0.02"},
                                             DropCase{"soft_ice", "10", "0.02", "75.5e6", "0.115",
                                                      "0.13"}),
                           [](const ::testing::TestParamInfo<DropCase> &i) {
                             return std::string(i.param.name);
                           });
} // namespace
