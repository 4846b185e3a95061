#include "contact/surface_coupling.h"

namespace floe::contact
{
  SurfaceCoupling::SurfaceCoupling(structure::ContactSurface &surface, double skin)
    : surface_(surface)
    , contact_(triangles_, skin)
  {
    triangles_.name = surface.name();
    const std::size_t n = surface.n_nodes();
    triangles_.position.assign(n, Vec3::Zero());
    triangles_.velocity.assign(n, Vec3::Zero());
    for (std::size_t k = 0; k < n; ++k)
      triangles_.position[k] = Vec3(surface.positions()[3 * k], surface.positions()[3 * k + 1],
                                    surface.positions()[3 * k + 2]);
    triangles_.triangles.reserve(surface.n_triangles());
    for (const auto &t : surface.triangles())
      triangles_.triangles.push_back({std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])});
    triangles_.finalize();
    x0_.assign(n, Vec3::Zero());
    v0_.assign(n, Vec3::Zero());
    impulse_.assign(n, Vec3::Zero());
    begin_step(0.0);
  }

  void SurfaceCoupling::begin_step(double t_n)
  {
    const auto &x = surface_.positions();
    const auto &v = surface_.velocities();
    for (std::size_t k = 0; k < x0_.size(); ++k)
      {
        x0_[k] = Vec3(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
        v0_[k] = Vec3(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
        impulse_[k].setZero();
      }
    t0_       = t_n;
    duration_ = 0.0;
    work_     = 0.0;
  }

  void SurfaceCoupling::particle_substep(particles::ParticleStorage &p,
                                         const particles::DesContactLaw &law, double t,
                                         double dt, WallEnergy *energy)
  {
    // The surface the particles see moves with the structure's velocity
    // between its steps: x_s(t) = x_s + (t - t_n) v_s.
    const double tau = t - t0_;
    for (std::size_t k = 0; k < x0_.size(); ++k)
      {
        triangles_.position[k] = x0_[k] + tau * v0_[k];
        triangles_.velocity[k] = v0_[k];
      }
    contact_.compute(p, law, dt, energy);
    const auto &f = contact_.node_forces();
    double power = 0.0;
    for (std::size_t k = 0; k < impulse_.size(); ++k)
      {
        impulse_[k] += dt * f[k];
        power += f[k].dot(v0_[k]);
      }
    work_ += dt * power;
    duration_ += dt;
  }

  void SurfaceCoupling::end_step()
  {
    auto &out = surface_.forces();
    const double inv = duration_ > 0.0 ? 1.0 / duration_ : 0.0;
    for (std::size_t k = 0; k < impulse_.size(); ++k)
      for (int d = 0; d < 3; ++d)
        out[3 * k + d] = inv * impulse_[k][d];
    work_ = 0.0; // handed over: the structure's step takes it now
  }

  Vec3 SurfaceCoupling::step_impulse() const
  {
    Vec3 s = Vec3::Zero();
    for (const Vec3 &j : impulse_)
      s += j;
    return s;
  }

  void SurfaceCoupling::save(particles::StateWriter &w, const std::string &prefix) const
  {
    w.put(prefix + "/step_position", x0_);
    w.put(prefix + "/step_velocity", v0_);
    w.put(prefix + "/impulse", impulse_);
    w.put(prefix + "/step_start", t0_);
    w.put(prefix + "/step_duration", duration_);
    w.put(prefix + "/step_work", work_);
    w.put(prefix + "/position", triangles_.position);
    w.put(prefix + "/velocity", triangles_.velocity);
    contact_.save(w, prefix + "/contact");
  }

  void SurfaceCoupling::restore(const particles::StateReader &r, const std::string &prefix,
                                std::size_t n_particles)
  {
    const std::size_t n = x0_.size();
    r.get(prefix + "/step_position", x0_, n);
    r.get(prefix + "/step_velocity", v0_, n);
    r.get(prefix + "/impulse", impulse_, n);
    t0_       = r.get_double(prefix + "/step_start");
    duration_ = r.get_double(prefix + "/step_duration");
    work_     = r.get_double(prefix + "/step_work");
    r.get(prefix + "/position", triangles_.position, n);
    r.get(prefix + "/velocity", triangles_.velocity, n);
    contact_.restore(r, prefix + "/contact", n_particles);
  }
} // namespace floe::contact
