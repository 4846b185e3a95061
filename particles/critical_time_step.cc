#include "particles/critical_time_step.h"

#include <Eigen/Dense>

#include <algorithm>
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

  TimeStepEstimate critical_time_step(const ParticleStorage &p,
                                      const BondList        &bonds,
                                      const TimeStepInputs  &in)
  {
    const std::size_t n = p.n_particles();
    TimeStepEstimate  est;
    if (n == 0)
      return est;
    Rows stiff(n), damp(n);
    std::vector<int> n_bonds(n, 0);
    double k_max = 0.0, m_min = p.mass(0);
    for (std::size_t i = 0; i < n; ++i)
      m_min = std::min(m_min, p.mass(i));

    for (std::size_t b = 0; b < bonds.n_bonds(); ++b)
      {
        if (!bonds.intact(b))
          continue;
        const std::uint32_t i = bonds.first(b), j = bonds.second(b);
        const Vec3   d  = p.position[j] - p.position[i];
        const double L  = d.norm();
        const double li = L * p.radius[i] / (p.radius[i] + p.radius[j]);
        stiff.add(element_matrix(d / L, li, L - li, bonds.kn(b), bonds.ks(b),
                                 bonds.k_twist(b), bonds.k_bend(b)), i, j, p);
        ++n_bonds[i];
        ++n_bonds[j];
        k_max = std::max(k_max, bonds.kn(b));
      }
    double lambda_bonds = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      lambda_bonds = std::max(lambda_bonds, stiff.bound(i));

    for (std::size_t i = 0; i < n; ++i)
      {
        const double r = p.radius[i], m = p.mass(i);
        if (in.particle_law)
          {
            const double free_slots = std::max(0, in.max_contacts - n_bonds[i]);
            const DesContactLaw &law = *in.particle_law;
            const double kn = law.normal_stiffness(r), ks = law.tangential_stiffness(r);
            stiff.add_any_direction(kn, ks, r, i, p.inv_mass[i], free_slots, p);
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
            stiff.add_any_direction(kn, ks, r, i, 0.0, in.simultaneous_walls, p);
            const double cn = law.parameters().normal_damping * 2 * std::sqrt(m * kn);
            const double ct = law.parameters().tangential_damping * 2 * std::sqrt(m * ks);
            damp.add_any_direction(cn, ct, r, i, 0.0, in.simultaneous_walls, p);
            k_max = std::max(k_max, kn);
          }
      }
    double lambda = 0.0, gamma = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      {
        lambda = std::max(lambda, stiff.bound(i));
        gamma  = std::max(gamma, damp.bound(i));
      }
    if (lambda <= 0.0)
      {
        est.critical   = std::numeric_limits<double>::infinity();
        est.limited_by = "nothing";
        return est;
      }
    est.omega_max     = std::sqrt(lambda);
    est.damping_rate  = gamma;
    est.critical      = 2.0 / lambda * (std::sqrt(lambda + 0.25 * gamma * gamma) - 0.5 * gamma);
    est.single_spring = k_max > 0 ? std::sqrt(m_min / k_max) : 0.0;
    est.limited_by    = lambda_bonds >= 0.5 * lambda ? "bonds" : (in.wall_law ? "walls" : "contacts");
    return est;
  }
} // namespace floe::particles
