// SPH building blocks against closed forms (issue 4 acceptance):
//  - kernel normalisation: 4 pi int_0^2h W r^2 dr = 1 (Simpson, 1e-8);
//  - kernel gradient: dW/dr against a central difference of W (1e-6
//    relative), and the first-moment identity int x (x) grad W dV = -I,
//    i.e. -(4 pi/3) int r^3 W'(r) dr = 1 (1e-8);
//  - lattice sums on a cubic lattice: sum V W = 1 and
//    sum V (x_j - x_i) (x) grad_i W = I within 1% (the discrete kernel
//    error, Price 2012) at h = 1.3 dx (cubic spline) and h = 1.6 dx
//    (Wendland C2, which needs more neighbours: at 1.3 dx it is 2% off);
//  - EOS: linear Gruneisen p = rho0 c^2 mu, Tait B((rho/rho0)^7 - 1),
//    their inverses, dp/drho = c^2 at rho0 (round-off);
//  - cut-off: p >= -P_C in the EOS and in a block of water pulled apart;
//  - momentum: SPH pair forces sum to zero (round-off);
//  - analytic walls on water (contact/walls.h): the kernel's plane
//    integral Gamma(d) = 2 pi int_d^2h W r dr and half-space fraction
//    Phi(d) against quadrature (1e-8), dPhi/dd = Gamma; a lone water
//    particle thrown at a plane wall at 1 m/s and at c/4 is stopped no
//    deeper than the penalty alone would let it, v dx/(sqrt(f_w) c), so
//    never reaches the wall, and leaves at its approach speed (alpha = 0,
//    conservative: within (omega dt)^2) or slower (alpha > 0: the image
//    viscosity only dissipates); kinetic + penalty energy never exceeds
//    the initial kinetic energy by more than the integrator's O(omega dt).
#include "particles/sph.h"
#include "particles/sph_eos.h"
#include "particles/sph_kernel.h"
#include "water_support.h"

#include <gtest/gtest.h>

using namespace floe;
using particles::Vec3;

namespace
{
  template <class K>
  double radial_integral(double h, double (*f)(double r, double h))
  {
    // Simpson on [0, 2h] with 20000 intervals (the kernels are piecewise
    // polynomials; the breakpoint q = 1 falls on a node).
    const int    n  = 20000;
    const double b  = K::support * h, dr = b / n;
    double       s  = f(0.0, h) + f(b, h);
    for (int k = 1; k < n; ++k)
      s += (k % 2 ? 4.0 : 2.0) * f(k * dr, h);
    return s * dr / 3.0;
  }

  template <class K>
  void check_kernel()
  {
    for (double h : {0.013, 1.0, 2.6})
      {
        const double norm = radial_integral<K>(h, [](double r, double h) {
          return 4.0 * M_PI * r * r * K::value(r, h);
        });
        test::report(std::string(K::name) + " normalisation", norm, 1.0);
        EXPECT_NEAR(norm, 1.0, 1e-8);
        const double moment = radial_integral<K>(h, [](double r, double h) {
          return -4.0 * M_PI / 3.0 * r * r * r * K::derivative(r, h);
        });
        test::report(std::string(K::name) + " first moment of grad W", moment, 1.0);
        EXPECT_NEAR(moment, 1.0, 1e-8);
        for (double q = 0.05; q < 2.0; q += 0.0713)
          {
            const double r = q * h, e = 1e-6 * h;
            const double fd = (K::value(r + e, h) - K::value(r - e, h)) / (2 * e);
            EXPECT_NEAR(K::derivative(r, h), fd, 1e-6 * std::abs(K::derivative(0.5 * h, h)))
              << K::name << " q = " << q;
          }
        EXPECT_EQ(K::value(2.0 * h, h), 0.0);
        EXPECT_EQ(K::derivative(2.0 * h, h), 0.0);
      }
  }

  template <class K>
  void check_lattice_sums(double h_over_dx)
  {
    const double dx = 0.01, h = h_over_dx * dx, V = dx * dx * dx;
    double sum = 0.0;
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j)
        for (int k = -4; k <= 4; ++k)
          {
            const Vec3   x = dx * Vec3(i, j, k);
            const double r = x.norm();
            sum += V * K::value(r, h);
            if (r > 0)
              {
                // grad_i W_ij with x_i = 0: (dW/dr) (x_i - x_j)/r
                const Vec3 g = K::derivative(r, h) / r * (-x);
                M += V * x * g.transpose();
              }
          }
    test::report(std::string(K::name) + " lattice sum V W", sum, 1.0);
    test::report(std::string(K::name) + " lattice sum V x grad W (xx)", M(0, 0), 1.0);
    EXPECT_NEAR(sum, 1.0, 0.01);
    EXPECT_NEAR((M - Eigen::Matrix3d::Identity()).norm(), 0.0, 0.01 * std::sqrt(3.0));
  }
} // namespace

namespace
{
  template <class K>
  void check_plane_integrals()
  {
    for (double h : {0.013, 1.0})
      for (double q : {0.0, 0.1, 0.385, 0.9, 1.0, 1.15, 1.6, 1.95, 2.0, 2.5})
        {
          const double d = q * h;
          // Gamma(d) = 2 pi int_d^2h W(r) r dr (Simpson, 20000 intervals).
          const int    n = 20000;
          const double a = std::min(d, 2.0 * h), b = 2.0 * h, dr = (b - a) / n;
          double       g = 0.0;
          for (int k = 0; k <= n; ++k)
            {
              const double r = a + k * dr;
              g += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * 2.0 * M_PI * K::value(r, h) * r;
            }
          g *= dr / 3.0;
          EXPECT_NEAR(K::plane_integral(d, h), g, 1e-8 / h) << K::name << " q = " << q;
          // Phi(d) = 1 - int_d^2h Gamma: Simpson over the closed-form Gamma.
          double t = 0.0;
          for (int k = 0; k <= n; ++k)
            t += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * K::plane_integral(a + k * dr, h);
          t *= dr / 3.0;
          EXPECT_NEAR(K::half_space_fraction(d, h), 1.0 - t, 1e-8) << K::name << " q = " << q;
          EXPECT_NEAR(K::half_space_fraction(-d, h), t, 1e-8) << K::name << " q = " << q;
          if (q > 0.05 && q < 1.95)
            {
              const double e = 1e-6 * h;
              EXPECT_NEAR((K::half_space_fraction(d + e, h) - K::half_space_fraction(d - e, h)) / (2 * e),
                          K::plane_integral(d, h), 1e-6 / h)
                << K::name << " q = " << q;
            }
        }
    EXPECT_DOUBLE_EQ(K::half_space_fraction(0.0, 1.0), 0.5);
  }

  struct LoneParticle
  {
    double min_gap = 1e9;   ///< smallest distance to the wall (m)
    double exit_speed = 0;  ///< speed when it is back at its start height
    double max_energy = 0;  ///< largest kinetic + penalty energy (J)
    double e0 = 0;          ///< initial kinetic energy (J)
    double omega_dt = 0;    ///< of the penalty, sqrt(f_w) c/dx dt
    double penalty_depth = 0; ///< v dx/(sqrt(f_w) c)
  };

  // One water particle (spacing dx, Tait, cubic spline h = 1.3 dx) at
  // height z above an analytic floor z = 0, no gravity; its index is 0.
  void water_particle_over_floor(test::WaterScene &s, double dx, double z, double c,
                                 double alpha)
  {
    const double rho0 = 1000.0;
    particles::SphParameters par;
    par.smoothing_length = 1.3 * dx;
    par.eos.type         = particles::SphEosType::tait;
    par.eos.sound_speed  = c;
    par.eos.cutoff       = 0.0;
    par.alpha            = alpha;
    par.skin             = 0.2 * dx;
    s.sph.set_parameters(par);
    const std::size_t id = s.p.add(Vec3(0, 0, z), 0.0, 0.0, rho0 * dx * dx * dx,
                                   particles::water_material);
    s.sph.add(id, particles::SphKind::water, rho0, rho0);
    contact::Wall floor;
    floor.name = "floor";
    s.walls.add(floor);
    s.use_sph = s.use_walls = s.use_water_walls = true;
    s.water_wall_law.spacing = dx;
    s.gravity = Vec3::Zero();
  }

  // A water particle alone (no neighbours: p = 0 far from the wall) thrown
  // at the floor z = 0 from z0 = 5 dx at speed v0, no gravity.
  LoneParticle throw_at_wall(double v0, double alpha)
  {
    const double dx = 0.01, c = 20.0, z0 = 5 * dx;
    test::WaterScene s;
    water_particle_over_floor(s, dx, z0, c, alpha);
    const std::size_t id = 0;
    s.p.velocity[id] = Vec3(0, 0, -v0);
    s.dt      = s.sph.cfl_time_step(v0);
    LoneParticle r;
    const double m = s.p.mass(id), f_w = s.water_wall_law.stiffness_factor;
    r.e0            = 0.5 * m * v0 * v0;
    r.omega_dt      = std::sqrt(f_w) * c / dx * s.dt;
    r.penalty_depth = v0 * dx / (std::sqrt(f_w) * c);
    for (int k = 0; k < 200000; ++k)
      {
        s.water_step();
        const double z = s.p.position[id].z();
        r.min_gap = std::min(r.min_gap, z);
        r.max_energy = std::max(r.max_energy, 0.5 * m * s.p.velocity[id].squaredNorm() + s.wall_energy);
        if (s.p.velocity[id].z() > 0 && z >= z0)
          {
            r.exit_speed = s.p.velocity[id].norm();
            break;
          }
      }
    return r;
  }
} // namespace

TEST(SphKernel, CubicSplinePlaneIntegrals) { check_plane_integrals<particles::CubicSplineKernel>(); }
TEST(SphKernel, WendlandC2PlaneIntegrals) { check_plane_integrals<particles::WendlandC2Kernel>(); }

TEST(WaterWall, LoneParticleStoppedAndRebounds)
{
  const double dx = 0.01, c = 20.0;
  for (double v0 : {1.0, 0.25 * c})
    for (double alpha : {0.0, 0.1})
      {
        const LoneParticle r = throw_at_wall(v0, alpha);
        const std::string what = "v0 " + std::to_string(v0) + " alpha " + std::to_string(alpha);
        test::report("lone particle " + what + ": closest approach / (dx/2 - penalty depth)",
                     r.min_gap / (0.5 * dx - r.penalty_depth), 1.0);
        test::report("lone particle " + what + ": exit speed / v0", r.exit_speed / v0, 1.0);
        test::report("lone particle " + what + ": max (E_k + E_penalty) / E_0", r.max_energy / r.e0, 1.0);
        // Stopped no deeper than by the penalty alone (the pressure term
        // only adds repulsion), the integrator's O(omega dt) aside; so it
        // never reaches the wall.
        EXPECT_GT(r.min_gap, 0.5 * dx - (1.0 + r.omega_dt) * r.penalty_depth) << what;
        EXPECT_GT(r.min_gap, 0.0) << what;
        // It comes back (a rebound, not a capture) ...
        ASSERT_GT(r.exit_speed, 0.0) << what;
        // ... at its approach speed when the wall is conservative, slower
        // with the image viscosity; never faster.
        if (alpha == 0.0)
          EXPECT_NEAR(r.exit_speed / v0, 1.0, r.omega_dt * r.omega_dt) << what;
        else
          EXPECT_LT(r.exit_speed, v0) << what;
        EXPECT_LT(r.max_energy, (1.0 + r.omega_dt) * r.e0) << what;
      }
}

TEST(WaterWall, WaterBehindAWallIsLeftAlone)
{
  // A wall acts on its own side only: a particle one spacing behind a
  // floor (the water beyond a platen or a pusher plane) feels nothing.
  const double dx = 0.01, rho0 = 1000.0;
  test::WaterScene s;
  water_particle_over_floor(s, dx, -dx, 20.0, particles::SphParameters().alpha);
  const std::size_t id = 0;
  s.dt      = s.sph.cfl_time_step(1.0);
  for (int k = 0; k < 100; ++k)
    s.water_step();
  EXPECT_EQ(s.p.velocity[id].norm(), 0.0);
  EXPECT_EQ(s.sph.density(id), rho0);
  EXPECT_EQ(s.walls[0].reaction.norm(), 0.0);
}

TEST(SphKernel, CubicSplineNormalisationAndGradient) { check_kernel<particles::CubicSplineKernel>(); }
TEST(SphKernel, WendlandC2NormalisationAndGradient) { check_kernel<particles::WendlandC2Kernel>(); }
TEST(SphKernel, CubicSplineLatticeSums) { check_lattice_sums<particles::CubicSplineKernel>(1.3); }
TEST(SphKernel, WendlandC2LatticeSums) { check_lattice_sums<particles::WendlandC2Kernel>(1.6); }

TEST(SphEos, LinearGruneisenIsPaperFormula)
{
  particles::SphEosParameters eos; // paper: c = 1650 m/s
  EXPECT_EQ(eos.sound_speed, 1650.0);
  const double rho0 = 100.0; // rho_SPH of the DS parts
  for (double mu : {-1e-6, 0.0, 1e-4, 3e-3})
    {
      const double rho = rho0 * (1 + mu);
      const double p   = rho0 * 1650.0 * 1650.0 * mu;
      if (p >= -eos.cutoff)
        EXPECT_NEAR(eos.pressure(rho, rho0), p, 1e-9 * std::max(1.0, std::abs(p)));
      EXPECT_NEAR(eos.density(p, rho0), rho, 1e-12 * rho);
    }
}

TEST(SphEos, TaitIsBatchelorFormula)
{
  particles::SphEosParameters eos;
  eos.type = particles::SphEosType::tait;
  eos.sound_speed = 20.0;
  const double rho0 = 1000.0, B = rho0 * 400.0 / 7.0;
  for (double ratio : {1.0, 1.001, 1.01, 1.05})
    {
      const double p = B * (std::pow(ratio, 7.0) - 1.0);
      EXPECT_NEAR(eos.pressure(rho0 * ratio, rho0), p, 1e-9 * std::max(1.0, p));
      EXPECT_NEAR(eos.density(p, rho0), rho0 * ratio, 1e-10 * rho0);
    }
  // Both EOS have dp/drho = c^2 at the rest density.
  const double e = 1e-7 * rho0;
  const double slope = (eos.pressure(rho0 + e, rho0) - eos.pressure(rho0 - e, rho0)) / (2 * e);
  EXPECT_NEAR(slope, 400.0, 1e-4 * 400.0);
}

TEST(SphEos, CutOffHonoured)
{
  for (auto type : {particles::SphEosType::gruneisen, particles::SphEosType::tait})
    {
      particles::SphEosParameters eos;
      eos.type   = type;
      eos.cutoff = 2000.0; // paper, JZ20-2
      EXPECT_EQ(eos.pressure(1000.0 * 0.9, 1000.0), -2000.0);
      EXPECT_GT(eos.pressure(1000.0 * (1 - 1e-9), 1000.0), -2000.0);
    }
}

// The internal energy per unit mass is the compression work
// e(rho) = int_rho0^rho p(rho')/rho'^2 drho' of the EOS with its cut-off:
// checked against Simpson's rule on the pressure itself, across the cut-off
// density for both EOS (c = 20 m/s and 1650 m/s, P_C = 2 kPa and none).
TEST(SphEos, InternalEnergyIsTheCompressionWork)
{
  for (auto type : {particles::SphEosType::gruneisen, particles::SphEosType::tait})
    for (double c : {20.0, 1650.0})
      for (double cutoff : {2000.0, 1e30})
        {
          particles::SphEosParameters eos;
          eos.type        = type;
          eos.sound_speed = c;
          eos.cutoff      = cutoff;
          const double rho0 = 1000.0;
          // Densities down to below the cut-off's (c = 20: rho_c = 0.995 rho0).
          for (double ratio : {0.98, 0.995, 0.9999, 1.0, 1.001, 1.02})
            {
              const double rho = rho0 * ratio;
              auto simpson = [&](double a, double b) {
                const int    n   = 20000; // even
                const double hs  = (b - a) / n;
                double       sum = 0.0;
                for (int k = 0; k <= n; ++k)
                  {
                    const double r = a + k * hs;
                    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
                    sum += w * eos.pressure(r, rho0) / (r * r);
                  }
                return sum * hs / 3.0;
              };
              // Split at the cut-off's kink, where p reaches -P_C.
              const double rho_c = cutoff < 1e29 ? eos.density(-cutoff, rho0) : 0.0;
              const double numeric = rho < rho_c ? simpson(rho0, rho_c) + simpson(rho_c, rho)
                                                 : simpson(rho0, rho);
              const double e = eos.internal_energy(rho, rho0);
              // Simpson on a smooth piece with 20,000 intervals is exact to
              // far below 1e-8; the closed forms keep their O(x^2) digits
              // near rest (log1p, expm1).
              EXPECT_NEAR(e, numeric, 1e-8 * std::abs(numeric) + 1e-12)
                << "type " << int(type) << " c " << c << " P_C " << cutoff << " rho/rho0 " << ratio;
              EXPECT_GE(e, -1e-12); // the rest state is the minimum
            }
        }
}

namespace
{
  /// A free cube of 729 water particles (spacing 0.01 m, h = 1.3 dx,
  /// c = 20 m/s, P_C = 50 Pa, no gravity) given a uniform expansion
  /// v = rate (x - centre), stepped at 0.2 x the CFL step of speed v_max.
  void expanding_water_cube(test::WaterScene &s, double rate, double v_max,
                            double artificial_stress = 0.0)
  {
    const double dx = 0.01;
    particles::SphParameters par;
    par.smoothing_length  = 1.3 * dx;
    par.eos.sound_speed   = 20.0;
    par.eos.cutoff        = 50.0;
    par.artificial_stress = artificial_stress;
    par.particle_spacing  = dx;
    s.sph.set_parameters(par);
    particles::WaterBlock w;
    w.lower   = Vec3::Zero();
    w.upper   = Vec3(0.08, 0.08, 0.08);
    w.spacing = dx;
    w.gravity = 0.0;
    particles::add_water_block(s.p, s.sph, w);
    for (std::size_t i = 0; i < s.p.n_particles(); ++i)
      s.p.velocity[i] = rate * (s.p.position[i] - Vec3(0.04, 0.04, 0.04));
    s.use_sph = true;
    s.dt      = 0.2 * s.sph.cfl_time_step(v_max);
  }
} // namespace

TEST(Sph, CutOffHonouredInExpandingWater)
{
  // The cube expanding at 2 /s: every density falls, and no pressure may
  // drop below -P_C.
  test::WaterScene s;
  expanding_water_cube(s, 2.0, 0.2);
  double p_min = 0.0;
  Vec3 momentum0 = s.p.linear_momentum();
  for (int k = 0; k < 200; ++k)
    {
      s.water_step();
      for (std::size_t i = 0; i < s.p.n_particles(); ++i)
        p_min = std::min(p_min, s.sph.pressure(i));
    }
  test::report("lowest pressure in expanding water (Pa)", p_min, -50.0);
  EXPECT_GE(p_min, -50.0);
  EXPECT_LE(p_min, -50.0 + 1e-9); // the cut-off was reached
  // Pairwise-antisymmetric forces: momentum is conserved to round-off.
  EXPECT_NEAR((s.p.linear_momentum() - momentum0).norm(), 0.0,
              1e-10 * s.p.n_particles() * s.p.mass(0) * 0.1);
}

namespace
{
  struct TornWater
  {
    double closest = 1e300; ///< closest pair over the run, in spacings
    double lowest_pressure = 0.0;
    bool   finite = true;
  };

  /// The cube (expanding_water_cube) torn apart at v = 10 x /s: the
  /// pressure falls to -P_C at once, the cube breaks into drops and single
  /// particles flying apart, all at -P_C, for 0.6 s.
  TornWater tear_water(double artificial_stress)
  {
    const double dx = 0.01;
    test::WaterScene s;
    expanding_water_cube(s, 10.0, 0.6, artificial_stress);
    TornWater r;
    const std::size_t n = s.p.n_particles();
    for (int k = 0; s.time < 0.6; ++k)
      {
        s.water_step();
        for (std::size_t i = 0; i < n; ++i)
          r.lowest_pressure = std::min(r.lowest_pressure, s.sph.pressure(i));
        if (k % 200 == 0)
          for (std::size_t i = 0; i < n; ++i)
            {
              r.finite = r.finite && s.p.position[i].allFinite() && s.p.velocity[i].allFinite();
              for (std::size_t j = i + 1; j < n; ++j)
                r.closest = std::min(r.closest, (s.p.position[i] - s.p.position[j]).norm() / dx);
            }
      }
    return r;
  }
} // namespace

// Issue "Hard cases stay numerically stable": an SPH free surface under
// tension honours the cut-off and does not clump. Torn water is the hard
// case: every particle sits at -P_C, and two particles in tension attract
// (the pressure term with p_i + p_j < 0), down to where the cubic spline's
// gradient vanishes: the tensile instability leaves them in pairs at about
// 0.2 spacings. Bounds: no pressure below -P_C at any step; no two
// particles closer than a third of the spacing (halfway from the pairs to
// the 0.5-0.6 spacings the flying drops keep); finite. Without the
// artificial stress the same scene must clump (below 0.25 spacings), so
// the test can tell the two apart.
TEST(Sph, TornWaterHonoursTheCutOffAndDoesNotClump)
{
  const TornWater bare = tear_water(0.0), held = tear_water(0.2);
  test::report("torn water: closest pair without artificial stress (spacings)", bare.closest, 0.25);
  test::report("torn water: closest pair with artificial stress 0.2 (spacings)", held.closest,
               1.0 / 3.0);
  EXPECT_GE(bare.lowest_pressure, -50.0);
  EXPECT_GE(held.lowest_pressure, -50.0);
  EXPECT_LE(held.lowest_pressure, -50.0 + 1e-9); // the tension reached the cut-off
  EXPECT_LT(bare.closest, 0.25) << "the scene no longer shows the tensile instability";
  EXPECT_GT(held.closest, 1.0 / 3.0) << "torn water clumped";
  EXPECT_TRUE(bare.finite && held.finite);
}
