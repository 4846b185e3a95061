// The LS-DYNA DES contact law used by the paper (eq 10, Table 1): a linear
// spring-dashpot in the normal direction, a Cundall-Strack tangential spring
// with Coulomb friction, compression only. The same law, with its stiffness
// scaled by f_s (eq 9), is the particle-structure penalty law.
#pragma once

#include "particles/particle_storage.h"

#include <algorithm>
#include <cmath>

namespace floe::particles
{
  /// Micro-parameters of the DES law (paper Table 1 names).
  struct DesContactParameters
  {
    double youngs_modulus           = 1.2e9; ///< E (Pa)
    double poissons_ratio           = 0.3;   ///< nu
    double normal_stiffness_coeff   = 0.01;  ///< N_k
    double tangential_to_normal     = 0.29;  ///< S_k / N_k
    double normal_damping           = 0.7;   ///< C_n, fraction of critical
    double tangential_damping       = 0.4;   ///< C_s, fraction of critical
    double friction                 = 0.3;   ///< mu_b (or mu at walls)
    double stiffness_scale          = 1.0;   ///< f_s (eq 9); 1 between particles
  };

  /// What one evaluation returns: the force on the *second* body (j, or the
  /// particle for a wall) and the energy bookkeeping of the step.
  ///
  /// The dashpots' work is booked in two halves (docs/theory.md, "Energy
  /// bookkeeping"). Symplectic Euler changes the kinetic energy by
  /// dt F.(v_old + v_new)/2, so a viscous force F_v takes
  /// -dt F_v.(v_old + v_new)/2 from the motion, not -dt F_v.v_old: with a
  /// strong dashpot (c dt/m = 0.24 for ice on steel, eq 9) booking the old
  /// velocity alone overstates the loss by c dt/(2m) of it. `dissipated`
  /// holds friction and the old-velocity half; the caller adds viscous_on_j
  /// (and its torque) to ParticleStorage::viscous_force/viscous_torque, and
  /// the integrator books the new-velocity half after the step.
  struct ContactResult
  {
    Vec3   force_on_j;      ///< total contact force acting on body j
    Vec3   viscous_on_j;    ///< its dashpot part (normal and, while sticking, tangential)
    double elastic_energy;  ///< normal + tangential spring energy
    double dissipated;      ///< friction work + -dt/2 viscous_on_j.v_rel of this step
  };

  /// Linear DES law. Inline and branch-light: it is called once per pair
  /// per step inside templated loops (no virtual call per pair).
  class DesContactLaw
  {
  public:
    DesContactLaw() = default;
    explicit DesContactLaw(const DesContactParameters &p)
      : par(p)
      , k_factor(p.stiffness_scale * p.normal_stiffness_coeff *
                 p.youngs_modulus / (3.0 * (1.0 - 2.0 * p.poissons_ratio)))
      , tangential_damping_ratio(p.normal_damping > 0.0
                                   ? p.tangential_damping / p.normal_damping *
                                       std::sqrt(p.tangential_to_normal)
                                   : 0.0)
    {}

    /// k_n = f_s N_k E r / (3(1-2nu)) (eq 10 times f_s of eq 9). For two
    /// spheres r is the effective radius 2 r_i r_j/(r_i+r_j), which is r for
    /// equal spheres as in the paper.
    double normal_stiffness(double r_eff) const { return k_factor * r_eff; }
    double tangential_stiffness(double r_eff) const
    {
      return par.tangential_to_normal * normal_stiffness(r_eff);
    }
    const DesContactParameters &parameters() const { return par; }

    /// Evaluate the law for overlap delta > 0 along unit normal n (pointing
    /// from body i to body j), relative velocity of j's contact point with
    /// respect to i's (v_rel), reduced mass m_eff and effective radius. The
    /// tangential spring xi is the pair's history: it is rotated into the
    /// current tangent plane, advanced by v_t dt and limited by Coulomb.
    inline ContactResult evaluate(double delta, const Vec3 &n,
                                  const Vec3 &v_rel, double m_eff,
                                  double r_eff, double dt, Vec3 &xi) const
    {
      const double kn = normal_stiffness(r_eff);
      const double kt = par.tangential_to_normal * kn;
      const double sqrt_mk = std::sqrt(m_eff * kn);
      const double cn = par.normal_damping * 2.0 * sqrt_mk;
      // c_t = C_s 2 sqrt(m k_t) = c_n (C_s/C_n) sqrt(k_t/k_n): one square root
      const double ct = par.normal_damping > 0.0 ? cn * tangential_damping_ratio
                                                 : par.tangential_damping * 2.0 * std::sqrt(m_eff * kt);

      const double vn = v_rel.dot(n); // > 0 when separating
      const Vec3   vt = v_rel - vn * n;

      // Normal: spring pushes j away from i, dashpot opposes vn; the total
      // is never attractive (compression only).
      const double fn_spring = kn * delta;
      double       fn        = fn_spring - cn * vn;
      if (fn < 0.0)
        fn = 0.0;
      // The (clipped) dashpot's force on j: what is left of fn after the spring.
      Vec3   viscous = (fn - fn_spring) * n;
      double diss    = 0.0;

      // Tangential spring history: keep it in the tangent plane with its
      // length (rigid rotation of the contact frame), then add v_t dt.
      const double xi_n = xi.dot(n);
      if (xi_n != 0.0)
        {
          const double len2 = xi.squaredNorm();
          xi -= xi_n * n;
          const double new2 = xi.squaredNorm();
          if (new2 > 0.0)
            xi *= std::sqrt(len2 / new2);
        }
      const Vec3 xi_prev = xi;
      const Vec3 du      = vt * dt; // relative tangential displacement of the step
      xi += du;

      Vec3         ft_spring = -kt * xi;
      Vec3         ft        = ft_spring - ct * vt;
      const double ft_max    = par.friction * fn;
      const double ft2       = ft.squaredNorm();
      if (ft2 > ft_max * ft_max)
        {
          // Sliding: the force is mu fn along the trial direction; the
          // spring is shortened so that it alone carries that force.
          const double ft_len = ft2 > 0.0 ? std::sqrt(ft2) : 1.0;
          ft *= ft_max / ft_len;
          xi = -ft / kt;
          // Friction work of the step: the mean spring force over the step
          // times the slip, du minus the spring's own stretch. (Counting the
          // trial spring's lost energy instead books 1/2 k_t |du|^2 per
          // step that no force ever did: with mu = 0 it "dissipates" energy
          // while no tangential force acts.)
          diss += 0.5 * kt * (xi_prev + xi).dot(du - (xi - xi_prev));
          ft_spring = ft;
        }
      else
        viscous -= ct * vt; // sticking: the tangential dashpot acts

      ContactResult r;
      r.force_on_j     = fn * n + ft;
      r.viscous_on_j   = viscous;
      diss -= 0.5 * dt * viscous.dot(v_rel); // the old-velocity half
      r.elastic_energy = 0.5 * kn * delta * delta +
                         0.5 * ft_spring.squaredNorm() / kt;
      r.dissipated     = diss;
      return r;
    }

  private:
    DesContactParameters par;
    double               k_factor = 0.0;
    double               tangential_damping_ratio = 0.0; ///< (C_s/C_n) sqrt(S_k/N_k)
  };

  /// Effective radius for the DES stiffness of two spheres.
  inline double effective_radius(double ri, double rj)
  {
    return 2.0 * ri * rj / (ri + rj);
  }
} // namespace floe::particles
