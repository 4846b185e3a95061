// The density diffusion of delta-SPH (SphParameters::density_diffusion,
// Molteni & Colagrossi 2009, with the hydrostatic correction of Fourtakas
// et al. 2019):
//   D_i = 2 delta h c sum_j (rho_j - rho_i - rho^H_ji) (-W'(r)/r) V_j.
// Three properties, each of which fails if the term is written otherwise:
//  - water at rest with the hydrostatic density of the linear EOS is left
//    exactly alone (rho^H_ji cancels rho_j - rho_i pair by pair), while the
//    uncorrected term pulls the free surface's density;
//  - the term moves density between particles and creates none:
//    sum_i V_i D_i = 0 (each pair's contributions are opposite);
//  - its change of the internal energy is booked (Sph::diffusion_work), so
//    kinetic + internal + dissipated stays constant while it smooths a
//    rough density field.
#include "water_support.h"

#include <gtest/gtest.h>

#include <random>

using namespace floe;
using particles::Vec3;

namespace
{
  /// A 9 x 9 x 9 block of water, dx = 0.01 m, h = 1.3 dx, linear (Gruneisen)
  /// EOS with c = 20 m/s, at rest; gravity g along -z (0: none).
  void water_block(test::WaterScene &s, double delta, double g, bool hydrostatic_correction)
  {
    const double dx = 0.01;
    particles::SphParameters par;
    par.smoothing_length  = 1.3 * dx;
    par.eos.sound_speed   = 20.0;
    par.eos.cutoff        = 1e5; // never reached here
    par.particle_spacing  = dx;
    par.density_diffusion = delta;
    par.gravity           = hydrostatic_correction ? Vec3(0, 0, -g) : Vec3::Zero();
    s.sph.set_parameters(par);
    particles::WaterBlock w;
    w.lower   = Vec3::Zero();
    w.upper   = Vec3(0.09, 0.09, 0.09);
    w.spacing = dx;
    w.surface = 0.09;
    w.gravity = g;
    particles::add_water_block(s.p, s.sph, w);
    s.use_sph = true;
    s.gravity = Vec3(0, 0, -g);
    s.dt      = 0.2 * s.sph.cfl_time_step(0.0);
  }

  /// Largest |drho/dt| of one density update of the water at rest (v = 0,
  /// so the continuity term is zero and what changes is the diffusion).
  double largest_rate_at_rest(test::WaterScene &s)
  {
    const std::vector<double> before = s.sph.densities();
    s.sph.compute_density(s.p, s.dt, 0.0);
    double largest = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i)
      largest = std::max(largest, std::abs(s.sph.density(i) - before[i]) / s.dt);
    return largest;
  }
} // namespace

TEST(SphDensityDiffusion, HydrostaticWaterIsLeftAlone)
{
  // The hydrostatic density step between two layers is rho0 g dx / c^2 =
  // 0.245 kg/m^3; the diffusion of that step over one h would be of order
  // 2 delta c rho0 g dx / (c^2 h) = 75 kg/m^3/s. With the correction the
  // rate must vanish to round-off (1e-9 of that scale); without it, the
  // free surface's truncated kernel makes it of that order.
  const double scale = 2 * 0.1 * 20.0 * 1000.0 * 9.81 * 0.01 / (400.0 * 0.013);
  test::WaterScene corrected, plain;
  water_block(corrected, 0.1, 9.81, true);
  water_block(plain, 0.1, 9.81, false);
  const double rate_corrected = largest_rate_at_rest(corrected);
  const double rate_plain     = largest_rate_at_rest(plain);
  test::report("hydrostatic water, largest diffusion rate, corrected (kg/m^3/s)", rate_corrected, 0.0);
  test::report("hydrostatic water, largest diffusion rate, uncorrected (kg/m^3/s)", rate_plain, scale);
  EXPECT_LT(rate_corrected, 1e-9 * scale);
  EXPECT_GT(rate_plain, 0.1 * scale);
}

TEST(SphDensityDiffusion, MovesDensityAndCreatesNone)
{
  test::WaterScene s;
  water_block(s, 0.1, 0.0, true);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-5.0, 5.0); // +-0.5% of rho0
  for (std::size_t i = 0; i < s.p.n_particles(); ++i)
    s.sph.set_density(i, 1000.0 + noise(rng));
  const std::vector<double> before = s.sph.densities();
  s.sph.compute_density(s.p, s.dt, 0.0);
  double moved = 0.0, net = 0.0, spread_before = 0.0, spread_after = 0.0;
  for (std::size_t i = 0; i < before.size(); ++i)
    {
      const double V = s.p.mass_sph[i] / before[i];
      net += V * (s.sph.density(i) - before[i]);
      moved += V * std::abs(s.sph.density(i) - before[i]);
      spread_before += (before[i] - 1000.0) * (before[i] - 1000.0);
      spread_after += (s.sph.density(i) - 1000.0) * (s.sph.density(i) - 1000.0);
    }
  test::report("rough density: net change / moved, one step", net / moved, 0.0);
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(std::abs(net), 1e-12 * moved * before.size());
  EXPECT_LT(spread_after, spread_before); // it smooths
}

TEST(SphDensityDiffusion, EnergyLedgerClosesWhileItSmooths)
{
  // The rough cube of the test above, free (no gravity, no walls), 300
  // steps: the pressure forces turn the density noise into motion, the
  // diffusion and the artificial viscosity take energy out. Kinetic +
  // internal + dissipated must stay the initial energy; the diffusion's
  // share must be a real part of it (else the test proves nothing).
  test::WaterScene s;
  water_block(s, 0.1, 0.0, true);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-5.0, 5.0);
  for (std::size_t i = 0; i < s.p.n_particles(); ++i)
    s.sph.set_density(i, 1000.0 + noise(rng));
  const double e0 = s.sph.internal_energy(s.p);
  double diffusion = 0.0;
  for (int k = 0; k < 300; ++k)
    {
      s.water_step();
      diffusion += s.sph.diffusion_work();
    }
  const double total = s.p.kinetic_energy() + s.sph.internal_energy(s.p) + s.dissipated;
  test::report("rough cube: (kinetic + internal + dissipated) / initial", total / e0, 1.0);
  test::report("rough cube: diffusion's share of the initial energy", diffusion / e0, 0.0);
  EXPECT_GT(diffusion, 0.05 * e0);
  EXPECT_NEAR(total / e0, 1.0, 0.01);
}
