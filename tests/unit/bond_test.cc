// Parallel bonds (paper eqs 13-16, Potyondy & Cundall 2004): stiffness and
// strength of one bond between two spheres driven kinematically (infinite
// mass and inertia, constant prescribed velocities, so the bond sees a
// constant, slow deformation rate). Each mode has a closed-form deformation
// at failure:
//   tension   sigma = p_n dl / A = b_n            -> dl    = b_n L / b_c
//   shear     tau   = p_s ds / A = b_s            -> ds    = b_s L / (z b_c)
//   bending   sigma = k_b theta R / I = b_n       -> theta = b_n L / (b_c R)
//   twist     tau   = k_t phi R / J = b_s         -> phi   = b_s L / (z b_c R)
// with p_n = b_c A / L (eq 15, L = r_i + r_j), p_s = z p_n (eq 16), bending
// and twisting stiffnesses p_n I / A and p_s J / A, R = p_r min(r_i, r_j).
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
  using namespace floe;
  using floe::test::pi;
  using particles::BondParameters;
  using particles::BreakMode;
  using particles::Vec3;

  enum class Mode
  {
    tension,
    compression,
    shear,
    bending,
    twist
  };

  struct BondCase
  {
    double ri, rj, p_r;
  };

  BondParameters bond_parameters(double p_r)
  {
    BondParameters b;
    b.bond_modulus       = 755e6; // paper Table 2
    b.stiffness_ratio    = 0.3;
    b.normal_strength    = 0.94e6;
    b.shear_strength     = 0.61e6; // distinct from b_n: the right criterion must fire
    b.radius_coefficient = p_r;
    return b;
  }

  /// Deformation at failure predicted by the strength criterion.
  double expected_deformation(Mode m, const BondCase &c, const BondParameters &b)
  {
    const double L = c.ri + c.rj, R = c.p_r * std::min(c.ri, c.rj);
    switch (m)
      {
        case Mode::tension:
          return b.normal_strength * L / b.bond_modulus;
        case Mode::shear:
          return b.shear_strength * L / (b.stiffness_ratio * b.bond_modulus);
        case Mode::bending:
          return b.normal_strength * L / (b.bond_modulus * R);
        case Mode::twist:
          return b.shear_strength * L / (b.stiffness_ratio * b.bond_modulus * R);
        case Mode::compression:
          return b.normal_strength * L / b.bond_modulus; // the tension value, for scale
      }
    return 0.0;
  }

  struct DriveResult
  {
    bool   broke = false;
    double deformation_at_break = std::numeric_limits<double>::quiet_NaN();
    particles::BreakEvent event{};
    double max_deformation = 0.0;
    double force_check_ratio = 0.0; ///< |F_n| / (p_n |dl|) at half the failure deformation
  };

  /// Drive the pair in mode m at a rate of `fraction` x the failure
  /// deformation per step, up to `limit` x the failure deformation.
  DriveResult drive(Mode m, const BondCase &c, const BondParameters &b,
                    double limit = 2.0, double fraction = 5e-5)
  {
    const Vec3 n = Vec3(2, -1, 2) / 3.0, t = test::perpendicular(n);
    const Vec3 x0(0.3, 0.1, -0.2);
    test::Scene s;
    s.p.add(x0, c.ri, test::sphere_mass(900, c.ri));
    s.p.add(x0 + (c.ri + c.rj) * n, c.rj, test::sphere_mass(900, c.rj));
    test::make_kinematic(s.p, 0);
    test::make_kinematic(s.p, 1);
    s.bonds.add(s.p, 0, 1, b);
    s.use_bonds = true;
    s.dt        = 1e-6;
    s.finalize(0.0);

    const double target = expected_deformation(m, c, b);
    const double rate   = fraction * target / s.dt; // deformation per second
    switch (m)
      {
        case Mode::tension:
          s.p.velocity[0] = -0.5 * rate * n;
          s.p.velocity[1] = 0.5 * rate * n;
          break;
        case Mode::compression:
          s.p.velocity[0] = 0.5 * rate * n;
          s.p.velocity[1] = -0.5 * rate * n;
          break;
        case Mode::shear:
          s.p.velocity[1] = rate * t;
          break;
        case Mode::bending: // opposite spins: the contact points move together
          s.p.angular_velocity[0] = -0.5 * rate * t;
          s.p.angular_velocity[1] = 0.5 * rate * t;
          break;
        case Mode::twist:
          s.p.angular_velocity[0] = -0.5 * rate * n;
          s.p.angular_velocity[1] = 0.5 * rate * n;
          break;
      }
    const double L0 = c.ri + c.rj;
    auto deformation = [&]() {
      const Vec3 d = s.p.position[1] - s.p.position[0];
      switch (m)
        {
          case Mode::tension:
            return d.norm() - L0;
          case Mode::compression:
            return L0 - d.norm();
          case Mode::shear:
            return d.dot(t);
          case Mode::bending:
          case Mode::twist:
            return rate * s.time; // relative rotation of the two spheres
        }
      return 0.0;
    };

    DriveResult r;
    const double kn = b.bond_modulus * pi * std::pow(c.p_r * std::min(c.ri, c.rj), 2) / L0;
    const std::size_t n_steps = std::size_t(limit / fraction);
    bool checked = false;
    for (std::size_t k = 0; k < n_steps; ++k)
      {
        const double def = deformation(); // at the positions the bond sees
        s.step();
        r.max_deformation = std::max(r.max_deformation, def);
        if (!checked && (m == Mode::tension || m == Mode::compression) && def > 0.5 * target)
          {
            // eq 15: F_n = p_n dl; the increment of this step adds rate dt.
            r.force_check_ratio = std::abs(s.bonds.normal_force(0)) / (kn * (def + rate * s.dt));
            checked = true;
          }
        if (!s.bonds.intact(0))
          {
            r.broke                = true;
            r.deformation_at_break = def;
            r.event                = s.bonds.events().front();
            break;
          }
      }
    return r;
  }

  const BondCase cases[] = {{0.01, 0.01, 1.0}, {0.01, 0.01, 0.7}, {0.01, 0.014, 1.0},
                            {0.012, 0.008, 0.5}};

  TEST(Bond, StiffnessesFollowEquations15And16)
  {
    for (const BondCase &c : cases)
      {
        test::Scene s;
        s.p.add(Vec3::Zero(), c.ri, 1.0);
        s.p.add(Vec3(c.ri + c.rj, 0, 0), c.rj, 1.0);
        const BondParameters b = bond_parameters(c.p_r);
        s.bonds.add(s.p, 0, 1, b);
        const double R = c.p_r * std::min(c.ri, c.rj), A = pi * R * R;
        const double pn = b.bond_modulus * A / (c.ri + c.rj);
        EXPECT_NEAR(s.bonds.kn(0) / pn, 1.0, 1e-12);
        EXPECT_NEAR(s.bonds.ks(0) / (b.stiffness_ratio * pn), 1.0, 1e-12);
        EXPECT_NEAR(s.bonds.k_bend(0) / (pn * R * R / 4), 1.0, 1e-12);
        EXPECT_NEAR(s.bonds.k_twist(0) / (b.stiffness_ratio * pn * R * R / 2), 1.0, 1e-12);
        if (c.ri == c.rj)
          {
            // The paper's form of eq 15 for equal spheres: p_n = (pi r/2) p_r^2 b_c.
            EXPECT_NEAR(s.bonds.kn(0) / (pi * c.ri / 2 * c.p_r * c.p_r * b.bond_modulus), 1.0,
                        1e-12);
          }
      }
  }

  TEST(Bond, BreaksInPureTensionAtNormalStrength)
  {
    for (const BondCase &c : cases)
      {
        const BondParameters b = bond_parameters(c.p_r);
        const DriveResult r = drive(Mode::tension, c, b);
        ASSERT_TRUE(r.broke);
        const double dl = expected_deformation(Mode::tension, c, b);
        test::report("tension: elongation at break", r.deformation_at_break, dl);
        test::report("tension: sigma at break / b_n", r.event.sigma, b.normal_strength);
        EXPECT_NEAR(r.deformation_at_break / dl, 1.0, 0.01);
        EXPECT_NEAR(r.event.sigma / b.normal_strength, 1.0, 0.01);
        EXPECT_EQ(r.event.mode, BreakMode::tension);
        EXPECT_NEAR(r.force_check_ratio, 1.0, 1e-3);
        EXPECT_LT(r.event.tau, 0.01 * b.shear_strength);
      }
  }

  TEST(Bond, BreaksInPureShearAtShearStrength)
  {
    for (const BondCase &c : cases)
      {
        const BondParameters b = bond_parameters(c.p_r);
        const DriveResult r = drive(Mode::shear, c, b);
        ASSERT_TRUE(r.broke);
        const double ds = expected_deformation(Mode::shear, c, b);
        test::report("shear: displacement at break", r.deformation_at_break, ds);
        test::report("shear: tau at break / b_s", r.event.tau, b.shear_strength);
        EXPECT_NEAR(r.deformation_at_break / ds, 1.0, 0.01);
        EXPECT_NEAR(r.event.tau / b.shear_strength, 1.0, 0.01);
        EXPECT_EQ(r.event.mode, BreakMode::shear);
        // The shear translation rotates the bond axis by ds/L ~ 3e-3 rad:
        // a second-order stretch only, far below b_n.
        EXPECT_LT(r.event.sigma, 0.05 * b.normal_strength);
      }
  }

  TEST(Bond, BreaksInPureBendingInTension)
  {
    for (const BondCase &c : cases)
      {
        if (c.ri != c.rj)
          continue; // opposite spins give zero shear only for equal lever arms
        const BondParameters b = bond_parameters(c.p_r);
        const DriveResult r = drive(Mode::bending, c, b);
        ASSERT_TRUE(r.broke);
        const double theta = expected_deformation(Mode::bending, c, b);
        test::report("bending: rotation at break", r.deformation_at_break, theta);
        EXPECT_NEAR(r.deformation_at_break / theta, 1.0, 0.01);
        EXPECT_EQ(r.event.mode, BreakMode::tension);
      }
  }

  TEST(Bond, BreaksInPureTwistInShear)
  {
    for (const BondCase &c : cases)
      {
        if (c.ri != c.rj)
          continue;
        const BondParameters b = bond_parameters(c.p_r);
        const DriveResult r = drive(Mode::twist, c, b);
        ASSERT_TRUE(r.broke);
        const double phi = expected_deformation(Mode::twist, c, b);
        test::report("twist: rotation at break", r.deformation_at_break, phi);
        EXPECT_NEAR(r.deformation_at_break / phi, 1.0, 0.01);
        EXPECT_EQ(r.event.mode, BreakMode::shear);
      }
  }

  TEST(Bond, NeverBreaksInPureCompression)
  {
    for (const BondCase &c : cases)
      {
        const BondParameters b = bond_parameters(c.p_r);
        // Squeeze to 50 x the tensile failure strain: sigma = -50 b_n.
        const DriveResult r = drive(Mode::compression, c, b, 50.0, 1e-3);
        EXPECT_FALSE(r.broke);
        EXPECT_GT(r.max_deformation, 49.0 * expected_deformation(Mode::compression, c, b));
        EXPECT_NEAR(r.force_check_ratio, 1.0, 1e-3);
      }
  }

  TEST(Bond, BrokenBondReleasesItsStrainEnergyAndCarriesNoForce)
  {
    const BondCase c{0.01, 0.01, 1.0};
    const BondParameters b = bond_parameters(1.0);
    const Vec3 n = Vec3::UnitX();
    test::Scene s;
    s.p.add(Vec3::Zero(), c.ri, 1.0);
    s.p.add(2 * c.ri * n, c.rj, 1.0);
    test::make_kinematic(s.p, 0);
    test::make_kinematic(s.p, 1);
    s.bonds.add(s.p, 0, 1, b);
    s.use_bonds = true;
    s.dt        = 1e-6;
    s.finalize(0.0);
    const double dl = expected_deformation(Mode::tension, c, b);
    s.p.velocity[1] = 1e-4 * dl / s.dt * n;
    double energy_before = 0.0;
    while (s.bonds.intact(0) && s.time < 1.0)
      {
        energy_before = s.bonds.total_strain_energy();
        s.step();
      }
    ASSERT_FALSE(s.bonds.intact(0));
    // Released energy: (1/2) p_n dl^2 at failure (the stretch of one step more).
    const double pn = b.bond_modulus * pi * c.ri * c.ri / (2 * c.ri);
    EXPECT_NEAR(s.bonds.released_energy() / (0.5 * pn * dl * dl), 1.0, 0.01);
    EXPECT_GE(s.bonds.released_energy(), energy_before);
    EXPECT_EQ(s.bonds.total_strain_energy(), 0.0);
    s.step();
    EXPECT_EQ(s.p.force[0].norm(), 0.0);
    EXPECT_EQ(s.p.force[1].norm(), 0.0);
    EXPECT_EQ(s.bonds.n_intact(), 0u);
    EXPECT_EQ(s.bonds.n_broken(BreakMode::tension), 1u);
  }
} // namespace
