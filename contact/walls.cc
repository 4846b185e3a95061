#include "contact/walls.h"

#include <cmath>
#include <stdexcept>

namespace floe::contact
{
  namespace
  {
    /// Signed gap geometry: distance from the surface along the outward
    /// normal n (towards the particle centre x).
    struct PlaneGeometry
    {
      static inline double distance(const Wall &w, const Vec3 &x, Vec3 &n)
      {
        n = w.normal;
        return (x - w.point).dot(w.normal);
      }
    };
    struct CylinderGeometry
    {
      static inline double distance(const Wall &w, const Vec3 &x, Vec3 &n)
      {
        Vec3 d = x - w.point;
        d -= d.dot(w.normal) * w.normal;
        const double len = d.norm();
        if (len == 0.0)
          {
            n = Vec3::UnitX();
            return -w.radius;
          }
        n = d / len;
        return len - w.radius;
      }
    };

    template <class Geometry>
    void compute_wall(Wall &w, particles::ParticleStorage &p,
                      const particles::DesContactLaw &law, double dt,
                      WallEnergy &energy)
    {
      const std::size_t n = p.n_particles();
      double fx = 0, fy = 0, fz = 0, e_el = 0, e_diss = 0;
      std::size_t contacts = 0;
#pragma omp parallel for schedule(static) reduction(+ : fx, fy, fz, e_el, e_diss, contacts)
      for (std::size_t i = 0; i < n; ++i)
        {
          Vec3         nrm;
          const double dist  = Geometry::distance(w, p.position[i], nrm);
          const double r     = p.radius[i];
          const double delta = r - dist;
          if (delta <= 0.0)
            {
              w.history[i].setZero();
              continue;
            }
          ++contacts;
          const double lever = r - 0.5 * delta;
          // Velocity of the particle's contact point relative to the wall.
          const Vec3 v_rel = p.velocity[i] - lever * p.angular_velocity[i].cross(nrm) -
                             w.velocity;
          const particles::ContactResult c =
            law.evaluate(delta, nrm, v_rel, p.mass(i), r, dt, w.history[i]);
          p.force[i] += c.force_on_j;
          p.torque[i] += -lever * nrm.cross(c.force_on_j);
          fx -= c.force_on_j.x();
          fy -= c.force_on_j.y();
          fz -= c.force_on_j.z();
          e_el += c.elastic_energy;
          e_diss += c.dissipated;
        }
      w.reaction   = Vec3(fx, fy, fz);
      w.n_contacts = contacts;
      energy.elastic += e_el;
      energy.dissipated += e_diss;
    }
  } // namespace

  std::size_t Walls::add(const Wall &w)
  {
    Wall copy = w;
    if (copy.normal.norm() == 0.0)
      throw std::invalid_argument("wall '" + w.name + "': zero normal/axis");
    copy.normal.normalize();
    if (copy.shape == WallShape::cylinder && !(copy.radius > 0.0))
      throw std::invalid_argument("wall '" + w.name + "': cylinder radius must be positive");
    walls_.push_back(copy);
    return walls_.size() - 1;
  }

  std::size_t Walls::find(const std::string &name) const
  {
    for (std::size_t k = 0; k < walls_.size(); ++k)
      if (walls_[k].name == name)
        return k;
    throw std::out_of_range("no wall named '" + name + "'");
  }

  void Walls::compute(particles::ParticleStorage &p,
                      const particles::DesContactLaw &law, double dt,
                      WallEnergy *energy)
  {
    WallEnergy e;
    for (Wall &w : walls_)
      {
        if (w.history.size() != p.n_particles())
          w.history.assign(p.n_particles(), Vec3::Zero());
        if (w.shape == WallShape::plane)
          compute_wall<PlaneGeometry>(w, p, law, dt, e);
        else
          compute_wall<CylinderGeometry>(w, p, law, dt, e);
      }
    if (energy)
      *energy = e;
  }

  void Walls::advance(double dt)
  {
    for (Wall &w : walls_)
      {
        // The wall pushes the particles with -reaction.
        w.work -= w.reaction.dot(w.velocity) * dt;
        const Vec3 dx = w.velocity * dt;
        w.point += dx;
        w.displacement += dx;
      }
  }
} // namespace floe::contact
