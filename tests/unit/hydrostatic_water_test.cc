// The hydrostatic water model (issue 4):
//  - the submerged cap volume against pi s^2 (3r - s)/3 and its limits;
//  - a single sphere's buoyancy against Archimedes (round-off);
//  - a bonded DS ice block floats at the freeboard h (1 - rho_i/rho_w),
//    within 5%. h = N s is the thickness of the N-layer HCP stack, each
//    layer owning one layer spacing s = D sqrt(2/3) (top face at the top
//    centres + s/2), and rho_i = (m_DEM + m_SPH)/V_sphere is the nodal
//    density the model's sphere-by-sphere Archimedes acts on. Because the
//    block is a stack of sphere layers the static equilibrium itself differs
//    from the continuum formula by up to 5% with where the waterline cuts
//    a layer (bisection on sum V_cap: N = 4..12 gives -4.9% .. +3.2%; the
//    4 layers used here +0.5%); the
//    test also checks the settled freeboard against that exact static
//    equilibrium, 1%.
// Block: 4 layers (0.5 x 0.42 m) of D = 50 mm spheres, rho_DEM 800 + rho_SPH 100 (paper
// §3.2), rho_w = 1025. Soft bonds (b_c = 10 MPa, still 2000 x the self-
// weight stress rho g h) keep the time step large; the linear drag damps
// the heave (it has no effect on the equilibrium).
#include "particles/hydrostatic_water.h"
#include "water_support.h"

#include <gtest/gtest.h>

using namespace floe;
using particles::Vec3;

TEST(HydrostaticWater, CapVolume)
{
  const double r = 0.1, V = 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_EQ(particles::submerged_cap_volume(r, 1.0, 0.5), 0.0);      // above
  EXPECT_NEAR(particles::submerged_cap_volume(r, -1.0, 0.5), V, 1e-15); // below
  EXPECT_NEAR(particles::submerged_cap_volume(r, 0.0, 0.0), 0.5 * V, 1e-15);
  const double s = 0.03;
  EXPECT_NEAR(particles::submerged_cap_volume(r, 0.0, -r + s),
              M_PI * s * s * (3 * r - s) / 3.0, 1e-15);
}

TEST(HydrostaticWater, SphereBuoyancyIsArchimedes)
{
  particles::ParticleStorage p;
  p.add(Vec3(0, 0, -0.02), 0.05, 1.0);
  particles::HydrostaticWaterParameters w;
  w.level = 0.0;
  particles::HydrostaticWater water(w);
  p.clear_forces();
  water.compute(p, Vec3(0, 0, -9.81));
  const double V_sub = particles::submerged_cap_volume(0.05, -0.02, 0.0);
  EXPECT_NEAR(p.force[0].z(), 1025.0 * 9.81 * V_sub, 1e-12);
}

// A fully submerged sphere released from rest accelerates at
// a = g (rho_w - rho_s)/(rho_s + C_a rho_w) (added mass C_a = 1/2 for a
// sphere, potential flow); with quadratic drag it sinks at the terminal
// speed v_t = sqrt(2 (rho_s - rho_w) V g / (rho_w C_d pi r^2)). Both 1e-6.
TEST(HydrostaticWater, AddedMassAndTerminalSpeed)
{
  const double r = 0.05, V = 4.0 / 3.0 * M_PI * r * r * r, g = 9.81;
  const double rho_w = 1025.0;
  {
    const double rho_s = 500.0; // rises
    particles::ParticleStorage p;
    p.add(Vec3(0, 0, -1.0), r, rho_s * V);
    particles::HydrostaticWaterParameters w;
    w.added_mass = 0.5;
    particles::HydrostaticWater water(w);
    p.clear_forces();
    water.compute(p, Vec3(0, 0, -g));
    const double dt = 1e-4;
    particles::advance_symplectic_euler(p, Vec3(0, 0, -g), dt);
    const double a = p.velocity[0].z() / dt;
    const double expected = g * (rho_w - rho_s) / (rho_s + 0.5 * rho_w);
    test::report("added mass: initial acceleration (m/s^2)", a, expected);
    EXPECT_NEAR(a, expected, 1e-6 * expected);
  }
  {
    const double rho_s = 2000.0, Cd = 0.47; // sinks
    particles::ParticleStorage p;
    p.add(Vec3(0, 0, -10.0), r, rho_s * V);
    particles::HydrostaticWaterParameters w;
    w.drag_coefficient = Cd;
    particles::HydrostaticWater water(w);
    for (int k = 0; k < 20000; ++k) // 20 s at 1e-3 s, >> the approach time v_t/g (0.3 s)
      {
        p.clear_forces();
        water.compute(p, Vec3(0, 0, -g));
        particles::advance_symplectic_euler(p, Vec3(0, 0, -g), 1e-3);
        p.position[0].z() = -10.0; // stay submerged
      }
    const double vt = std::sqrt(2 * (rho_s - rho_w) * V * g / (rho_w * Cd * M_PI * r * r));
    test::report("quadratic drag: terminal speed (m/s)", -p.velocity[0].z(), vt);
    EXPECT_NEAR(-p.velocity[0].z(), vt, 1e-6 * vt);
  }
}

TEST(HydrostaticWater, BondedBlockFloatsAtFreeboard)
{
  const double D = 0.05, r = 0.5 * D, s = D * std::sqrt(2.0 / 3.0);
  const int    N = 4;
  const double rho_dem = 800.0, rho_sph = 100.0, rho_w = 1025.0;
  const double V = 4.0 / 3.0 * M_PI * r * r * r;
  test::WaterScene sc;
  particles::HcpBox box;
  box.lower    = Vec3::Zero();
  box.diameter = D;
  // A wide, thin floe (0.5 x 0.42 m x 4 layers; a block taller than wide
  // would capsize: negative metacentric height). 10 rows per layer
  // (11/10 spheres alternating): A and B layers hold the same count.
  box.upper = Vec3(10 * D, 9.5 * D * std::sqrt(3.0) / 2.0, (N - 1) * s);
  particles::add_hcp_particles(sc.p, box, rho_dem, rho_sph * V);
  particles::BondParameters bp;
  bp.bond_modulus = 1e7;
  bp.normal_strength = bp.shear_strength = 1e9; // the block must not break
  particles::bond_touching_pairs(sc.p, sc.bonds, bp, 0);
  sc.use_bonds = true;
  sc.gravity   = Vec3(0, 0, -9.81);
  // Start at half the expected draft: the block must sink to equilibrium.
  const double h = N * s, rho_i = rho_dem + rho_sph;
  const double f_formula = h * (1.0 - rho_i / rho_w);
  particles::HydrostaticWaterParameters w;
  w.density = rho_w;
  w.level   = -s / 2 + 0.5 * (h - f_formula);
  w.linear_drag = 5.0; // zeta ~ 0.5 for the heave omega = sqrt(g/d) ~ 5.6 rad/s
  sc.hydrostatic = std::make_unique<particles::HydrostaticWater>(w);
  sc.finalize(0.1 * D);
  // Time step: 0.3 x sqrt(m/p_n) of one bond (p_n = pi r/2 b_c, eq 15).
  const double m = sc.p.mass(0), pn = M_PI * r / 2 * bp.bond_modulus;
  sc.dt = 0.3 * std::sqrt(m / pn);

  // The exact static equilibrium of the stack: sum_i V_cap(z_i, z_w) = M/rho_w.
  std::vector<double> z0;
  double M = 0;
  for (std::size_t i = 0; i < sc.p.n_particles(); ++i)
    {
      z0.push_back(sc.p.position[i].z());
      M += sc.p.mass(i);
    }
  const double lo = test::floating_level(sc.p, rho_w, -r, (N - 1) * s + r);
  const double top0 = (N - 1) * s + s / 2;
  const double f_exact = top0 - lo;

  const double t_end = 3.0; // ~3 heave periods at zeta ~ 0.5
  double next = 0;
  while (sc.time < t_end)
    {
      sc.water_step();
      if (std::getenv("FLOE_TEST_TRACE") && sc.time >= next)
        {
          next += 0.1;
          double zm = 0;
          for (std::size_t i = 0; i < sc.p.n_particles(); ++i)
            zm += sc.p.position[i].z() - z0[i];
          std::printf("t %.2f dz %.5f vmax %.4f\n", sc.time, zm / sc.p.n_particles(), test::max_speed(sc.p, 0));
        }
    }
  double zmean = 0;
  for (std::size_t i = 0; i < sc.p.n_particles(); ++i)
    zmean += sc.p.position[i].z() - z0[i];
  zmean /= sc.p.n_particles();
  const double freeboard = top0 + zmean - w.level;
  if (std::getenv("FLOE_TEST_TRACE"))
    {
      double dmin = 1e9, dmax = -1e9;
      for (std::size_t i = 0; i < sc.p.n_particles(); ++i)
        {
          dmin = std::min(dmin, sc.p.position[i].z() - z0[i]);
          dmax = std::max(dmax, sc.p.position[i].z() - z0[i]);
        }
      std::printf("buoyancy %.6g weight %.6g dz range %.6g %.6g n %zu\n", sc.hydrostatic->buoyancy(),
                  M * 9.81, dmin, dmax, sc.p.n_particles());
    }
  test::report("hydrostatic: freeboard vs h(1 - rho_i/rho_w) (m)", freeboard, f_formula);
  test::report("hydrostatic: freeboard vs exact stack equilibrium (m)", freeboard, f_exact);
  EXPECT_NEAR(freeboard, f_formula, 0.05 * f_formula);
  EXPECT_NEAR(freeboard, f_exact, 0.01 * f_exact);
  EXPECT_LT(test::max_speed(sc.p, 0), 1e-3); // settled
}
