// Shared helpers of the floe test suite: a minimal particle scene that
// steps exactly like simulation::Simulation::step() (clear forces, bonds,
// contacts, walls, symplectic Euler, walls advance), random numbers with a
// fixed seed, and small geometry helpers. Header-only, no deal.II.
#pragma once

#include "contact/walls.h"
#include "particles/bond_list.h"
#include "particles/des_contact_law.h"
#include "particles/hcp_lattice.h"
#include "particles/integrator.h"
#include "particles/neighbor_list.h"
#include "particles/pair_contacts.h"
#include "particles/particle_storage.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

namespace floe::test
{
  using particles::Vec3;

  constexpr double pi = 3.14159265358979323846;

  /// Print a measured value next to its expectation when FLOE_TEST_VERBOSE
  /// is set (for reports; the assertions never depend on it).
  inline void report(const std::string &what, double measured, double expected)
  {
    if (std::getenv("FLOE_TEST_VERBOSE"))
      {
        if (expected != 0.0)
          std::printf("  [floe] %-50s measured %.8g  expected %.8g  (ratio - 1 = %+.2e)\n",
                      what.c_str(), measured, expected, measured / expected - 1.0);
        else
          std::printf("  [floe] %-50s measured %.8g\n", what.c_str(), measured);
      }
  }

  /// Mass of a sphere of radius r and density rho.
  inline double sphere_mass(double rho, double r)
  {
    return rho * 4.0 / 3.0 * pi * r * r * r;
  }

  /// Deterministic random numbers (a fixed seed per test: reproducible).
  class Random
  {
  public:
    explicit Random(unsigned seed) : gen_(seed) {}
    double uniform(double lo, double hi)
    {
      return std::uniform_real_distribution<double>(lo, hi)(gen_);
    }
    Vec3 vector(double amplitude)
    {
      return Vec3(uniform(-amplitude, amplitude), uniform(-amplitude, amplitude),
                  uniform(-amplitude, amplitude));
    }

  private:
    std::mt19937_64 gen_;
  };

  /// A unit vector perpendicular to n.
  inline Vec3 perpendicular(const Vec3 &n)
  {
    const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    return n.cross(a).normalized();
  }

  /// A particle scene stepped in the order of Simulation::step(). Pointers
  /// that are null switch the corresponding physics off.
  struct Scene
  {
    particles::ParticleStorage p;
    particles::BondList        bonds;
    particles::NeighborList    neighbors{0.0};
    particles::PairContacts    contacts;
    contact::Walls             walls;
    particles::DesContactLaw   particle_law, wall_law;
    bool use_bonds = false, use_contacts = false, use_walls = false;
    Vec3   gravity = Vec3::Zero();
    double dt = 0.0, time = 0.0, last_step_max = 0.0;
    double dissipated = 0.0;      ///< accumulated dashpot + friction work (J)
    double contact_elastic = 0.0; ///< contact spring energy of the last step
    double bond_energy = 0.0;     ///< bond strain energy of the last step
    std::size_t n_rebuilds = 0, max_touching = 0;

    /// Call after the particles (and bonds) are in place.
    void finalize(double skin)
    {
      bonds.finalize(p.n_particles());
      neighbors.set_skin(skin);
      rebuild();
    }
    void rebuild()
    {
      neighbors.build(p);
      contacts.rebuild(neighbors, bonds, p.n_particles());
      ++n_rebuilds;
    }
    void step()
    {
      if (use_contacts && neighbors.needs_rebuild(p, last_step_max))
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
          contact_elastic = e.elastic;
          max_touching = std::max(max_touching, contacts.n_touching());
        }
      if (use_walls)
        {
          contact::WallEnergy e;
          walls.compute(p, wall_law, dt, &e);
          dissipated += e.dissipated;
          contact_elastic = e.elastic;
        }
      double viscous = 0.0; // the dashpots' new-velocity half (ContactResult)
      last_step_max = particles::advance_symplectic_euler(p, gravity, dt, &viscous);
      dissipated += viscous;
      if (use_walls)
        walls.advance(dt);
      time += dt;
    }
  };

  /// Make particle i kinematic: infinite mass and inertia, so that the
  /// integrator keeps its prescribed velocities (a displacement-driven test).
  inline void make_kinematic(particles::ParticleStorage &p, std::size_t i)
  {
    p.inv_mass[i]    = 0.0;
    p.inv_inertia[i] = 0.0;
  }
} // namespace floe::test
