// The particle side of one coupling step (DESIGN.md "One coupling step")
// for one contact surface of the structure:
//
//   begin_step(t_n)            take x_s, v_s from the structure's surface
//   k x particle_substep(t)    particles against the triangles at
//                              x_s + (t - t_n) v_s; impulse per node
//   end_step()                 nodal load = impulse / (k dt) into the
//                              surface's forces, for Structure::advance
//
// k = 1 is the single-rate reference. The structure then advances with the
// mean contact force of its step (the impulse it received, spread evenly),
// and the next step's particles see the surface where it has moved. The
// structure's ContactSurface is used through its inline accessors only, so
// contact/ needs no deal.II.
#pragma once

#include "contact/surface_contact.h"
#include "contact/triangle_surface.h"
#include "structure/contact_surface.h"

#include <vector>

namespace floe::contact
{
  class SurfaceCoupling
  {
  public:
    /// surface must outlive this object; skin (m) is the broad-phase margin.
    SurfaceCoupling(structure::ContactSurface &surface, double skin);

    void begin_step(double t_n);
    /// One particle step at time t (within the coupling step), of size dt.
    void particle_substep(particles::ParticleStorage &p, const particles::DesContactLaw &law,
                          double t, double dt, WallEnergy *energy);
    /// Write the mean nodal force of the step into the surface's forces()
    /// (replacing them) and start accumulating anew.
    void end_step();

    /// The ice load of the last particle substep: force of the particles on
    /// the surface (N) and its moment about o (N m).
    Vec3 force() const { return contact_.resultant_force(); }
    Vec3 moment_about(const Vec3 &o) const { return contact_.moment_about(o); }
    /// Impulse delivered to the structure since begin_step (N s).
    Vec3 step_impulse() const;
    /// Work the particles have done on the surface since begin_step and
    /// not yet handed over by end_step (J),
    /// sum over substeps of dt f_node.v_node: energy the particles have
    /// given up that reaches the structure only at end_step (as the work of
    /// the step's mean load, Structure::advance_with_mean_load). The energy
    /// ledger holds it between the two.
    double step_work() const { return work_; }
    const SurfaceContact  &contact() const { return contact_; }
    const TriangleSurface &triangles() const { return triangles_; }
    const std::string &name() const { return triangles_.name; }

    /// Checkpoint: the coupling step in progress (the surface at its start,
    /// the impulse so far) and the contact's springs. The structure's own
    /// state is the structure's to keep.
    void save(particles::StateWriter &w, const std::string &prefix) const;
    void restore(const particles::StateReader &r, const std::string &prefix,
                 std::size_t n_particles);

  private:
    structure::ContactSurface &surface_;
    TriangleSurface            triangles_;
    SurfaceContact             contact_;
    std::vector<Vec3>          x0_, v0_, impulse_;
    double t0_ = 0.0, duration_ = 0.0, work_ = 0.0;
  };
} // namespace floe::contact
