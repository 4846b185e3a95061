// DS particle storage (paper §2.1): one node carries a DEM sphere and an SPH
// particle. Structure of arrays: each field is one contiguous array so the
// step loop streams through memory; ghost particles (for a future MPI split)
// are appended after the n_owned() owned ones.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace floe::particles
{
  using Vec3 = Eigen::Vector3d;

  class ParticleStorage
  {
  public:
    /// Append one DS particle; returns its index.
    std::size_t add(const Vec3 &x, double radius, double mass_dem,
                    double mass_sph = 0.0, int material = 0);

    std::size_t n_particles() const { return position.size(); }
    std::size_t n_owned() const { return position.size(); }

    /// Total nodal mass m = m_DEM + m_SPH (paper eq 3).
    double mass(std::size_t i) const { return mass_dem[i] + mass_sph[i]; }
    /// Moment of inertia I = 2/5 m r^2 (paper eq 4), with the total mass.
    double inertia(std::size_t i) const
    {
      return 0.4 * mass(i) * radius[i] * radius[i];
    }
    /// Recompute inverse mass and inertia after masses or radii changed.
    void update_inverse_masses();
    /// Set every force and torque to zero (start of a step).
    void clear_forces();

    double kinetic_energy() const;
    Vec3   linear_momentum() const;
    Vec3   angular_momentum() const;

    std::vector<Vec3>   position, velocity, angular_velocity, force, torque;
    /// The dashpot share of force and torque (already included in them):
    /// the integrator books its work at the step's new velocities
    /// (ContactResult, docs/theory.md "Energy bookkeeping").
    std::vector<Vec3>   viscous_force, viscous_torque;
    std::vector<double> radius, mass_dem, mass_sph, inv_mass, inv_inertia;
    std::vector<int>    material_id;
  };
} // namespace floe::particles
