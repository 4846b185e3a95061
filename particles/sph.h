// Weakly compressible SPH of the DS particles and the water (paper §2.1-2.2,
// §3.2). Every node that carries an SPH part is registered here with its
// kind and rest density; the SPH mass is ParticleStorage::mass_sph, so the
// SPH force F_2i and the DEM force F_1i act on one node of mass
// m_DEM + m_SPH (paper eqs 1-4). Central SPH forces exert no moment on the
// node (M_2i = 0 in eq 2).
//
//  - density: continuity (default), drho_i/dt = rho_i sum_j V_j v_ij . grad_i W_ij
//    (the volume form of Colagrossi & Landrini 2003, so that DS parts of
//    rho_SPH = 100 kg/m^3 and water of 1000 kg/m^3 can meet), or summation,
//    rho_i = sum_j m_j W_ij;
//  - momentum: F_i = -sum_j V_i V_j (p_i + p_j) grad_i W_ij
//                    - sum_j m_i m_j Pi_ij grad_i W_ij,
//    Monaghan's artificial viscosity Pi_ij = (-alpha c mu_ij + beta mu_ij^2)/rho_ij,
//    mu_ij = h v_ij.r_ij/(r_ij^2 + 0.01 h^2) when v_ij.r_ij < 0;
//    and Monaghan's (2000) artificial stress for pairs under tension
//    (SphParameters::artificial_stress);
//  - EOS: particles/sph_eos.h (linear Gruneisen or Tait), p >= -P_C;
//  - solid boundaries: dynamic boundary particles (Crespo et al. 2007):
//    fixed nodes (infinite mass) whose density follows the continuity
//    equation, so the pressure they feel pushes the fluid back;
//  - free surface: nothing to do with continuity density (a particle at the
//    surface keeps its density; the cut-off bounds the tension).
// Neighbours come from a particles::NeighborList built with reach h (cut
// 2h + skin), the same cell list the DEM uses.
#pragma once

#include "particles/neighbor_list.h"
#include "particles/particle_storage.h"
#include "particles/state_archive.h"
#include "particles/sph_eos.h"
#include "particles/sph_kernel.h"

#include <cstdint>
#include <vector>

namespace floe::particles
{
  /// Material ids the water builders give their nodes (ice keeps 0).
  constexpr int water_material    = 1;
  constexpr int boundary_material = 2;

  enum class SphKind : std::uint8_t
  {
    none     = 0, ///< a node without SPH part (DEM only)
    ds       = 1, ///< the SPH part of a DS ice particle
    water    = 2, ///< an SPH water particle (no DEM sphere)
    boundary = 3  ///< a fixed dynamic boundary particle
  };

  enum class SphDensityMethod
  {
    continuity,
    summation
  };

  struct SphParameters
  {
    SphKernelType    kernel  = SphKernelType::cubic_spline;
    SphDensityMethod density = SphDensityMethod::continuity;
    SphEosParameters eos;
    double smoothing_length = 0.0; ///< h (m); support 2h
    double alpha = 0.1;            ///< Monaghan viscosity, linear term
    double beta  = 0.0;            ///< Monaghan viscosity, quadratic term
    /// Monaghan's (2000) artificial stress against the tensile instability:
    /// a pair of which a member is in tension (p < 0) is pushed apart by
    /// eps (|p_i^-| + |p_j^-|) (W(r)/W(dp))^4, which matters only closer
    /// than the particle spacing dp. Without it, water torn apart at -P_C
    /// clumps into pairs at 0.2 dp (test Sph.TornWaterHonoursTheCutOffAndDoesNotClump).
    /// Between water and boundary particles only: the DS parts keep the
    /// paper's model. 0: off.
    double artificial_stress = 0.0;
    double particle_spacing  = 0.0; ///< dp (m), the initial spacing
    /// delta of the density diffusion of delta-SPH between water particles
    /// (Molteni & Colagrossi 2009), with the hydrostatic part of the
    /// density difference taken out (Fourtakas et al. 2019) so that water
    /// at rest stays hydrostatic:
    ///   D_i = 2 delta h c sum_j (rho_j - rho_i - rho^H_ji) (-W'(r)/r) V_j,
    ///   rho^H_ji = rho0 g . (x_j - x_i) / c^2.
    /// It damps the pressure noise of the continuity density (odd-even
    /// layers, the density creep at free-surface edges). Water-water pairs
    /// only: the DS parts' density follows the ice lattice, and the
    /// boundary particles' the wall's compression. Its change of the
    /// internal energy is booked as dissipated (diffusion_work()). 0: off;
    /// the parameter file's default (SPH/Density diffusion) is 0.1.
    double density_diffusion = 0.0;
    Vec3   gravity = Vec3::Zero(); ///< g (m/s^2), for rho^H of the diffusion
    double skin  = 0.0;            ///< Verlet skin of the SPH list (m)
  };

  class Sph
  {
  public:
    void set_parameters(const SphParameters &par) { par_ = par; }
    const SphParameters &parameters() const { return par_; }

    /// Register node i of the particle storage (its SPH mass already in
    /// mass_sph) with its kind, rest density rho0 and initial density.
    void add(std::size_t i, SphKind kind, double rest_density, double density);
    /// Give every node added since the last call kind none (DEM only).
    void resize(std::size_t n_particles);

    /// Build the neighbour list if needed (max_step: the largest displacement
    /// of the last step), bring the densities to the current positions and
    /// velocities, then add the SPH forces to p.force.
    ///
    /// Continuity: rho_n = rho_{n-1} + dt drho/dt(x_n, v_n). The density is
    /// advanced with the velocity of the last drift, like the positions of
    /// the symplectic Euler (eqs 5-8); advancing it with the velocity
    /// before the kick would make the acoustic (rho, v) oscillation a
    /// forward-Euler one, which grows every step.
    void compute(ParticleStorage &p, double dt, double max_step);
    /// compute() in two halves, for a boundary that adds its own term to
    /// the density before the pressures are formed (contact/walls.h, the
    /// analytic walls on the water): the neighbour list and the densities
    /// (continuity advanced by dt, or summation) ...
    void compute_density(ParticleStorage &p, double dt, double max_step);
    /// ... then the pressures from the EOS and the SPH forces.
    void compute_pressure_forces(ParticleStorage &p);
    /// Set the density of node i (a boundary's term; no pressure update:
    /// compute_pressure_forces forms the pressures).
    void set_density(std::size_t i, double rho) { density_[i] = rho; }

    /// Internal (compression) energy of the SPH nodes, sum_i m_i e(rho_i),
    /// e = int p/rho^2 drho of the EOS with its cut-off (J). With continuity
    /// density the volume-form pressure forces exchange exactly this with the
    /// kinetic energy, boundary particles included (docs/theory.md, "Energy
    /// bookkeeping").
    double internal_energy(const ParticleStorage &p) const;
    /// The old-velocity half, -dt/2 sum_i F_art,i . v_i, of the work the
    /// artificial viscosity and artificial stress took in the last
    /// compute() (J); their forces also go to ParticleStorage::viscous_force
    /// so that the integrator books the new-velocity half, as for the
    /// contact dashpots. Add it to the dissipated energy.
    double artificial_work_old_half() const { return artificial_old_half_; }
    /// What the density diffusion took from the internal energy in the last
    /// step, -sum_i m_i [e(rho_i) - e(rho_i without the diffusion)] (J); add
    /// it to the dissipated energy. 0 when the diffusion is off.
    double diffusion_work() const { return diffusion_work_; }

    /// CFL step 0.25 h / (c + v_max) (Monaghan 1992); v_max: the largest
    /// speed the flow is expected to reach (m/s).
    double cfl_time_step(double v_max) const;
    /// Largest speed of an SPH node now (m/s).
    double max_speed(const ParticleStorage &p) const;

    std::size_t n_sph() const { return n_of_[1] + n_of_[2] + n_of_[3]; }
    std::size_t n_of(SphKind k) const { return n_of_[int(k)]; }
    std::size_t n_pairs() const { return list_.n_pairs(); }
    std::size_t n_builds() const { return list_.n_builds(); }

    SphKind kind(std::size_t i) const { return SphKind(kind_[i]); }
    double  density(std::size_t i) const { return density_[i]; }
    double  pressure(std::size_t i) const { return pressure_[i]; }
    double  rest_density(std::size_t i) const { return rest_density_[i]; }
    const std::vector<double> &densities() const { return density_; }
    const std::vector<double> &pressures() const { return pressure_; }

    /// Kernel value and derivative of the chosen kernel (tests, builders).
    double kernel_value(double r) const;

    /// Checkpoint: densities (the continuity equation's state), pressures
    /// and the neighbour list with its build positions; the full rows are
    /// derived from it again on restore.
    void save(StateWriter &w, const std::string &prefix) const;
    void restore(const StateReader &r, const std::string &prefix);

  private:
    template <class Kernel>
    void compute_forces(ParticleStorage &p);
    template <class Kernel>
    void compute_density_rate(const ParticleStorage &p);
    template <class Kernel>
    void compute_summation(const ParticleStorage &p);
    void rebuild(const ParticleStorage &p);
    void make_full_rows(); ///< full_start_, full_ from the half list
    void update_pressures();

    SphParameters par_;
    NeighborList  list_;
    bool          built_ = false;
    std::vector<std::uint8_t> kind_;
    std::vector<double> rest_density_, density_, pressure_, density_rate_, reach_;
    std::vector<double> diffusion_rate_; ///< D_i of the density diffusion
    // Full neighbour rows (both directions), rebuilt from the half list so
    // each node sums its own pairs without write conflicts.
    std::vector<std::uint32_t> full_start_, full_;
    std::vector<std::uint32_t> fill_;
    std::size_t n_of_[4] = {0, 0, 0, 0};
    double      dt_ = 0.0, artificial_old_half_ = 0.0, diffusion_work_ = 0.0;
  };
} // namespace floe::particles
