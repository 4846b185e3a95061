// Newton's third law and frame indifference of the pair laws: the same two
// physical spheres built with their indices swapped (storage order A,B or
// B,A) must see the same forces and torques, step after step, to round-off.
// Unequal radii and masses make the lever arms and the reduced mass differ,
// so a term written for "i" that should be for "j" would show.
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
  using namespace floe;
  using particles::Vec3;

  struct Body
  {
    Vec3   x, v, w;
    double r, m;
  };

  struct History
  {
    // Per step: force and torque on A and on B, in physical terms.
    std::vector<Vec3> fa, ta, fb, tb;
    std::size_t       touching_steps = 0;
    bool              bond_intact_at_end = true;
  };

  History run(const Body &a, const Body &b, bool swapped, bool bonded, int n_steps, double dt)
  {
    test::Scene s;
    const Body &first = swapped ? b : a, &second = swapped ? a : b;
    for (const Body *body : {&first, &second})
      {
        const std::size_t i = s.p.add(body->x, body->r, body->m);
        s.p.velocity[i]         = body->v;
        s.p.angular_velocity[i] = body->w;
      }
    particles::DesContactParameters c; // paper Table 1
    s.particle_law = particles::DesContactLaw(c);
    if (bonded)
      {
        particles::BondParameters bp;
        bp.normal_strength = bp.shear_strength = 1e12; // stays intact
        s.bonds.add(s.p, 0, 1, bp);
        s.use_bonds = true;
      }
    else
      s.use_contacts = true;
    s.dt = dt;
    s.finalize(0.2 * std::min(a.r, b.r));

    const std::size_t ia = swapped ? 1 : 0, ib = swapped ? 0 : 1;
    History h;
    for (int k = 0; k < n_steps; ++k)
      {
        s.step(); // the forces of the step stay in p.force after the update
        h.fa.push_back(s.p.force[ia]);
        h.ta.push_back(s.p.torque[ia]);
        h.fb.push_back(s.p.force[ib]);
        h.tb.push_back(s.p.torque[ib]);
        if (s.use_contacts && s.contacts.n_touching() > 0)
          ++h.touching_steps;
      }
    return h;
  }

  /// Largest difference of two histories relative to the largest force and
  /// torque magnitudes seen.
  void compare(const History &h1, const History &h2, double tol_first, double tol_all)
  {
    ASSERT_EQ(h1.fa.size(), h2.fa.size());
    double f_scale = 0, t_scale = 0;
    for (std::size_t k = 0; k < h1.fa.size(); ++k)
      {
        f_scale = std::max({f_scale, h1.fa[k].norm(), h1.fb[k].norm()});
        t_scale = std::max({t_scale, h1.ta[k].norm(), h1.tb[k].norm()});
      }
    ASSERT_GT(f_scale, 0.0);
    ASSERT_GT(t_scale, 0.0);
    double worst_first = 0, worst_all = 0;
    for (std::size_t k = 0; k < h1.fa.size(); ++k)
      {
        // Newton's third law within each ordering.
        EXPECT_LE((h1.fa[k] + h1.fb[k]).norm(), 1e-14 * f_scale) << "step " << k;
        EXPECT_LE((h2.fa[k] + h2.fb[k]).norm(), 1e-14 * f_scale) << "step " << k;
        const double d = std::max({(h1.fa[k] - h2.fa[k]).norm() / f_scale,
                                   (h1.fb[k] - h2.fb[k]).norm() / f_scale,
                                   (h1.ta[k] - h2.ta[k]).norm() / t_scale,
                                   (h1.tb[k] - h2.tb[k]).norm() / t_scale});
        if (k == 0)
          worst_first = d;
        worst_all = std::max(worst_all, d);
      }
    test::report("swap: first-step force difference / scale", worst_first, 0.0);
    test::report("swap: all-steps force difference / scale", worst_all, 0.0);
    EXPECT_LE(worst_first, tol_first);
    EXPECT_LE(worst_all, tol_all);
  }

  // Round-off: the two orderings evaluate the same expressions with the
  // operands exchanged (x_j - x_i negated, the lever arms len r_i/(r_i+r_j)
  // and len - len r_j/(r_i+r_j)), which differ in the last bits: ~1e-16
  // relative per operation. 1e-13 on the first evaluation is a few hundred
  // ulps; over 400 steps the trajectories themselves separate by round-off
  // and the differences may grow to ~1e-11 (a bounded two-body motion,
  // no exponential divergence over this span).
  constexpr double tol_first = 1e-13, tol_all = 1e-10;

  TEST(Swap, BondForcesAndTorquesIndependentOfIndexOrder)
  {
    test::Random rnd(7);
    const double ra = 0.01, rb = 0.013;
    const Vec3   n  = Vec3(1, -2, 2) / 3.0;
    Body a{Vec3(0.02, 0.01, -0.03), rnd.vector(0.01), rnd.vector(1.0), ra,
           test::sphere_mass(900, ra)};
    Body b{a.x + (ra + rb) * n, rnd.vector(0.01), rnd.vector(1.0), rb,
           test::sphere_mass(800, rb)};
    // Bond time step: 0.2 sqrt(m_eff / p_n) is well inside stability.
    const double pn = 755e6 * floe::test::pi * ra * ra / (ra + rb);
    const double dt = 0.2 * std::sqrt(a.m * b.m / (a.m + b.m) / pn);
    const History h1 = run(a, b, false, true, 400, dt);
    const History h2 = run(a, b, true, true, 400, dt);
    compare(h1, h2, tol_first, tol_all);
  }

  TEST(Swap, ContactForcesAndTorquesIndependentOfIndexOrder)
  {
    test::Random rnd(11);
    const double ra = 0.01, rb = 0.016;
    const Vec3   n  = Vec3(2, 3, 6) / 7.0, t = test::perpendicular(n);
    // Overlapping, approaching, sliding past each other and spinning: the
    // normal spring-dashpot, the tangential spring history and Coulomb
    // sliding are all exercised.
    Body a{Vec3(-0.01, 0.02, 0.0), 0.02 * n + 0.1 * t, rnd.vector(5.0), ra,
           test::sphere_mass(900, ra)};
    Body b{a.x + (ra + rb - 2e-5) * n, -0.02 * n - 0.05 * t, rnd.vector(5.0), rb,
           test::sphere_mass(900, rb)};
    const double kn = 1e7 * 2 * ra * rb / (ra + rb); // eq 10, Table 1 values
    const double dt = 0.02 * std::sqrt(a.m * b.m / (a.m + b.m) / kn);
    const History h1 = run(a, b, false, false, 400, dt);
    const History h2 = run(a, b, true, false, 400, dt);
    ASSERT_GT(h1.touching_steps, 100u);
    EXPECT_EQ(h1.touching_steps, h2.touching_steps);
    compare(h1, h2, tol_first, tol_all);
  }
} // namespace
