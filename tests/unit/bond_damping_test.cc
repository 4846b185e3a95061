// Bond dashpots (BondParameters::normal_damping_ratio, tangential_damping_ratio):
// c = 2 zeta sqrt(m_eff k) on each of the bond's four springs. Two free
// spheres joined by one bond and set moving in one pure mode are a damped
// oscillator of the pair's relative coordinate, whose free decay is known:
//   x(t) = A exp(-zeta omega t) cos(omega sqrt(1 - zeta^2) t),
// so successive maxima shrink by exp(-2 pi zeta / sqrt(1 - zeta^2)) and come
// one damped period 2 pi / (omega sqrt(1 - zeta^2)) apart, with
// omega = sqrt(k / m_eff) (normal) or sqrt(k / I_eff) (twist, bending). The
// modes are pure: equal and opposite velocities along the bond (normal),
// equal and opposite spins about it (twist) or about a perpendicular axis
// (bending: the contact points then move together, no shear). Kinetic +
// strain energy + the dashpots' booked work must stay the initial energy
// (the ledger of ContactResult::viscous_on_j, here for bonds).
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
  using namespace floe;
  using floe::test::pi;
  using particles::BondParameters;
  using particles::Vec3;

  enum class Mode
  {
    normal,
    twist,
    bending
  };

  struct Decay
  {
    double zeta_measured = 0.0;  ///< from the log decrement of the maxima
    double period_measured = 0.0; ///< mean time between maxima (s)
    double period_expected = 0.0;
    double omega_dt = 0.0; ///< omega dt of the run
    double worst_energy_error = 0.0; ///< max |E(t) - E0| / E0
    double dissipated_share = 0.0;   ///< dissipated / E0 at the end
    int    n_maxima = 0;
  };

  Decay free_decay(Mode mode, double zeta)
  {
    const double r = 0.01, rho = 900.0;
    const Vec3   n = Vec3(2, -1, 2) / 3.0, t = test::perpendicular(n);
    BondParameters b;
    b.bond_modulus             = 755e6;
    b.stiffness_ratio          = 0.3;
    b.normal_strength          = 1e12; // never breaks
    b.shear_strength           = 1e12;
    b.normal_damping_ratio     = zeta;
    b.tangential_damping_ratio = zeta;
    test::Scene s;
    const double mass = test::sphere_mass(rho, r);
    s.p.add(Vec3::Zero(), r, mass);
    s.p.add(2 * r * n, r, mass);
    s.bonds.add(s.p, 0, 1, b);
    s.use_bonds = true;

    // The mode's stiffness and inertia (eqs 15, 16; bending p_n I/A,
    // twisting p_s J/A; effective mass m/2, moment of inertia (2/5 m r^2)/2).
    const double A = pi * r * r, I = pi * r * r * r * r / 4.0, L = 2 * r;
    const double kn = b.bond_modulus * A / L, ks = b.stiffness_ratio * kn;
    const double m_eff = 0.5 * mass, I_eff = 0.5 * 0.4 * mass * r * r;
    double k = 0.0, inertia = 0.0;
    switch (mode)
      {
        case Mode::normal:
          k = kn, inertia = m_eff;
          break;
        case Mode::twist:
          k = ks / A * 2.0 * I, inertia = I_eff;
          break;
        case Mode::bending:
          k = kn / A * I, inertia = I_eff;
          break;
      }
    const double omega = std::sqrt(k / inertia);
    Decay d;
    d.period_expected = 2 * pi / (omega * std::sqrt(1 - zeta * zeta));
    s.dt = d.period_expected / 2000.0;
    d.omega_dt = omega * s.dt;
    s.finalize(0.0);

    // Initial relative rate: a deformation amplitude near 1e-6 of the
    // bond length (small rotations: the bond frame stays put).
    const double rate = 1e-6 * omega;
    switch (mode)
      {
        case Mode::normal:
          s.p.velocity[0] = -0.5 * rate * L * n;
          s.p.velocity[1] = 0.5 * rate * L * n;
          break;
        case Mode::twist:
          s.p.angular_velocity[0] = -0.5 * rate * n;
          s.p.angular_velocity[1] = 0.5 * rate * n;
          break;
        case Mode::bending:
          s.p.angular_velocity[0] = -0.5 * rate * t;
          s.p.angular_velocity[1] = 0.5 * rate * t;
          break;
      }
    const Vec3 axis = mode == Mode::twist ? n : t;
    const double e0 = 0.5 * inertia * rate * rate * (mode == Mode::normal ? L * L : 1.0);
    double rotation = 0.0; // relative rotation about the mode's axis (twist, bending)

    std::vector<double> x_hist, t_hist;
    std::vector<Vec3>   v_before(2), w_before(2);
    const int n_steps = int(6.0 * d.period_expected / s.dt);
    for (int step = 0; step < n_steps; ++step)
      {
        // The deformation the bond's incremental springs hold after this
        // step's update (eqs 13-14 integrate the velocities of the last
        // drift, so they lead the positions by one step's motion).
        rotation += (s.p.angular_velocity[1] - s.p.angular_velocity[0]).dot(axis) * s.dt;
        for (int i = 0; i < 2; ++i)
          {
            v_before[i] = s.p.velocity[i];
            w_before[i] = s.p.angular_velocity[i];
          }
        s.step(); // bond strain energy at x_n, velocities to n+1/2
        // Leapfrog kinetic energy 1/2 m v_{n-1/2}.v_{n+1/2}: the one that
        // symplectic Euler conserves with the strain energy at x_n.
        double e = s.bond_energy + s.dissipated;
        for (int i = 0; i < 2; ++i)
          e += 0.5 * s.p.mass(i) * s.p.velocity[i].dot(v_before[i]) +
               0.5 * s.p.inertia(i) * s.p.angular_velocity[i].dot(w_before[i]);
        d.worst_energy_error = std::max(d.worst_energy_error, std::abs(e / e0 - 1.0));
        const double x = mode == Mode::normal ? s.bonds.normal_force(0) / kn : rotation;
        x_hist.push_back(x);
        t_hist.push_back(s.time - s.dt);
      }
    d.dissipated_share = s.dissipated / e0;
    // Maxima of x (parabola through the three samples about each).
    std::vector<double> peak_x, peak_t;
    for (std::size_t k = 1; k + 1 < x_hist.size(); ++k)
      if (x_hist[k] > x_hist[k - 1] && x_hist[k] >= x_hist[k + 1] && x_hist[k] > 0.0)
        {
          const double a = x_hist[k - 1], c = x_hist[k], e = x_hist[k + 1];
          const double den = a - 2 * c + e, off = den != 0.0 ? 0.5 * (a - e) / den : 0.0;
          peak_x.push_back(c - 0.25 * (a - e) * off);
          peak_t.push_back(t_hist[k] + off * s.dt);
        }
    d.n_maxima = int(peak_x.size());
    if (d.n_maxima >= 3)
      {
        const int    q     = d.n_maxima - 1;
        const double delta = std::log(peak_x.front() / peak_x.back()) / q; // per period
        d.zeta_measured   = delta / std::sqrt(4 * pi * pi + delta * delta);
        d.period_measured = (peak_t.back() - peak_t.front()) / q;
      }
    return d;
  }

  TEST(BondDamping, EachModeDecaysAtItsDampingRatioAndTheLedgerCloses)
  {
    const struct
    {
      Mode        mode;
      const char *name;
    } modes[] = {{Mode::normal, "normal"}, {Mode::twist, "twist"}, {Mode::bending, "bending"}};
    for (const double zeta : {0.05, 0.2})
      for (const auto &c : modes)
        {
          SCOPED_TRACE(std::string(c.name) + ", zeta " + std::to_string(zeta));
          const Decay d = free_decay(c.mode, zeta);
          ASSERT_GE(d.n_maxima, 3);
          test::report(std::string(c.name) + " zeta", d.zeta_measured, zeta);
          test::report(std::string(c.name) + " damped period", d.period_measured, d.period_expected);
          test::report(std::string(c.name) + " worst energy error", d.worst_energy_error, 0.0);
          // The scheme's error is O(omega dt) = 2 pi / 2000: 2% is far above it.
          EXPECT_NEAR(d.zeta_measured / zeta, 1.0, 0.02);
          EXPECT_NEAR(d.period_measured / d.period_expected, 1.0, 0.01);
          // Six periods at these ratios take most of the energy: the ledger
          // must hold it.
          EXPECT_GT(d.dissipated_share, 1.0 - std::exp(-2 * zeta * 2 * pi * 5));
          // The ledger's residual: the step's dashpot work is booked at its
          // mean velocity, the leapfrog kinetic energy pairs the half steps,
          // which differ by O(2 zeta omega dt) of the energy (measured: 1.0
          // times that at both ratios); twice it is the bound.
          EXPECT_LT(d.worst_energy_error, 2.0 * 2.0 * zeta * d.omega_dt);
        }
  }

  TEST(BondDamping, UndampedBondKeepsItsEnergy)
  {
    const Decay d = free_decay(Mode::normal, 0.0);
    ASSERT_GE(d.n_maxima, 3);
    EXPECT_LT(d.zeta_measured, 1e-4);
    EXPECT_EQ(d.dissipated_share, 0.0);
    EXPECT_LT(d.worst_energy_error, 1e-3);
  }
} // namespace
