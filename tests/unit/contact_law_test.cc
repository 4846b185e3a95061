// The DES contact law (paper eq 10, Table 1) against closed-form mechanics:
//  - the coefficient of restitution of one collision (sphere-sphere through
//    PairContacts, sphere-wall through contact::Walls);
//  - Coulomb sliding of a sphere launched along a plane wall under gravity,
//    with the rotation locked (pure sliding) and free (slide, then roll).
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using namespace floe;
  using floe::test::pi;
  using floe::test::Scene;
  using particles::Vec3;

  // Paper Table 1 / eq 10 stiffness constants (the case-file defaults).
  constexpr double youngs = 1.2e9, poisson = 0.3, n_k = 0.01, rho = 900.0;

  /// k_n of eq 10 for an (effective) radius r, times f_s for walls (eq 9).
  double eq10_stiffness(double r, double f_s = 1.0)
  {
    return f_s * n_k * youngs * r / (3.0 * (1.0 - 2.0 * poisson));
  }

  particles::DesContactParameters law_parameters(double zeta, double f_s, double mu)
  {
    particles::DesContactParameters c;
    c.youngs_modulus         = youngs;
    c.poissons_ratio         = poisson;
    c.normal_stiffness_coeff = n_k;
    c.normal_damping         = zeta;
    c.friction               = mu;
    c.stiffness_scale        = f_s;
    return c;
  }

  /// Restitution of the linear spring-dashpot m x'' + c x' + k x = 0 that
  /// ends at x = 0 (the force may become attractive): e = exp(-pi z/sqrt(1-z^2)).
  double linear_restitution(double zeta)
  {
    return std::exp(-pi * zeta / std::sqrt(1.0 - zeta * zeta));
  }

  /// The same oscillator when the force k x + c x' is clipped at zero
  /// (compression only, as the DES law): the contact ends when the force
  /// vanishes, k x + c x' = 0, at a positive overlap. With x(0) = 0,
  /// x'(0) = v0, x = v0/wd e^{-z w t} sin(wd t), the force vanishes at
  /// tan(wd t) = -2 z sqrt(1-z^2)/(1-2 z^2) (Schwager & Poeschel 2007) and
  /// e = -x'(t)/v0 there.
  double clipped_restitution(double zeta)
  {
    const double s   = std::sqrt(1.0 - zeta * zeta);
    const double phi = pi - std::atan2(2.0 * zeta * s, 1.0 - 2.0 * zeta * zeta);
    return -std::exp(-zeta * phi / s) * (std::cos(phi) - zeta / s * std::sin(phi));
  }

  struct CollisionResult
  {
    double restitution = 0.0;
    double kinetic_loss = 0.0; ///< kinetic energy lost (J)
    double dissipated   = 0.0; ///< what the law reports as dissipated (J)
  };

  /// Head-on collision of two unequal spheres (gravity off) along an oblique
  /// line; the centre of mass is at rest.
  CollisionResult sphere_sphere(double zeta)
  {
    const double r1 = 0.01, r2 = 0.015, m1 = test::sphere_mass(rho, r1),
                 m2 = test::sphere_mass(rho, r2);
    const double m_eff = m1 * m2 / (m1 + m2);
    const double k     = eq10_stiffness(2 * r1 * r2 / (r1 + r2));
    const double omega = std::sqrt(k / m_eff);
    const Vec3   n     = Vec3(1, 2, -2) / 3.0;
    const double v0 = 0.2, gap = 2e-5;

    Scene s;
    s.p.add(Vec3(0.1, -0.2, 0.3), r1, m1);
    s.p.add(Vec3(0.1, -0.2, 0.3) + (r1 + r2 + gap) * n, r2, m2);
    s.p.velocity[0] = v0 * m2 / (m1 + m2) * n;
    s.p.velocity[1] = -v0 * m1 / (m1 + m2) * n;
    s.particle_law  = particles::DesContactLaw(law_parameters(zeta, 1.0, 0.3));
    s.use_contacts  = true;
    s.dt            = (pi / omega) / 4000.0; // 4000 steps per contact
    s.finalize(1e-3);

    const double ke0 = s.p.kinetic_energy();
    bool touched = false;
    for (int k = 0; k < 100000; ++k)
      {
        s.step();
        touched = touched || s.contacts.n_touching() > 0;
        if (touched && s.contacts.n_touching() == 0)
          break;
      }
    EXPECT_TRUE(touched);
    CollisionResult r;
    r.restitution  = (s.p.velocity[1] - s.p.velocity[0]).dot(n) / v0;
    r.kinetic_loss = ke0 - s.p.kinetic_energy();
    r.dissipated   = s.dissipated;
    return r;
  }

  /// A sphere hitting a plane wall (normal tilted, f_s = 152.38 of eq 9).
  CollisionResult sphere_wall(double zeta)
  {
    const double r = 0.01, m = test::sphere_mass(rho, r), f_s = 152.38;
    const double omega = std::sqrt(eq10_stiffness(r, f_s) / m);
    const Vec3   n     = Vec3(0.48, -0.6, 0.64); // unit
    const double v0 = 0.2, gap = 1e-5;

    Scene s;
    s.p.add((r + gap) * n, r, m);
    s.p.velocity[0] = -v0 * n;
    contact::Wall w;
    w.name   = "floor";
    w.point  = Vec3::Zero();
    w.normal = n;
    s.walls.add(w);
    s.wall_law  = particles::DesContactLaw(law_parameters(zeta, f_s, 0.014));
    s.use_walls = true;
    s.dt        = (pi / omega) / 4000.0;
    s.finalize(0.0);

    const double ke0 = s.p.kinetic_energy();
    bool touched = false;
    for (int k = 0; k < 100000; ++k)
      {
        s.step();
        touched = touched || s.walls[0].n_contacts > 0;
        if (touched && s.walls[0].n_contacts == 0)
          break;
      }
    EXPECT_TRUE(touched);
    CollisionResult res;
    res.restitution  = s.p.velocity[0].dot(n) / v0;
    res.kinetic_loss = ke0 - s.p.kinetic_energy();
    res.dissipated   = s.dissipated;
    return res;
  }

  class Restitution : public ::testing::TestWithParam<double>
  {};

  // The compression-only clipping lets the spheres leave with the velocity
  // they have when the force k x + c x' reaches zero, at a small positive
  // overlap, instead of being pulled back to x = 0 by an attractive
  // dashpot: e exceeds exp(-pi z/sqrt(1-z^2)) by 0.08% at z = 0.02, 0.5% at
  // z = 0.05, 2% at z = 0.1, 9% at 0.2 (clipped_restitution above). So the
  // linear formula is checked to 1% only for z <= 0.05, where it applies.
  TEST(RestitutionLinearFormula, SphereSphereAndWallSmallDamping)
  {
    for (double zeta : {0.02, 0.05})
      {
        const double e  = linear_restitution(zeta);
        const double ss = sphere_sphere(zeta).restitution, sw = sphere_wall(zeta).restitution;
        test::report("e sphere-sphere vs linear, zeta " + std::to_string(zeta), ss, e);
        test::report("e sphere-wall vs linear, zeta " + std::to_string(zeta), sw, e);
        EXPECT_NEAR(ss / e, 1.0, 0.01) << "zeta " << zeta;
        EXPECT_NEAR(sw / e, 1.0, 0.01) << "zeta " << zeta;
      }
  }

  // For any damping the clipped law has the closed form above; this covers
  // the paper's C_n = 0.7 (Table 1) too.
  TEST_P(Restitution, SphereSphereMatchesClippedOscillator)
  {
    const double zeta = GetParam();
    const CollisionResult r = sphere_sphere(zeta);
    test::report("e sphere-sphere vs clipped, zeta " + std::to_string(zeta), r.restitution,
                 clipped_restitution(zeta));
    test::report("dissipated vs kinetic loss", r.dissipated, r.kinetic_loss);
    EXPECT_NEAR(r.restitution / clipped_restitution(zeta), 1.0, 0.01);
    // Energy bookkeeping: what the law reports as dissipated is the kinetic
    // energy the collision took (1% of that loss).
    EXPECT_NEAR(r.dissipated, r.kinetic_loss, 0.01 * r.kinetic_loss);
  }

  TEST_P(Restitution, SphereWallMatchesClippedOscillator)
  {
    const double zeta = GetParam();
    const CollisionResult r = sphere_wall(zeta);
    test::report("e sphere-wall vs clipped, zeta " + std::to_string(zeta), r.restitution,
                 clipped_restitution(zeta));
    test::report("dissipated vs kinetic loss", r.dissipated, r.kinetic_loss);
    EXPECT_NEAR(r.restitution / clipped_restitution(zeta), 1.0, 0.01);
    EXPECT_NEAR(r.dissipated, r.kinetic_loss, 0.01 * r.kinetic_loss);
  }

  INSTANTIATE_TEST_SUITE_P(Damping, Restitution,
                           ::testing::Values(0.02, 0.05, 0.1, 0.2, 0.5, 0.7));

  // ----------------------------------------------------------------------
  // Sliding on a wall. A sphere resting on a plane (overlap m g / k_w, the
  // static equilibrium of eq 9) is launched with v0 along the plane.
  struct SlideResult
  {
    double distance_at_slip_end = -1.0, time_at_slip_end = -1.0;
    double final_distance = 0.0, final_speed = 0.0, final_spin = 0.0;
  };

  SlideResult slide(double v0, double mu, bool lock_rotation, double t_end)
  {
    const double r = 0.01, m = test::sphere_mass(rho, r), f_s = 152.38, g = 9.81;
    const double k_w = eq10_stiffness(r, f_s);
    Scene s;
    s.p.add(Vec3(0, 0, r - m * g / k_w), r, m);
    s.p.velocity[0] = Vec3(v0, 0, 0);
    if (lock_rotation)
      s.p.inv_inertia[0] = 0.0; // infinite inertia: no rolling
    contact::Wall w;
    w.name = "floor";
    s.walls.add(w); // z = 0, normal +z
    s.wall_law  = particles::DesContactLaw(law_parameters(0.7, f_s, mu));
    s.use_walls = true;
    s.gravity   = Vec3(0, 0, -g);
    s.dt        = 2e-6; // omega_wall dt = 0.13
    s.finalize(0.0);

    SlideResult res;
    const std::size_t n_steps = std::size_t(t_end / s.dt);
    for (std::size_t k = 0; k < n_steps; ++k)
      {
        s.step();
        // Slip velocity of the contact point (lever r - delta/2, eq of walls).
        const Vec3   nrm   = Vec3::UnitZ();
        const double delta = r - s.p.position[0].z();
        const Vec3   v_cp  = s.p.velocity[0] - (r - 0.5 * delta) * s.p.angular_velocity[0].cross(nrm);
        const double slip  = (v_cp - v_cp.dot(nrm) * nrm).norm();
        if (res.time_at_slip_end < 0 && slip < 1e-3 * v0)
          {
            res.time_at_slip_end     = s.time;
            res.distance_at_slip_end = s.p.position[0].x();
          }
      }
    res.final_distance = s.p.position[0].x();
    res.final_speed    = s.p.velocity[0].x();
    res.final_spin     = s.p.angular_velocity[0].y();
    return res;
  }

  // Rotation locked: Coulomb friction mu m g decelerates the sphere
  // uniformly, it stops after v0^2/(2 mu g) and stays (static friction).
  TEST(Sliding, LockedRotationStopsAfterVSquaredOverTwoMuG)
  {
    const double g = 9.81;
    for (double mu : {0.3, 0.1})
      {
        const double v0 = 0.5, t_stop = v0 / (mu * g);
        const SlideResult r = slide(v0, mu, true, 1.25 * t_stop);
        const double expected = v0 * v0 / (2 * mu * g);
        test::report("locked sliding distance, mu " + std::to_string(mu), r.final_distance, expected);
        test::report("locked sliding time", r.time_at_slip_end, t_stop);
        EXPECT_NEAR(r.final_distance / expected, 1.0, 0.02) << "mu " << mu;
        EXPECT_NEAR(r.time_at_slip_end / t_stop, 1.0, 0.02) << "mu " << mu;
        EXPECT_LT(std::abs(r.final_speed), 1e-3 * v0);
      }
  }

  // Free sphere (I = 2/5 m r^2, paper eq 4): friction decelerates it by
  // mu g and spins it up by 5 mu g / (2 r), so the slip v - r w = v0 - 7/2
  // mu g t vanishes at t1 = 2 v0/(7 mu g), after s = 12 v0^2/(49 mu g); it
  // then rolls on at 5/7 v0 (no rolling resistance in the DES law).
  TEST(Sliding, FreeSphereSlidesThenRollsAtFiveSevenths)
  {
    const double g = 9.81, r = 0.01;
    for (double mu : {0.3, 0.1})
      {
        const double v0 = 0.5, t1 = 2 * v0 / (7 * mu * g);
        const SlideResult res = slide(v0, mu, false, 1.5 * t1);
        ASSERT_GT(res.time_at_slip_end, 0.0) << "the slip never vanished";
        test::report("slip distance, mu " + std::to_string(mu), res.distance_at_slip_end,
                     12 * v0 * v0 / (49 * mu * g));
        test::report("slip time", res.time_at_slip_end, t1);
        test::report("rolling speed", res.final_speed, 5.0 / 7.0 * v0);
        test::report("rolling spin x r", res.final_spin * r, 5.0 / 7.0 * v0);
        EXPECT_NEAR(res.distance_at_slip_end / (12 * v0 * v0 / (49 * mu * g)), 1.0, 0.02);
        EXPECT_NEAR(res.time_at_slip_end / t1, 1.0, 0.02);
        EXPECT_NEAR(res.final_speed / (5.0 / 7.0 * v0), 1.0, 0.01);
        EXPECT_NEAR(res.final_spin * r / (5.0 / 7.0 * v0), 1.0, 0.01);
      }
  }
} // namespace

namespace
{
  // The friction ledger of DesContactLaw::evaluate: what it books as
  // dissipated must be the work the applied tangential force does against
  // the slip, so that kinetic + stored + dissipated closes.
  //  - mu = 0, no dashpots: no tangential force ever acts, so nothing is
  //    dissipated, however fast the surfaces slide (the old ledger booked
  //    1/2 k_t |v dt|^2 per step here);
  //  - steady sliding at mu: mu F_n |du| per step, exactly;
  //  - sticking (no slip): nothing.
  TEST(FrictionLedger, ZeroFrictionDissipatesNothing)
  {
    particles::DesContactParameters c = law_parameters(0.0, 152.38, 0.0);
    c.tangential_damping              = 0.0;
    const particles::DesContactLaw law(c);
    Vec3 xi = Vec3::Zero();
    double total = 0.0;
    for (int step = 0; step < 1000; ++step)
      {
        const auto r = law.evaluate(1e-5, Vec3::UnitZ(), Vec3(2.0, 1.0, 0.0), 1e-3, 0.01, 1e-5, xi);
        EXPECT_EQ(r.force_on_j.head<2>().norm(), 0.0);
        total += r.dissipated;
      }
    EXPECT_EQ(total, 0.0);
  }

  TEST(FrictionLedger, SteadySlidingDissipatesMuFnTimesSlip)
  {
    const double mu = 0.3, delta = 1e-5, dt = 1e-6, v = 0.5;
    particles::DesContactParameters c = law_parameters(0.0, 1.0, mu);
    c.tangential_damping              = 0.0;
    const particles::DesContactLaw law(c);
    const double fn = law.normal_stiffness(0.01) * delta;
    Vec3 xi = Vec3::Zero();
    double last = 0.0;
    for (int step = 0; step < 2000; ++step) // sticks for mu delta/(k_t/k_n)/(v dt) = 21 steps, then slides
      last = law.evaluate(delta, Vec3::UnitZ(), Vec3(v, 0, 0), 1e-3, 0.01, dt, xi).dissipated;
    EXPECT_NEAR(last / (mu * fn * v * dt), 1.0, 1e-12);
  }

  TEST(FrictionLedger, StickingDissipatesNothing)
  {
    particles::DesContactParameters c = law_parameters(0.0, 1.0, 0.5);
    c.tangential_damping              = 0.0;
    const particles::DesContactLaw law(c);
    Vec3 xi = Vec3::Zero();
    for (int step = 0; step < 10; ++step)
      EXPECT_EQ(law.evaluate(1e-4, Vec3::UnitZ(), Vec3(1e-3, 0, 0), 1e-3, 0.01, 1e-6, xi).dissipated, 0.0);
  }
} // namespace

// Two spheres placed on the same centre (issue "Hard cases stay numerically
// stable": coincident particles at start are handled, never a crash): the
// contact pushes them apart along +z, equal and opposite, and they separate
// with finite positions and velocities. Their speed is bounded by the
// energy of the initial overlap: 1/2 m* v_rel^2 <= the spring energy
// k (2r)^2 / 2 (the dashpot only takes energy away).
TEST(PairContacts, CoincidentSpheresSeparate)
{
  const double r = 0.01, m = test::sphere_mass(rho, r);
  Scene s;
  s.p.add(Vec3(0.1, 0.2, 0.3), r, m);
  s.p.add(Vec3(0.1, 0.2, 0.3), r, m);
  s.particle_law = particles::DesContactLaw(law_parameters(0.3, 1.0, 0.3));
  s.use_contacts = true;
  const double k = s.particle_law.normal_stiffness(particles::effective_radius(r, r)), m_eff = 0.5 * m;
  s.dt           = 0.05 * std::sqrt(m_eff / k);
  s.finalize(1e-3);
  for (int step = 0; step < 20000 && (step < 2 || s.contacts.n_touching() > 0); ++step)
    s.step();
  EXPECT_EQ(s.contacts.n_touching(), 0u) << "the pair is still overlapping";
  for (std::size_t i = 0; i < 2; ++i)
    {
      ASSERT_TRUE(s.p.position[i].allFinite());
      ASSERT_TRUE(s.p.velocity[i].allFinite());
    }
  const Vec3 gap = s.p.position[1] - s.p.position[0];
  EXPECT_GE(gap.norm(), 2.0 * r - 1e-12);
  EXPECT_NEAR(gap.normalized().z(), 1.0, 1e-9) << "separated along +z";
  EXPECT_NEAR((s.p.velocity[0] + s.p.velocity[1]).norm(), 0.0, 1e-12) << "momentum";
  const double v_rel = (s.p.velocity[1] - s.p.velocity[0]).norm();
  EXPECT_LE(0.5 * m_eff * v_rel * v_rel, 0.5 * k * 4.0 * r * r * (1.0 + 1e-6));
}

// Spheres overlapping at start (issue "Hard cases stay numerically stable":
// overlapping particles at start are handled, never a crash): 125 spheres
// on a cubic lattice at 0.7 of their diameter, each overlapping its six
// neighbours by 30% of D, no bonds, no gravity. The springs push them
// apart; once no pair touches, what they had stored has become motion and
// dashpot work: the kinetic energy plus the dissipated energy equals the
// springs' initial energy within 2% (the explicit step's error at
// 0.05 sqrt(m/k)), momentum stays zero, everything is finite.
TEST(PairContacts, OverlappingSpheresAtStartSeparateWithTheirSpringEnergy)
{
  const double r = 0.01, m = test::sphere_mass(rho, r), a = 1.4 * r;
  Scene s;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k)
        s.p.add(Vec3(i, j, k) * a, r, m);
  s.particle_law = particles::DesContactLaw(law_parameters(0.3, 1.0, 0.3));
  s.use_contacts = true;
  const double kn = s.particle_law.normal_stiffness(particles::effective_radius(r, r));
  s.dt           = 0.05 * std::sqrt(0.5 * m / kn);
  s.finalize(1e-3);
  const double delta = 2 * r - a, stored = 3 * 4 * 5 * 5 * 0.5 * kn * delta * delta; // 300 pairs
  int step = 0;
  for (; step < 200000 && (step < 2 || s.contacts.n_touching() > 0); ++step)
    s.step();
  ASSERT_EQ(s.contacts.n_touching(), 0u) << "still overlapping after " << step << " steps";
  for (std::size_t i = 0; i < s.p.n_particles(); ++i)
    {
      ASSERT_TRUE(s.p.position[i].allFinite());
      ASSERT_TRUE(s.p.velocity[i].allFinite());
    }
  const double kinetic = s.p.kinetic_energy();
  test::report("overlapping start: kinetic + dissipated vs stored (J)", kinetic + s.dissipated,
               stored);
  EXPECT_NEAR((kinetic + s.dissipated) / stored, 1.0, 0.02);
  EXPECT_GT(kinetic, 0.05 * stored) << "they did not fly apart";
  EXPECT_LT(s.p.linear_momentum().norm(), 1e-12 * m * std::sqrt(stored / m));
}
