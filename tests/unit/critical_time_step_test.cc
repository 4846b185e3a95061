// The critical time step estimate against exact stability limits.
//
// Symplectic Euler on m x'' = -k x is stable for dt < 2/omega; for a
// linear system the limit is 2/omega_max, omega_max its highest natural
// frequency. Exact references:
//  - two bonded equal spheres: omega_max in closed form (below);
//  - a small bonded lattice: omega_max from a dense eigen-decomposition of
//    the mass-scaled stiffness K, K measured column by column from the
//    bond law itself (a unit velocity of one degree of freedom for one
//    step of length eps gives the force increment -K e_j eps);
//  - a sphere on a wall: the damped symplectic Euler limit, solved below.
// The estimate must never exceed the exact limit (it is the step floe
// refuses to go above), running at 0.9 x the estimate must stay bounded,
// and running just above the exact limit must blow up (which shows that
// the exact value is what the integrator really sees).
#include "test_support.h"

#include "particles/critical_time_step.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
  using namespace floe;
  using floe::test::pi;
  using particles::Vec3;

  constexpr double unbreakable = 1e30;
  constexpr double measurement_step = 1e-9; ///< eps of the measured matrices (s)

  particles::BondParameters strong_bond(double z, double p_r = 1.0)
  {
    particles::BondParameters b;
    b.stiffness_ratio    = z;
    b.radius_coefficient = p_r;
    b.normal_strength = b.shear_strength = unbreakable;
    return b;
  }

  /// Energy-like norm of the motion: kinetic + bond strain.
  double energy(const test::Scene &s)
  {
    return s.p.kinetic_energy() + s.bonds.total_strain_energy();
  }

  /// Run n steps from random small velocities; return max energy over the
  /// first and the second half (relative to the initial energy), or +inf if
  /// the motion became non-finite.
  std::pair<double, double> run_energy(test::Scene &s, int n, unsigned seed)
  {
    test::Random rnd(seed);
    for (std::size_t i = 0; i < s.p.n_particles(); ++i)
      {
        s.p.velocity[i]         = rnd.vector(1e-3);
        s.p.angular_velocity[i] = rnd.vector(0.1);
      }
    const double e0 = energy(s);
    double first = 0, second = 0;
    for (int k = 0; k < n; ++k)
      {
        s.step();
        const double e = energy(s) / e0;
        if (!std::isfinite(e))
          return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
        (k < n / 2 ? first : second) = std::max(k < n / 2 ? first : second, e);
      }
    return {first, second};
  }

  // Two equal spheres (mass m, I = 2/5 m r^2, paper eq 4) bonded along x,
  // lever arms r. With w = u_j - u_i, S = theta_i + theta_j, Dth = theta_j -
  // theta_i the energy separates into
  //   axial    1/2 p_n w_x^2,           mass m/2          -> omega^2 = 2 p_n/m
  //   shear    1/2 p_s (w_y - r S_z)^2, masses m/2, I/2   -> omega^2 = p_s (2/m + 2 r^2/I)
  //   bending  1/2 k_b Dth_z^2,         inertia I/2       -> omega^2 = 2 k_b/I
  //   twist    1/2 k_t Dth_x^2,         inertia I/2       -> omega^2 = 2 k_t/I
  // (y and z alike), with p_n = b_c A/L (eq 15), p_s = z p_n (eq 16),
  // k_b = p_n I_b/A, k_t = p_s J/A, A = pi R^2, I_b = pi R^4/4, J = 2 I_b.
  // For z = 0.3 the shear-rotation mode (7 p_s/m = 2.1 p_n/m) is the
  // highest; for z = 0.2 the axial one (2 p_n/m).
  double two_sphere_omega_max(double r, double m, const particles::BondParameters &b)
  {
    const double R = b.radius_coefficient * r, A = pi * R * R, Ib = pi * std::pow(R, 4) / 4;
    const double pn = b.bond_modulus * A / (2 * r), ps = b.stiffness_ratio * pn;
    const double kb = pn * Ib / A, kt = ps * 2 * Ib / A, I = 0.4 * m * r * r;
    const double w2 = std::max({2 * pn / m, ps * (2 / m + 2 * r * r / I), 2 * kb / I, 2 * kt / I});
    return std::sqrt(w2);
  }

  void two_spheres(test::Scene &s, double r, const particles::BondParameters &b)
  {
    const Vec3 n = Vec3(1, 2, 2) / 3.0; // any orientation
    s.p.add(Vec3::Zero(), r, test::sphere_mass(900, r));
    s.p.add(2 * r * n, r, test::sphere_mass(900, r));
    s.bonds.add(s.p, 0, 1, b);
    s.use_bonds = true;
    s.finalize(0.0);
  }

  TEST(CriticalTimeStep, TwoBondedSpheresNeverAboveExactLimit)
  {
    const double r = 0.01, m = test::sphere_mass(900, r);
    for (double z : {0.3, 0.2, 0.6})
      for (double p_r : {1.0, 0.5})
        {
          const particles::BondParameters b = strong_bond(z, p_r);
          test::Scene s;
          two_spheres(s, r, b);
          const double exact = 2.0 / two_sphere_omega_max(r, m, b);
          // The brief's simpler reference, the axial spring alone:
          // 2/sqrt(p_n/mu), mu = m/2, is never below the true limit.
          const double pn    = b.bond_modulus * pi * std::pow(p_r * r, 2) / (2 * r);
          const double axial = 2.0 / std::sqrt(pn / (0.5 * m));
          const particles::TimeStepEstimate est = particles::critical_time_step(s.p, s.bonds, {});
          test::report("two spheres: estimate / exact, z " + std::to_string(z) + " p_r " +
                         std::to_string(p_r),
                       est.critical, exact);
          test::report("two spheres: Gershgorin bound / exact", est.critical_bound, exact);
          EXPECT_LE(exact, axial * (1 + 1e-12));
          // Lanczos converges to the top eigenvalue from below, so its step
          // approaches the exact one from above: allow its stopping
          // tolerance (1e-9 on lambda), no more.
          EXPECT_LE(est.critical, exact * (1 + 1e-6));
          EXPECT_LE(est.critical_bound, exact * (1 + 1e-12));
          EXPECT_GT(est.critical_bound, 0.0);
        }
  }

  TEST(CriticalTimeStep, TwoBondedSpheresStableBelowUnstableAbove)
  {
    const double r = 0.01, m = test::sphere_mass(900, r);
    for (double z : {0.3, 0.2})
      {
        const particles::BondParameters b = strong_bond(z);
        const double exact = 2.0 / two_sphere_omega_max(r, m, b);
        {
          test::Scene s;
          two_spheres(s, r, b);
          s.dt = 0.9 * particles::critical_time_step(s.p, s.bonds, {}).critical;
          const auto [first, second] = run_energy(s, 20000, 3);
          test::report("two spheres at 0.9 x estimate: max energy / E0", std::max(first, second), 0.0);
          // Bounded: for omega dt <= 1.8 symplectic Euler keeps every mode's
          // energy within (1 + h/2)/(1 - h/2) = 14 of its start, and the
          // second half of the run reaches no higher than the first.
          EXPECT_LT(std::max(first, second), 14.0);
          EXPECT_LT(second, 1.05 * first);
        }
        {
          test::Scene s;
          two_spheres(s, r, b);
          s.dt = 1.02 * exact;
          const auto [first, second] = run_energy(s, 2000, 3);
          EXPECT_GT(second, 1e6) << "stable above the analytic limit: the analytic omega_max is wrong";
        }
      }
  }

  /// Mass-scaled response M^-1/2 R M^-1/2 of the bond law (BondList::compute)
  /// to a unit velocity of one degree of freedom at a time over one step of
  /// length eps: the force is -K e_j eps - C e_j (K the stiffness, C the
  /// dashpots), and R = -force / (per_eps ? eps : 1).
  Eigen::MatrixXd measured_response(const particles::ParticleStorage &p0,
                                    const particles::BondParameters &b, bool per_eps)
  {
    const std::size_t n = p0.n_particles(), dofs = 6 * n;
    Eigen::MatrixXd R(dofs, dofs);
    Eigen::VectorXd scale(dofs);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d)
        {
          scale[6 * i + d]     = 1.0 / std::sqrt(p0.mass(i));
          scale[6 * i + 3 + d] = 1.0 / std::sqrt(p0.inertia(i));
        }
    const double eps = measurement_step, divide = per_eps ? eps : 1.0;
    for (std::size_t col = 0; col < dofs; ++col)
      {
        particles::ParticleStorage p = p0;
        particles::BondList        bonds;
        particles::bond_touching_pairs(p, bonds, b, 0);
        bonds.finalize(n);
        for (std::size_t i = 0; i < n; ++i)
          {
            p.velocity[i].setZero();
            p.angular_velocity[i].setZero();
          }
        const std::size_t i = col / 6, c = col % 6;
        (c < 3 ? p.velocity[i][c] : p.angular_velocity[i][c - 3]) = 1.0;
        p.clear_forces();
        bonds.compute(p, eps, 0.0, nullptr);
        for (std::size_t k = 0; k < n; ++k)
          for (int d = 0; d < 3; ++d)
            {
              R(6 * k + d, col)     = -p.force[k][d] / divide;
              R(6 * k + 3 + d, col) = -p.torque[k][d] / divide;
            }
      }
    return scale.asDiagonal() * R * scale.asDiagonal();
  }

  /// Dense mass-scaled stiffness M^-1/2 K M^-1/2 of the (undamped) bonded
  /// system: the bond increments are linear in v dt, so a unit velocity over
  /// a step eps gives exactly -K e_j eps.
  Eigen::MatrixXd measured_stiffness(const particles::ParticleStorage &p0,
                                     const particles::BondParameters &b)
  {
    return measured_response(p0, b, true);
  }

  TEST(CriticalTimeStep, SmallLatticeNeverAboveExactLimit)
  {
    const double D = 0.02;
    for (double z : {0.3, 0.5})
      {
        test::Scene s;
        particles::HcpBox box;
        box.upper    = Vec3(0.1, 0.08, 0.08); // ~130 spheres, ~800 dofs
        box.diameter = D;
        particles::add_hcp_particles(s.p, box, 900.0, 0.0);
        const particles::BondParameters b = strong_bond(z);
        particles::bond_touching_pairs(s.p, s.bonds, b, 0);
        s.use_bonds = true;
        s.finalize(0.0);
        ASSERT_GT(s.p.n_particles(), 20u);

        const Eigen::MatrixXd K = measured_stiffness(s.p, b);
        // A conservative bond law has a symmetric stiffness.
        EXPECT_LE((K - K.transpose()).norm(), 1e-9 * K.norm());
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (K + K.transpose()),
                                                          Eigen::EigenvaluesOnly);
        EXPECT_GT(es.eigenvalues().minCoeff(), -1e-9 * es.eigenvalues().maxCoeff());
        const double exact = 2.0 / std::sqrt(es.eigenvalues().maxCoeff());

        const particles::TimeStepEstimate est = particles::critical_time_step(s.p, s.bonds, {});
        test::report("lattice: estimate / exact, z " + std::to_string(z), est.critical, exact);
        test::report("lattice: Gershgorin bound / exact", est.critical_bound, exact);
        EXPECT_LE(est.critical, exact * (1 + 1e-6));
        EXPECT_LE(est.critical_bound, exact * (1 + 1e-12));

        // Adding contacts and walls only adds stiffness: the limit drops.
        particles::DesContactLaw law{particles::DesContactParameters{}};
        particles::DesContactParameters wp;
        wp.stiffness_scale = 152.38;
        particles::DesContactLaw wall{wp};
        particles::TimeStepInputs in;
        in.particle_law = &law;
        in.wall_law     = &wall;
        const particles::TimeStepEstimate all = particles::critical_time_step(s.p, s.bonds, in);
        EXPECT_LE(all.critical, est.critical);

        // 0.9 x the estimate is stable; just above the exact limit is not.
        s.dt = 0.9 * est.critical;
        const auto [first, second] = run_energy(s, 4000, 5);
        EXPECT_LT(std::max(first, second), 14.0);
        EXPECT_LT(second, 1.05 * first);
        test::Scene u;
        u.p = s.p;
        particles::bond_touching_pairs(u.p, u.bonds, b, 0);
        u.use_bonds = true;
        u.finalize(0.0);
        u.dt = 1.02 * exact;
        EXPECT_GT(run_energy(u, 3000, 5).second, 1e6);
      }
  }

  /// Mass-scaled damping M^-1/2 C M^-1/2 of damped bonds: the response to a
  /// unit velocity less the springs' share K eps (K of the undamped bonds).
  Eigen::MatrixXd measured_damping(const particles::ParticleStorage &p0,
                                   const particles::BondParameters &b)
  {
    particles::BondParameters undamped = b;
    undamped.normal_damping_ratio = undamped.tangential_damping_ratio = 0.0;
    return measured_response(p0, b, false) - measurement_step * measured_stiffness(p0, undamped);
  }

  /// Spectral radius of one symplectic Euler step of x'' = -K x - C x'
  /// (dashpot on the old velocity): v' = v - h (K x + C v), x' = x + h v'.
  double amplification(const Eigen::MatrixXd &K, const Eigen::MatrixXd &C, double h)
  {
    const Eigen::Index N = K.rows();
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(N, N);
    Eigen::MatrixXd G(2 * N, 2 * N);
    G.topLeftCorner(N, N)     = I - h * h * K; // x' = x + h v'
    G.topRightCorner(N, N)    = h * (I - h * C);
    G.bottomLeftCorner(N, N)  = -h * K;
    G.bottomRightCorner(N, N) = I - h * C;
    Eigen::EigenSolver<Eigen::MatrixXd> es(G, false);
    return es.eigenvalues().cwiseAbs().maxCoeff();
  }

  // Damped bonds (BondParameters::normal_damping_ratio, tangential): the
  // estimate pairs the top damping rate (Lanczos on the mass-scaled C) with
  // the top frequency. The exact limit of a small damped lattice comes from
  // the spectral radius of the step's amplification matrix, by bisection.
  TEST(CriticalTimeStep, DampedLatticeNeverAboveExactLimit)
  {
    const double D = 0.02;
    for (double zeta : {0.1, 0.7})
      {
        SCOPED_TRACE("zeta " + std::to_string(zeta));
        test::Scene s;
        particles::HcpBox box;
        box.upper    = Vec3(0.06, 0.05, 0.05); // ~30 spheres
        box.diameter = D;
        particles::add_hcp_particles(s.p, box, 900.0, 0.0);
        particles::BondParameters b = strong_bond(0.3);
        b.normal_damping_ratio = b.tangential_damping_ratio = zeta;
        particles::bond_touching_pairs(s.p, s.bonds, b, 0);
        s.use_bonds = true;
        s.finalize(0.0);
        ASSERT_GT(s.p.n_particles(), 10u);
        ASSERT_TRUE(s.bonds.damped());

        particles::BondParameters undamped = b;
        undamped.normal_damping_ratio = undamped.tangential_damping_ratio = 0.0;
        Eigen::MatrixXd K = measured_stiffness(s.p, undamped);
        K = 0.5 * (K + K.transpose());
        Eigen::MatrixXd C = measured_damping(s.p, b);
        // A dashpot law has a symmetric, positive semi-definite damping.
        EXPECT_LE((C - C.transpose()).norm(), 1e-6 * C.norm());
        C = 0.5 * (C + C.transpose());
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ec(C, Eigen::EigenvaluesOnly);
        EXPECT_GT(ec.eigenvalues().minCoeff(), -1e-6 * ec.eigenvalues().maxCoeff());

        // Exact limit: the largest h with spectral radius <= 1 (bisection
        // from the undamped limit 2/omega_max, which damping only lowers).
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ek(K, Eigen::EigenvaluesOnly);
        double lo = 0.0, hi = 2.0 / std::sqrt(ek.eigenvalues().maxCoeff());
        for (int it = 0; it < 40; ++it)
          {
            const double h = 0.5 * (lo + hi);
            (amplification(K, C, h) <= 1.0 + 1e-7 ? lo : hi) = h; // rigid modes: |l| = 1 (a Jordan pair, 1e-8 of round-off)
          }
        const double exact = lo;

        const particles::TimeStepEstimate est = particles::critical_time_step(s.p, s.bonds, {});
        test::report("damped lattice: estimate / exact, zeta " + std::to_string(zeta),
                     est.critical, exact);
        test::report("damped lattice: Gershgorin bound / exact", est.critical_bound, exact);
        EXPECT_LE(est.critical, exact * (1 + 1e-6));
        EXPECT_LE(est.critical_bound, exact * (1 + 1e-9));
        // ... and not needlessly small: the step is what a damped run pays.
        EXPECT_GT(est.critical, 0.8 * exact);

        // 0.9 x the estimate is stable (the dashpots take energy), just
        // above the exact limit is not.
        s.dt = 0.9 * est.critical;
        const auto [first, second] = run_energy(s, 4000, 7);
        EXPECT_LT(std::max(first, second), 14.0);
        EXPECT_LT(second, first);
        test::Scene u;
        u.p = s.p;
        particles::bond_touching_pairs(u.p, u.bonds, b, 0);
        u.use_bonds = true;
        u.finalize(0.0);
        u.dt = 1.05 * exact;
        EXPECT_GT(run_energy(u, 3000, 7).second, 1e6);
      }
  }

  // One sphere pressed on a wall: normal spring-dashpot (k_w, C_n) and the
  // tangential spring-dashpot coupled to rolling (k_t, C_s; effective
  // inverse mass 1/m + r^2/I = 3.5/m). Symplectic Euler with the dashpot on
  // the old velocity, v' = v(1 - g h) - w^2 h x, x' = x + h v', has the
  // characteristic polynomial l^2 - (2 - g h - w^2 h^2) l + (1 - g h), stable
  // (Jury) for h < (2/w^2)(sqrt(w^2 + g^2/4) - g/2).
  double damped_limit(double w2, double g)
  {
    return 2.0 / w2 * (std::sqrt(w2 + 0.25 * g * g) - 0.5 * g);
  }

  TEST(CriticalTimeStep, SphereOnWallNeverAboveExactLimit)
  {
    const double r = 0.01, m = test::sphere_mass(900, r);
    particles::DesContactParameters wp; // Table 1 damping, f_s of eq 9
    wp.stiffness_scale = 152.38;
    const particles::DesContactLaw wall(wp);
    test::Scene s;
    s.p.add(Vec3::Zero(), r, m);
    s.finalize(0.0);
    particles::TimeStepInputs in;
    in.wall_law           = &wall;
    in.simultaneous_walls = 1;
    const particles::TimeStepEstimate est = particles::critical_time_step(s.p, s.bonds, in);

    const double kn = wall.normal_stiffness(r), kt = wall.tangential_stiffness(r);
    const double w2n = kn / m, gn = wp.normal_damping * 2 * std::sqrt(m * kn) / m;
    const double inv_eff = 1 / m + r * r / (0.4 * m * r * r);
    const double w2t = kt * inv_eff, gt = wp.tangential_damping * 2 * std::sqrt(m * kt) * inv_eff;
    const double exact = std::min(damped_limit(w2n, gn), damped_limit(w2t, gt));
    test::report("sphere on wall: estimate / exact", est.critical, exact);
    EXPECT_LE(est.critical, exact);
    EXPECT_GT(est.critical, 0.0);
  }
} // namespace
