#include "particles/critical_time_step.h"

#include <Eigen/Dense>

#include <algorithm>
#include <random>
#include <cmath>
#include <limits>
#include <vector>

namespace floe::particles
{
  namespace
  {
    using Mat3  = Eigen::Matrix3d;
    using Mat12 = Eigen::Matrix<double, 12, 12>;

    inline Mat3 skew(const Vec3 &v)
    {
      Mat3 s;
      s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
      return s;
    }

    /// Bond axis and lever arms of bond b in the current configuration,
    /// split in the ratio of the radii as in BondList::compute.
    struct BondGeometry
    {
      std::uint32_t i, j;
      Vec3          n;
      double        li, lj;
    };
    inline BondGeometry bond_geometry(const ParticleStorage &p, const BondList &bonds,
                                      std::size_t b)
    {
      BondGeometry g;
      g.i = bonds.first(b);
      g.j = bonds.second(b);
      const Vec3   d = p.position[g.j] - p.position[g.i];
      const double L = d.norm();
      g.n  = d / L;
      g.li = L * p.radius[g.i] / (p.radius[g.i] + p.radius[g.j]);
      g.lj = L - g.li;
      return g;
    }

    /// Stiffness (or damping) matrix B^T D B of a two-sphere element with
    /// normal, shear, twist and bending constants, in the unknowns
    /// (u_i, theta_i, u_j, theta_j). Kinematics as in the bond update.
    Mat12 element_matrix(const Vec3 &n, double li, double lj, double kn,
                         double ks, double ktw, double kb)
    {
      const Mat3 P  = Mat3::Identity() - n * n.transpose();
      const Mat3 N  = skew(n);
      Eigen::Matrix<double, 8, 12> B = Eigen::Matrix<double, 8, 12>::Zero();
      // normal stretch
      B.block<1, 3>(0, 0) = -n.transpose();
      B.block<1, 3>(0, 6) = n.transpose();
      // shear at the contact point: P(u_j-u_i) + li n x theta_i ... (theta x n = -N theta)
      B.block<3, 3>(1, 0) = -P;
      B.block<3, 3>(1, 3) = li * N;
      B.block<3, 3>(1, 6) = P;
      B.block<3, 3>(1, 9) = lj * N;
      // twist and bending
      B.block<1, 3>(4, 3) = -n.transpose();
      B.block<1, 3>(4, 9) = n.transpose();
      B.block<3, 3>(5, 3) = -P;
      B.block<3, 3>(5, 9) = P;
      Eigen::Matrix<double, 8, 1> d;
      d << kn, ks, ks, ks, ktw, kb, kb, kb;
      return B.transpose() * d.asDiagonal() * B;
    }

    /// Per-sphere accumulators of the block Gershgorin bound, already mass
    /// scaled: signed diagonal blocks and summed norms of the others.
    struct Rows
    {
      std::vector<Mat3>   tt, ww, tw;
      std::vector<double> t_off, w_off;
      explicit Rows(std::size_t n)
        : tt(n, Mat3::Zero()), ww(n, Mat3::Zero()), tw(n, Mat3::Zero()),
          t_off(n, 0.0), w_off(n, 0.0)
      {}
      void add(const Mat12 &K, std::size_t i, std::size_t j,
               const ParticleStorage &p)
      {
        const double si[2] = {std::sqrt(p.inv_mass[i]), std::sqrt(p.inv_inertia[i])};
        const double sj[2] = {std::sqrt(p.inv_mass[j]), std::sqrt(p.inv_inertia[j])};
        tt[i] += K.block<3, 3>(0, 0) * si[0] * si[0];
        ww[i] += K.block<3, 3>(3, 3) * si[1] * si[1];
        tw[i] += K.block<3, 3>(0, 3) * si[0] * si[1];
        tt[j] += K.block<3, 3>(6, 6) * sj[0] * sj[0];
        ww[j] += K.block<3, 3>(9, 9) * sj[1] * sj[1];
        tw[j] += K.block<3, 3>(6, 9) * sj[0] * sj[1];
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b)
            {
              const double nrm = K.block<3, 3>(3 * a, 6 + 3 * b).norm(); // Frobenius >= spectral
              const double ni  = nrm * si[a] * sj[b];
              (a == 0 ? t_off[i] : w_off[i]) += ni;
              (b == 0 ? t_off[j] : w_off[j]) += ni;
            }
      }
      /// Rotation-invariant bound of an element whose direction is unknown
      /// (a future contact or wall): every block by its norm. j < 0: wall.
      void add_any_direction(double kn, double ks, double r, std::size_t i,
                             double mj_inv, double count, const ParticleStorage &p)
      {
        const double mi = p.inv_mass[i], Ii = p.inv_inertia[i];
        const double k  = std::max(kn, ks);
        // diagonal blocks: |k_n nn + k_s P| <= k ; |k_s r^2 P| ; |k_s r N|
        t_off[i] += count * (k * mi + ks * r * std::sqrt(mi * Ii));
        w_off[i] += count * (ks * r * r * Ii + ks * r * std::sqrt(mi * Ii));
        if (mj_inv > 0.0)
          {
            // coupling to the partner (same size, same mass assumed)
            const double Ij = Ii;
            t_off[i] += count * (k * std::sqrt(mi * mj_inv) + ks * r * std::sqrt(mi * Ij));
            w_off[i] += count * (ks * r * std::sqrt(Ii * mj_inv) + ks * r * r * std::sqrt(Ii * Ij));
          }
      }
      double bound(std::size_t i) const
      {
        Eigen::SelfAdjointEigenSolver<Mat3> et(tt[i], Eigen::EigenvaluesOnly);
        Eigen::SelfAdjointEigenSolver<Mat3> ew(ww[i], Eigen::EigenvaluesOnly);
        const double c = tw[i].norm();
        return std::max(et.eigenvalues().maxCoeff() + c + t_off[i],
                        ew.eigenvalues().maxCoeff() + c + w_off[i]);
      }
    };
  } // namespace

  /// Largest eigenvalue of the mass-scaled bond stiffness M^-1/2 K M^-1/2
  /// by Lanczos iteration (matrix-free, the element kinematics of
  /// element_matrix()). Ritz values approach lambda_max from below and the
  /// extreme one converges fast; iterate until it is stationary.
  /// damping = true: the same for the bond dashpots' mass-scaled damping
  /// matrix M^-1/2 C M^-1/2 (same kinematics, dashpot constants for the
  /// spring constants).
  double lanczos_bond_lambda_max(const ParticleStorage &p, const BondList &bonds,
                                 unsigned int max_iterations, bool damping)
  {
    const std::size_t n = p.n_particles(), dofs = 6 * n;
    if (bonds.n_intact() == 0)
      return 0.0;
    std::vector<double> scale(dofs);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c)
        {
          scale[6 * i + c]     = std::sqrt(p.inv_mass[i]);
          scale[6 * i + 3 + c] = std::sqrt(p.inv_inertia[i]);
        }
    auto apply = [&](const std::vector<double> &x, std::vector<double> &y) {
      std::fill(y.begin(), y.end(), 0.0);
      for (std::size_t b = 0; b < bonds.n_bonds(); ++b)
        {
          if (!bonds.intact(b))
            continue;
          const BondGeometry g = bond_geometry(p, bonds, b);
          const std::uint32_t i = g.i, j = g.j;
          const Vec3 &nn = g.n;
          const double li = g.li, lj = g.lj;
          auto u = [&](std::size_t k, int off) {
            return Vec3(x[6 * k + off] * scale[6 * k + off], x[6 * k + off + 1] * scale[6 * k + off + 1],
                        x[6 * k + off + 2] * scale[6 * k + off + 2]);
          };
          const Vec3 du = u(j, 0) - u(i, 0), ti = u(i, 3), tj = u(j, 3), dt = tj - ti;
          const double en = nn.dot(du);
          Vec3 es = du - nn.dot(du) * nn + nn.cross(li * ti + lj * tj);
          const double et = nn.dot(dt);
          const Vec3 eb = dt - nn.dot(dt) * nn;
          // generalised forces D e
          const double kn = damping ? bonds.c_normal(b) : bonds.kn(b);
          const double ks = damping ? bonds.c_shear(b) : bonds.ks(b);
          const double kt = damping ? bonds.c_twist(b) : bonds.k_twist(b);
          const double kb = damping ? bonds.c_bend(b) : bonds.k_bend(b);
          const double fn = kn * en, ft = kt * et;
          const Vec3 fs = ks * es, fb = kb * eb;
          // y += B^T f
          const Vec3 fu = fn * nn + fs; // on u_j (+), u_i (-)
          const Vec3 fti = -li * nn.cross(fs) - ft * nn - fb;
          const Vec3 ftj = -lj * nn.cross(fs) + ft * nn + fb;
          for (int c = 0; c < 3; ++c)
            {
              y[6 * i + c] -= fu[c];
              y[6 * j + c] += fu[c];
              y[6 * i + 3 + c] += fti[c];
              y[6 * j + 3 + c] += ftj[c];
            }
        }
      for (std::size_t k = 0; k < dofs; ++k)
        y[k] *= scale[k];
    };
    std::vector<double> v(dofs), v_prev(dofs, 0.0), w(dofs);
    std::mt19937_64 rng(12345); // fixed seed: the same estimate every run
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    double norm = 0.0;
    for (auto &e : v)
      {
        e = uni(rng);
        norm += e * e;
      }
    for (auto &e : v)
      e /= std::sqrt(norm);
    std::vector<double> alpha, beta;
    double lambda = 0.0, last = -1.0, b_prev = 0.0;
    for (unsigned int it = 0; it < max_iterations; ++it)
      {
        apply(v, w);
        double a = 0.0;
        for (std::size_t k = 0; k < dofs; ++k)
          a += w[k] * v[k];
        double bn = 0.0;
        for (std::size_t k = 0; k < dofs; ++k)
          {
            w[k] -= a * v[k] + b_prev * v_prev[k];
            bn += w[k] * w[k];
          }
        bn = std::sqrt(bn);
        alpha.push_back(a);
        Eigen::VectorXd diag = Eigen::Map<Eigen::VectorXd>(alpha.data(), alpha.size());
        Eigen::VectorXd sub(alpha.size() > 1 ? alpha.size() - 1 : 0);
        for (std::size_t k = 0; k + 1 < alpha.size(); ++k)
          sub[k] = beta[k];
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
        es.computeFromTridiagonal(diag, sub, Eigen::EigenvaluesOnly);
        lambda = es.eigenvalues().maxCoeff();
        if (it > 20 && std::abs(lambda - last) <= 1e-9 * lambda)
          break;
        last = lambda;
        if (bn <= 1e-14 * std::abs(lambda))
          break; // invariant subspace: exact
        beta.push_back(bn);
        b_prev = bn;
        v_prev.swap(v);
        for (std::size_t k = 0; k < dofs; ++k)
          v[k] = w[k] / bn;
      }
    return lambda;
  }

  TimeStepEstimate critical_time_step(const ParticleStorage &p,
                                      const BondList        &bonds,
                                      const TimeStepInputs  &in)
  {
    const std::size_t n = p.n_particles();
    TimeStepEstimate  est;
    if (n == 0)
      return est;
    // Bonds: Gershgorin bound (rigorous) and Lanczos value (exact top
    // eigenvalue). Contacts and walls, whose directions are not known in
    // advance, get a direction-independent Gershgorin bound; by Weyl's
    // inequality the two parts add.
    Rows bond_rows(n), extra(n), damp(n), bond_damp(n);
    std::vector<int> n_bonds(n, 0);
    double k_max = 0.0, m_min = p.mass(0);
    for (std::size_t i = 0; i < n; ++i)
      m_min = std::min(m_min, p.mass(i));

    for (std::size_t b = 0; b < bonds.n_bonds(); ++b)
      {
        if (!bonds.intact(b))
          continue;
        const BondGeometry g = bond_geometry(p, bonds, b);
        const std::uint32_t i = g.i, j = g.j;
        bond_rows.add(element_matrix(g.n, g.li, g.lj, bonds.kn(b), bonds.ks(b),
                                     bonds.k_twist(b), bonds.k_bend(b)), i, j, p);
        if (bonds.damped()) // the bond dashpots share the springs' kinematics
          bond_damp.add(element_matrix(g.n, g.li, g.lj, bonds.c_normal(b), bonds.c_shear(b),
                                       bonds.c_twist(b), bonds.c_bend(b)), i, j, p);
        ++n_bonds[i];
        ++n_bonds[j];
        k_max = std::max(k_max, bonds.kn(b));
      }
    double bonds_bound = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (n_bonds[i] > 0)
        bonds_bound = std::max(bonds_bound, bond_rows.bound(i));

    for (std::size_t i = 0; i < n; ++i)
      {
        const double r = p.radius[i], m = p.mass(i);
        if (in.particle_law)
          {
            const double free_slots = std::max(0, in.max_contacts - n_bonds[i]);
            const DesContactLaw &law = *in.particle_law;
            const double kn = law.normal_stiffness(r), ks = law.tangential_stiffness(r);
            extra.add_any_direction(kn, ks, r, i, p.inv_mass[i], free_slots, p);
            const double m_eff = 0.5 * m;
            const double cn = law.parameters().normal_damping * 2 * std::sqrt(m_eff * kn);
            const double ct = law.parameters().tangential_damping * 2 * std::sqrt(m_eff * ks);
            damp.add_any_direction(cn, ct, r, i, p.inv_mass[i], free_slots, p);
            k_max = std::max(k_max, kn);
          }
        if (in.wall_law)
          {
            const DesContactLaw &law = *in.wall_law;
            const double kn = law.normal_stiffness(r), ks = law.tangential_stiffness(r);
            extra.add_any_direction(kn, ks, r, i, 0.0, in.simultaneous_walls, p);
            const double cn = law.parameters().normal_damping * 2 * std::sqrt(m * kn);
            const double ct = law.parameters().tangential_damping * 2 * std::sqrt(m * ks);
            damp.add_any_direction(cn, ct, r, i, 0.0, in.simultaneous_walls, p);
            k_max = std::max(k_max, kn);
          }
      }
    double extra_bound = 0.0, gamma = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      {
        extra_bound = std::max(extra_bound, extra.bound(i));
        gamma       = std::max(gamma, damp.bound(i));
      }
    const double bonds_lanczos = lanczos_bond_lambda_max(p, bonds, in.lanczos_iterations, false);
    // The bond dashpots: their exact top eigenvalue (Lanczos), never above
    // their Gershgorin bound, added to the contacts' by Weyl. Pairing the
    // top damping rate with the top frequency is the worst case when the
    // two matrices share their modes (proportional damping); the Gershgorin
    // pair in critical_bound stays rigorous.
    double gamma_bound = gamma;
    if (bonds.damped())
      {
        double bond_gamma_bound = 0.0;
        for (std::size_t i = 0; i < n; ++i)
          if (n_bonds[i] > 0)
            bond_gamma_bound = std::max(bond_gamma_bound, bond_damp.bound(i));
        const double bond_gamma =
          std::min(lanczos_bond_lambda_max(p, bonds, in.lanczos_iterations, true), bond_gamma_bound);
        gamma_bound = gamma + bond_gamma_bound;
        gamma += bond_gamma;
      }
    // Never trust the Lanczos value above the rigorous bound.
    const double lambda       = std::min(bonds_lanczos, bonds_bound) + extra_bound;
    const double lambda_bound = bonds_bound + extra_bound;
    if (lambda <= 0.0)
      {
        est.critical = est.critical_bound = std::numeric_limits<double>::infinity();
        est.limited_by = "nothing";
        return est;
      }
    auto limit = [](double L, double G) {
      return 2.0 / L * (std::sqrt(L + 0.25 * G * G) - 0.5 * G);
    };
    est.omega_max      = std::sqrt(lambda);
    est.damping_rate   = gamma;
    est.critical       = limit(lambda, gamma);
    est.critical_bound = limit(lambda_bound, gamma_bound);
    est.single_spring  = k_max > 0 ? std::sqrt(m_min / k_max) : 0.0;
    est.limited_by     = bonds_lanczos >= extra_bound ? "bonds" : (in.wall_law ? "walls" : "contacts");
    return est;
  }
} // namespace floe::particles
