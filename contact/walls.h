// Analytic rigid walls: infinite planes and cylinders (rollers, indenters)
// moving at a prescribed velocity. Particles touch them through the
// penalty law of paper eq 9 — the DES law with its stiffness scaled by f_s
// and the ice-structure friction mu — the same law the meshed structure
// surface will use. Each wall records its reaction force and displacement.
#pragma once

#include "particles/des_contact_law.h"
#include "particles/particle_storage.h"

#include <string>
#include <vector>

namespace floe::contact
{
  using particles::Vec3;

  enum class WallShape
  {
    plane,   ///< point + unit normal pointing towards the particles
    cylinder ///< axis point + unit axis + radius; particles outside
  };

  struct Wall
  {
    std::string name;
    WallShape   shape  = WallShape::plane;
    Vec3        point  = Vec3::Zero();
    Vec3        normal = Vec3::UnitZ(); ///< plane normal or cylinder axis
    double      radius = 0.0;
    Vec3        velocity = Vec3::Zero();

    // Recorded state.
    Vec3   displacement = Vec3::Zero(); ///< since the start (m)
    Vec3   reaction     = Vec3::Zero(); ///< force of the particles on the wall (N)
    double work         = 0.0;          ///< work done by the wall on the particles (J)
    std::size_t n_contacts = 0;
    std::vector<Vec3> history;          ///< tangential spring per particle
  };

  struct WallEnergy
  {
    double elastic    = 0.0;
    double dissipated = 0.0;
  };

  class Walls
  {
  public:
    std::size_t add(const Wall &w);
    std::size_t size() const { return walls_.size(); }
    Wall       &operator[](std::size_t k) { return walls_[k]; }
    const Wall &operator[](std::size_t k) const { return walls_[k]; }
    /// Index of the wall with this name; throws if there is none.
    std::size_t find(const std::string &name) const;

    /// Add the wall forces to the particles and record each reaction.
    void compute(particles::ParticleStorage &p,
                 const particles::DesContactLaw &law, double dt,
                 WallEnergy *energy);
    /// Move every wall with its velocity over dt, accumulating its work.
    void advance(double dt);

  private:
    std::vector<Wall> walls_;
  };
} // namespace floe::contact
