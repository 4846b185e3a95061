// Parallel bonds (Potyondy & Cundall 2004; paper eqs 13-16). A bond is a
// cylinder of radius R = p_r r between two sphere centres carrying a normal
// force, a shear force, a twisting and a bending moment, each accumulated
// incrementally from the relative motion of the two spheres. It breaks in
// tension or in shear; a broken bond hands its pair to ordinary contact.
#pragma once

#include "particles/particle_storage.h"
#include "particles/state_archive.h"

#include <cstdint>
#include <string>
#include <vector>

namespace floe::particles
{
  enum class BondFailureCriterion
  {
    tension_shear, ///< sigma > b_n or tau > b_s
    mohr_coulomb   ///< shear strength b_s + sigma_c tan(phi) under compression
  };

  struct BondParameters
  {
    double bond_modulus       = 755e6;  ///< b_c (Pa), eq 15
    double stiffness_ratio    = 0.3;    ///< z = p_s / p_n, eq 16
    double normal_strength    = 0.94e6; ///< b_n (Pa)
    double shear_strength     = 0.94e6; ///< b_s (Pa)
    double radius_coefficient = 1.0;    ///< p_r
    BondFailureCriterion criterion = BondFailureCriterion::tension_shear;
    double friction_angle     = 0.0;    ///< phi (rad), Mohr-Coulomb only
    /// beta: share of the bending and twisting moments in the failure
    /// stresses (Potyondy's moment-contribution factor, 0..1; 1 = eqs of
    /// DESIGN.md). The moments still act on the particles in full.
    double moment_contribution = 1.0;
    /// Dashpots in parallel with the bond's springs, as fractions of the
    /// critical damping of each spring on the pair's effective mass (or
    /// moment of inertia): c = 2 zeta sqrt(m_eff k). Normal: the normal
    /// spring and the bending spring; tangential: the shear and twisting
    /// springs. They act while the bond is intact and never break it (the
    /// failure stresses are the springs'), as the dashpots of LAMMPS's BPM
    /// bonds (gamma_n, gamma_s, gamma_r, gamma_t) do. 0: an undamped bond.
    double normal_damping_ratio     = 0.0;
    double tangential_damping_ratio = 0.0;
  };

  enum class BreakMode : std::uint8_t
  {
    tension = 1,
    shear   = 2
  };

  /// One logged bond failure.
  struct BreakEvent
  {
    double        time;
    std::uint32_t bond, i, j;
    Vec3          position; ///< bond centre at failure
    BreakMode     mode;
    double        sigma, tau; ///< stresses at failure (Pa)
  };

  class BondList
  {
  public:
    /// Add a stress-free bond between i and j at the current configuration.
    std::uint32_t add(const ParticleStorage &p, std::uint32_t i,
                      std::uint32_t j, const BondParameters &par);

    /// Build the per-particle incidence lists; call after the last add().
    void finalize(std::size_t n_particles);

    /// Update every intact bond from the motion of the step, test failure
    /// and store the bond forces; then add them to the particles. Failures
    /// are appended to the event log with time t. If energy is non-null the
    /// bond strain energy after the update is stored there. With dashpots
    /// (BondParameters::normal_damping_ratio, tangential_damping_ratio)
    /// their force and torque also go to ParticleStorage::viscous_force /
    /// viscous_torque, and the old-velocity half of their work over the step,
    /// dt/2 (F_v.v_rel + M_v.omega_rel), is added to *damping_dissipated if
    /// non-null (the integrator books the new-velocity half, as for the
    /// contact dashpots: ContactResult::viscous_on_j).
    void compute(ParticleStorage &p, double dt, double t, double *energy,
                 double *damping_dissipated = nullptr);
    /// True when some bond has a dashpot.
    bool damped() const { return damped_; }

    std::size_t n_bonds() const { return i_.size(); }
    std::size_t n_intact() const { return n_bonds() - n_broken_; }
    std::size_t n_broken(BreakMode m) const
    {
      return m == BreakMode::tension ? n_broken_tension_ : n_broken_shear_;
    }
    bool intact(std::size_t b) const { return intact_[b] != 0; }
    std::uint32_t first(std::size_t b) const { return i_[b]; }
    std::uint32_t second(std::size_t b) const { return j_[b]; }
    /// Largest normal stiffness p_n (for the time step).
    double max_normal_stiffness() const;

    /// Tensile (sigma) and shear (tau) stresses of bond b, eq. in DESIGN.md.
    double sigma(std::size_t b) const;
    double tau(std::size_t b) const;

    /// Stiffnesses of bond b: normal, shear, twist, bending.
    double kn(std::size_t b) const { return kn_[b]; }
    double ks(std::size_t b) const { return ks_[b]; }
    double k_twist(std::size_t b) const { return kt_[b]; }
    double k_bend(std::size_t b) const { return kb_[b]; }
    /// Dashpot constants of bond b: normal, shear (N s/m), twist, bending
    /// (N m s/rad); zero for an undamped bond.
    double c_normal(std::size_t b) const { return cn_[b]; }
    double c_shear(std::size_t b) const { return cs_[b]; }
    double c_twist(std::size_t b) const { return ct_[b]; }
    double c_bend(std::size_t b) const { return cb_[b]; }

    /// Bonds incident on particle i: the entries of incident() in
    /// [incident_begin(i), incident_begin(i+1)) are bond indices.
    std::uint32_t incident_begin(std::size_t i) const { return incident_start_[i]; }
    std::uint32_t incident(std::size_t k) const { return incident_[k]; }

    /// Intact-bond count per particle (output) and largest sigma/b_n ratio.
    void intact_count(std::vector<int> &count) const;
    void max_stress_ratio(std::vector<double> &ratio) const;

    /// Accumulated state (for checkpoints and tests).
    double normal_force(std::size_t b) const { return fn_[b]; }
    const Vec3 &shear_force(std::size_t b) const { return fs_[b]; }

    /// Strain energy of all intact bonds: F^2/2k of the four springs.
    double total_strain_energy() const;
    double strain_energy(std::size_t b) const;

    const std::vector<BreakEvent> &events() const { return events_; }
    double released_energy() const { return released_energy_; }

    /// Checkpoint: which bonds are intact, the four accumulated spring
    /// forces of each, the break log and its counters. The constants and
    /// the topology come from the case (the same add() calls); restore
    /// checks the bond count and the pair of every bond.
    void save(StateWriter &w, const std::string &prefix) const;
    void restore(const StateReader &r, const std::string &prefix);

  private:
    bool fails(std::size_t b, double sigma, double tau, BreakMode &mode) const;

    // Topology and constants (per bond).
    std::vector<std::uint32_t> i_, j_;
    std::vector<std::uint8_t>  intact_;
    std::vector<double> kn_, ks_, kt_, kb_;   // p_n, p_s, twist, bending
    std::vector<double> cn_, cs_, ct_, cb_;   // their dashpots (0: undamped)
    bool damped_ = false;
    // Section constants as the step loop uses them (multiplications only):
    // 1/A, R/I, R/J, 1/b_n, and the lever ratio r_i/(r_i+r_j).
    std::vector<double> inv_area_, r_over_i_, r_over_j_, lever_ratio_;
    std::vector<double> bn_, bs_, tan_phi_;
    std::vector<std::uint8_t> mohr_coulomb_;
    // Incremental state: normal force (tension +), shear force on i,
    // twisting moment on i (about n), bending moment on i.
    std::vector<double> fn_, mt_;
    std::vector<Vec3>   fs_, mb_;
    // Per-step results: force on i, torque on i, torque on j.
    std::vector<Vec3> force_i_, torque_i_, torque_j_;
    // Their dashpot shares (written only if damped_), for the integrator's
    // ledger, in single precision: they only book the dashpots' work (a 1e-7
    // relative error on a loss), and a bond-bound step pays for their memory
    // traffic.
    std::vector<Eigen::Vector3f> viscous_i_, viscous_torque_i_, viscous_torque_j_;
    std::vector<std::uint32_t> incident_start_, incident_;
    std::vector<BreakEvent> events_;
    std::size_t n_broken_ = 0, n_broken_tension_ = 0, n_broken_shear_ = 0;
    double released_energy_ = 0.0;
  };
} // namespace floe::particles
