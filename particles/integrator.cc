#include "particles/integrator.h"

#include <algorithm>
#include <cmath>

namespace floe::particles
{
  std::size_t ParticleStorage::add(const Vec3 &x, double r, double m_dem,
                                   double m_sph, int material)
  {
    position.push_back(x);
    velocity.push_back(Vec3::Zero());
    angular_velocity.push_back(Vec3::Zero());
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    viscous_force.push_back(Vec3::Zero());
    viscous_torque.push_back(Vec3::Zero());
    radius.push_back(r);
    mass_dem.push_back(m_dem);
    mass_sph.push_back(m_sph);
    const double m = m_dem + m_sph;
    inv_mass.push_back(1.0 / m);
    // A node without a DEM sphere (an SPH water particle, r = 0) has no
    // rotational inertia and never turns: its inverse inertia is kept at 0.
    inv_inertia.push_back(r > 0.0 ? 1.0 / (0.4 * m * r * r) : 0.0);
    material_id.push_back(material);
    return position.size() - 1;
  }

  void ParticleStorage::update_inverse_masses()
  {
    for (std::size_t i = 0; i < n_particles(); ++i)
      {
        inv_mass[i]    = 1.0 / mass(i);
        inv_inertia[i] = radius[i] > 0.0 ? 1.0 / inertia(i) : 0.0;
      }
  }

  void ParticleStorage::clear_forces()
  {
    const std::size_t n = n_particles();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        force[i].setZero();
        torque[i].setZero();
        viscous_force[i].setZero();
        viscous_torque[i].setZero();
      }
  }

  double ParticleStorage::kinetic_energy() const
  {
    double e = 0;
    for (std::size_t i = 0; i < n_particles(); ++i)
      e += 0.5 * mass(i) * velocity[i].squaredNorm() +
           0.5 * inertia(i) * angular_velocity[i].squaredNorm();
    return e;
  }

  Vec3 ParticleStorage::linear_momentum() const
  {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < n_particles(); ++i)
      p += mass(i) * velocity[i];
    return p;
  }

  Vec3 ParticleStorage::angular_momentum() const
  {
    Vec3 l = Vec3::Zero();
    for (std::size_t i = 0; i < n_particles(); ++i)
      l += mass(i) * position[i].cross(velocity[i]) +
           inertia(i) * angular_velocity[i];
    return l;
  }

  double advance_symplectic_euler(ParticleStorage &p, const Vec3 &gravity,
                                  double dt, double *viscous_dissipated)
  {
    const std::size_t n          = p.n_particles();
    double            max_step2  = 0.0, viscous_power = 0.0;
#pragma omp parallel for schedule(static) reduction(max : max_step2) reduction(+ : viscous_power)
    for (std::size_t i = 0; i < n; ++i)
      {
        // eq 6: v_{n+1} = v_n + a dt ; eq 5: omega_{n+1} = omega_n + alpha dt.
        // A node of infinite mass (inv_mass 0: SPH boundary particles,
        // kinematic drivers) keeps its prescribed velocity, gravity included.
        if (p.inv_mass[i] > 0.0)
          p.velocity[i] += (p.force[i] * p.inv_mass[i] + gravity) * dt;
        p.angular_velocity[i] += p.torque[i] * (p.inv_inertia[i] * dt);
        viscous_power += p.viscous_force[i].dot(p.velocity[i]) +
                         p.viscous_torque[i].dot(p.angular_velocity[i]);
        // eq 8: x_{n+1} = x_n + v_{n+1} dt
        const Vec3 dx = p.velocity[i] * dt;
        p.position[i] += dx;
        max_step2 = std::max(max_step2, dx.squaredNorm());
      }
    // The new-velocity half of the dashpots' work (ContactResult).
    if (viscous_dissipated)
      *viscous_dissipated = -0.5 * dt * viscous_power;
    return std::sqrt(max_step2);
  }
} // namespace floe::particles
