#include "contact/walls.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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
          // A node without DEM sphere (SPH water, boundary particles) meets
          // the walls through compute_water, not through eq 9.
          if (r <= 0.0)
            continue;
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
          p.viscous_force[i] += c.viscous_on_j;
          p.viscous_torque[i] += -lever * nrm.cross(c.viscous_on_j);
          fx -= c.force_on_j.x();
          fy -= c.force_on_j.y();
          fz -= c.force_on_j.z();
          e_el += c.elastic_energy;
          // The wall moves at its own velocity through the step, so the
          // dashpot's work on it is whole here: -dt F_v.((v_old + v_new)/2 - v_w)
          // = (the law's half) + dt/2 F_v.v_w - (the integrator's half).
          e_diss += c.dissipated + 0.5 * dt * c.viscous_on_j.dot(w.velocity);
        }
      w.reaction   = Vec3(fx, fy, fz);
      w.n_contacts = contacts;
      energy.elastic += e_el;
      energy.dissipated += e_diss;
    }

    /// Distance and normal of any wall (a switch on the shape, no virtual call).
    inline double wall_distance(const Wall &w, const Vec3 &x, Vec3 &n)
    {
      return w.shape == WallShape::plane ? PlaneGeometry::distance(w, x, n)
                                         : CylinderGeometry::distance(w, x, n);
    }

    /// One water particle against all walls: distance d_k, normal n_k and
    /// the kernel's face weight g_k = Gamma(d_k) prod_{l != k} Phi(d_l),
    /// so that grad gamma_i = sum_k g_k n_k, and gamma_i = prod_k Phi(d_k)
    /// (the kernel fraction on the water side). The face of wall k counts
    /// only on the water side of the other walls: the product of the
    /// fractions is exact for a separable kernel and orthogonal walls (a
    /// tank's edges and corners); without it each wall would also count
    /// the volume behind both, ~40% too much at a 90 degree edge.
    struct WaterWallState
    {
      static constexpr std::size_t max = Walls::max_water_walls;
      double d[max], g[max], phi[max];
      Vec3   n[max];
      double missing = 0.0; ///< sum_k (1 - Phi_k), to share the gravity term
      double gamma = 1.0;
      bool   near  = false;

      template <class Kernel>
      inline void evaluate(const Wall *wall, std::size_t nw, const Vec3 &x, double h,
                           double reach, double behind)
      {
        gamma   = 1.0;
        near    = false;
        missing = 0.0;
        for (std::size_t k = 0; k < nw; ++k)
          {
            d[k]   = wall_distance(wall[k], x, n[k]);
            if (!(d[k] < reach && d[k] >= -behind))
              d[k] = 2.0 * reach; // out of reach, or on the wall's other side
            phi[k] = d[k] < reach ? Kernel::half_space_fraction(d[k], h) : 1.0;
            gamma *= phi[k];
            missing += 1.0 - phi[k];
            near = near || d[k] < reach;
          }
        if (!near)
          return;
        for (std::size_t k = 0; k < nw; ++k)
          {
            g[k] = 0.0;
            if (d[k] >= reach)
              continue;
            double others = 1.0;
            for (std::size_t l = 0; l < nw; ++l)
              if (l != k)
                others *= phi[l];
            // Behind the wall (d < 0) the face keeps its weight at the wall.
            g[k] = Kernel::plane_integral(std::max(d[k], 0.0), h) * others;
          }
      }
    };

    inline double water_wall_reach(const particles::Sph &sph, double dx)
    {
      return std::max(2.0 * sph.parameters().smoothing_length, 0.5 * dx);
    }

    /// A wall acts on the water on its own side only: a particle more than
    /// dx/2 behind it (the water beyond a lab platen, or beyond a pusher
    /// plane that cuts a tank) is left alone, as the other side of a wall
    /// of finite thickness would be. The penalty stops a particle well
    /// before d = 0 (tests/unit/sph_test.cc), so none crosses from the
    /// front.
    inline double water_wall_behind(double dx) { return 0.5 * dx; }

    // The walls' term of the water density (WaterWallLaw in walls.h).
    template <class Kernel>
    void water_density_walls(const std::vector<Wall> &walls, const particles::ParticleStorage &p,
                             particles::Sph &sph, const WaterWallLaw &law, double dt)
    {
      const std::size_t nw = walls.size();
      const std::size_t n  = std::min(p.n_particles(), sph.densities().size());
      const double h = sph.parameters().smoothing_length;
      const double reach = water_wall_reach(sph, law.spacing);
      const double behind = water_wall_behind(law.spacing);
      const bool summation = sph.parameters().density == particles::SphDensityMethod::summation;
      constexpr auto water = particles::SphKind::water;
      const Wall *wall = walls.data();
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        {
          if (sph.kind(i) != water)
            continue;
          WaterWallState s;
          s.evaluate<Kernel>(wall, nw, p.position[i], h, reach, behind);
          if (!s.near)
            continue;
          if (summation)
            {
              // Shepard renormalisation by the water-side kernel fraction.
              sph.set_density(i, sph.density(i) / std::max(s.gamma, 0.1));
              continue;
            }
          // The water mirrored behind the wall moves with the wall:
          // drho_i/dt = rho_i int_missing (v_i - v_w).grad W = -rho_i d(gamma_i)/dt,
          // a total derivative along the path, so it is integrated exactly
          // over the step, rho_i *= exp(-(gamma_i(x_n) - gamma_i(x_{n-1}))),
          // x_{n-1} = x_n - v_n dt (the last drift) against walls dt earlier.
          // The rate form -dt rho_i (v_i - v_w).grad gamma(x_n) takes grad
          // gamma at the step's end: it compresses more on the way in than
          // it releases on the way out, and a particle thrown at a wall
          // leaves 1.5-3% faster (measured), which drives the water at a
          // wall unstable.
          double gamma_prev = 1.0;
          for (std::size_t k = 0; k < nw; ++k)
            if (s.d[k] < reach) // the walls that act now, dt earlier
              {
                Vec3         n_prev;
                const double d_prev = wall_distance(
                  wall[k], p.position[i] - dt * (p.velocity[i] - wall[k].velocity), n_prev);
                gamma_prev *= Kernel::half_space_fraction(d_prev, h);
              }
          sph.set_density(i, sph.density(i) * std::exp(gamma_prev - s.gamma));
        }
    }

    // Water particles against all walls (WaterWallLaw in walls.h):
    // templated on the kernel; the walls are the inner loop because the
    // face weight of one wall depends on the others. Nothing is allocated:
    // per-particle state lives on the stack, the reactions are reduced in
    // a fixed-size array.
    template <class Kernel>
    void compute_water_walls(std::vector<Wall> &walls, particles::ParticleStorage &p,
                             const particles::Sph &sph, const WaterWallLaw &law, double dt,
                             WallEnergy &energy)
    {
      constexpr std::size_t max_walls = Walls::max_water_walls;
      const std::size_t nw = walls.size();
      const std::size_t n  = std::min(p.n_particles(), sph.densities().size());
      const double h = sph.parameters().smoothing_length, c = sph.parameters().eos.sound_speed;
      const double dx = law.spacing;
      const double reach = water_wall_reach(sph, dx);
      const double behind = water_wall_behind(dx);
      const double d0 = 0.5 * dx, k_per_mass = law.stiffness_factor * c * c / (dx * dx);
      const double alpha = sph.parameters().alpha, beta = sph.parameters().beta;
      constexpr auto water = particles::SphKind::water;
      const Wall *wall = walls.data();
      double reaction[3 * max_walls] = {};
      std::size_t contacts[max_walls] = {};
      double e_el = 0, e_diss = 0;
#pragma omp parallel for schedule(static) reduction(+ : reaction[:3 * max_walls], contacts[:max_walls], e_el, e_diss)
      for (std::size_t i = 0; i < n; ++i)
        {
          if (sph.kind(i) != water)
            continue;
          WaterWallState s;
          s.evaluate<Kernel>(wall, nw, p.position[i], h, reach, behind);
          if (!s.near)
            continue;
          const double m  = p.mass_sph[i];
          const double pv = 2.0 * sph.pressure(i) * m / sph.density(i); // 2 p_i V_i
          // The mirrored water behind the walls is hydrostatic about
          // particle i, p(x') = p_i + rho_i g.(x' - x_i) (the wall pressure
          // of Adami et al. 2012, J. Comput. Phys. 231:7057, for walls at
          // constant velocity). Its pressure gradient adds
          // -m_i M^T g with M = int_missing (x' - x_i) (x) grad_i W dV'
          //   = (1 - gamma_i) I + sum_k d_k g_k n_k (x) n_k
          // (integration by parts over each face; the face weights g_k as
          // above): the share of the weight the truncated kernel sum
          // cannot carry, so that water along a wall keeps its depth.
          double gn[max_walls];
          for (std::size_t k = 0; k < nw; ++k)
            gn[k] = law.gravity.dot(s.n[k]);
          // Each wall's reaction takes the share (1 - Phi_k)/sum_l (1 - Phi_l)
          // of this gravity term, so the reactions sum to the force the
          // walls (their mirrored water) exert.
          const Vec3 f_gravity = (-m * (1.0 - s.gamma) / std::max(s.missing, 1e-300)) * law.gravity;
          for (std::size_t k = 0; k < nw; ++k)
            {
              if (s.d[k] >= reach)
                continue;
              // Pressure term: the mirrored water at p_i, and its
              // hydrostatic part (see the loop's head).
              double f = (pv - m * s.d[k] * gn[k]) * s.g[k];
              if (s.d[k] < d0)        // penalty
                {
                  const double gap = d0 - s.d[k], kw = k_per_mass * m;
                  f += kw * gap;
                  e_el += 0.5 * kw * gap * gap;
                  ++contacts[k];
                }
              // Artificial viscosity of the image of i behind wall k (at
              // 2 d_k, moving with the wall), normal part only (free slip):
              // Monaghan's Pi for an approaching pair, as in sph.cc.
              const double vn = (p.velocity[i] - wall[k].velocity).dot(s.n[k]);
              if (vn < 0.0 && s.d[k] > 0.0)
                {
                  const double r  = 2.0 * s.d[k];
                  const double mu = h * vn * r / (r * r + 0.01 * h * h);
                  const double Pi = (-alpha * c * mu + beta * mu * mu) / sph.density(i);
                  const double f_visc = -m * m * Pi * Kernel::derivative(r, h); // >= 0
                  f += f_visc;
                  e_diss -= f_visc * vn * dt; // work lost to the viscosity
                }
              const Vec3 force = f * s.n[k] + (1.0 - s.phi[k]) * f_gravity;
              p.force[i] += force;
              reaction[3 * k] -= force.x();
              reaction[3 * k + 1] -= force.y();
              reaction[3 * k + 2] -= force.z();
            }
        }
      for (std::size_t k = 0; k < nw; ++k)
        {
          walls[k].reaction += Vec3(reaction[3 * k], reaction[3 * k + 1], reaction[3 * k + 2]);
          walls[k].n_contacts += contacts[k];
        }
      energy.elastic += e_el;
      energy.dissipated += e_diss;
    }

    void check_water_law(const WaterWallLaw &law, std::size_t n_walls)
    {
      if (!(law.spacing > 0.0) || !(law.stiffness_factor > 0.0))
        throw std::invalid_argument("water walls: the spacing and the stiffness factor must be positive");
      if (n_walls > Walls::max_water_walls)
        throw std::invalid_argument("water walls: at most " + std::to_string(Walls::max_water_walls) +
                                    " walls act on SPH water");
    }
  } // namespace

  void Walls::compute_water(particles::ParticleStorage &p, const particles::Sph &sph,
                            const WaterWallLaw &law, double dt, WallEnergy *energy)
  {
    check_water_law(law, walls_.size());
    WallEnergy e;
    if (sph.n_of(particles::SphKind::water) > 0 && !walls_.empty())
      {
        if (sph.parameters().kernel == particles::SphKernelType::wendland_c2)
          compute_water_walls<particles::WendlandC2Kernel>(walls_, p, sph, law, dt, e);
        else
          compute_water_walls<particles::CubicSplineKernel>(walls_, p, sph, law, dt, e);
      }
    if (energy)
      *energy = e;
  }

  void Walls::water_density(const particles::ParticleStorage &p, particles::Sph &sph,
                            const WaterWallLaw &law, double dt) const
  {
    check_water_law(law, walls_.size());
    if (sph.n_of(particles::SphKind::water) == 0 || walls_.empty())
      return;
    if (sph.parameters().kernel == particles::SphKernelType::wendland_c2)
      water_density_walls<particles::WendlandC2Kernel>(walls_, p, sph, law, dt);
    else
      water_density_walls<particles::CubicSplineKernel>(walls_, p, sph, law, dt);
  }

  void compute_sph_with_walls(particles::Sph &sph, Walls &walls, particles::ParticleStorage &p,
                              const WaterWallLaw &law, double dt, double max_step,
                              WallEnergy *energy)
  {
    sph.compute_density(p, dt, max_step);
    walls.water_density(p, sph, law, dt);
    sph.compute_pressure_forces(p);
    walls.compute_water(p, sph, law, dt, energy);
  }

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
