// Water scenes for the tests: test::Scene (bonds, contacts, walls) plus the
// SPH of particles/sph.h and the hydrostatic model, stepped in the order of
// Simulation::step() (forces: DEM, SPH (density first), the analytic walls
// on the water, water model; symplectic Euler). Header-only, no deal.II.
#pragma once

#include "particles/hydrostatic_water.h"
#include "particles/plate_added_mass.h"
#include "particles/sph.h"
#include "particles/water_tank.h"
#include "test_support.h"

#include <algorithm>
#include <memory>

namespace floe::test
{
  struct WaterScene : Scene
  {
    particles::Sph sph;
    bool use_sph = false;
    /// Analytic walls act on the water too (contact::WaterWallLaw).
    bool use_water_walls = false;
    contact::WaterWallLaw water_wall_law;
    double wall_energy = 0.0; ///< penalty energy of the walls on the water (J)
    std::unique_ptr<particles::HydrostaticWater> hydrostatic;
    std::unique_ptr<particles::PlateAddedMass>   plate; ///< after the hydrostatic forces

    void water_step()
    {
      if ((use_contacts || use_bonds) && neighbors.needs_rebuild(p, last_step_max))
        rebuild();
      p.clear_forces();
      if (use_bonds)
        {
          double damped = 0.0;
          bonds.compute(p, dt, time, &bond_energy, &damped);
          dissipated += damped;
        }
      if (use_contacts)
        {
          particles::ContactEnergy e;
          contacts.compute(p, bonds, particle_law, dt, &e);
          dissipated += e.dissipated;
        }
      if (use_walls)
        {
          contact::WallEnergy e;
          walls.compute(p, wall_law, dt, &e);
        }
      if (use_sph && use_water_walls)
        {
          contact::WallEnergy e;
          contact::compute_sph_with_walls(sph, walls, p, water_wall_law, dt, last_step_max, &e);
          wall_energy = e.elastic;
          dissipated += e.dissipated;
        }
      else if (use_sph)
        sph.compute(p, dt, last_step_max);
      if (use_sph)
        dissipated += sph.artificial_work_old_half() + sph.diffusion_work();
      if (hydrostatic)
        hydrostatic->compute(p, gravity);
      if (plate)
        plate->compute(p, gravity, p.n_particles());
      double viscous = 0.0; // the dashpots' new-velocity half (ContactResult)
      last_step_max = particles::advance_symplectic_euler(p, gravity, dt, &viscous);
      if (plate)
        plate->finish_step(p, dt);
      dissipated += viscous;
      if (use_walls)
        walls.advance(dt);
      time += dt;
    }
  };

  /// Water displaced by the spheres (r > 0) with the still-water level at
  /// `level`: the sum of their submerged cap volumes (m^3).
  inline double displaced_volume(const particles::ParticleStorage &p, double level)
  {
    double v = 0.0;
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      if (p.radius[i] > 0.0)
        v += particles::submerged_cap_volume(p.radius[i], p.position[i].z(), level);
    return v;
  }

  /// The level at which the spheres, where they are now, float: they
  /// displace their mass / rho_w. Bisection in [lo, hi] (100 halvings; the
  /// displaced volume grows with the level).
  inline double floating_level(const particles::ParticleStorage &p, double rho_w, double lo, double hi)
  {
    double M = 0.0;
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      M += p.mass(i);
    for (int k = 0; k < 100; ++k)
      (displaced_volume(p, 0.5 * (lo + hi)) < M / rho_w ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  }

  /// The analytic walls of an open-topped tank with the inner box
  /// lower..upper (floor and four side walls, normals inwards), the
  /// analytic counterpart of particles::add_tank_boundary.
  inline void add_tank_walls(contact::Walls &walls, const Vec3 &lower, const Vec3 &upper)
  {
    const char *names[] = {"floor", "wall x-", "wall x+", "wall y-", "wall y+"};
    const Vec3  points[] = {lower, lower, upper, lower, upper};
    const Vec3  normals[] = {Vec3::UnitZ(), Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(),
                            -Vec3::UnitY()};
    for (int k = 0; k < 5; ++k)
      {
        contact::Wall w;
        w.name   = names[k];
        w.shape  = contact::WallShape::plane;
        w.point  = points[k];
        w.normal = normals[k];
        walls.add(w);
      }
  }

  /// Largest speed among the nodes of one material.
  inline double max_speed(const particles::ParticleStorage &p, int material)
  {
    double v = 0.0;
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      if (p.material_id[i] == material)
        v = std::max(v, p.velocity[i].norm());
    return v;
  }
} // namespace floe::test
