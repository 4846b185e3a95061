// Particles against a meshed structure surface (issue "Contact"): penalty
// law of paper eq 9 (the same DesContactLaw, f_s and mu as the analytic
// walls), one contact per touched feature, forces returned to the nodes by
// barycentric weights (equal and opposite, as Chrono's ChContactSurfaceMesh
// spreads them), tangential springs that follow a particle from one
// triangle to the next.
//
// Per step: (1) refresh the broad-phase grid if a node moved more than half
// the skin since it was built; (2) for every particle (in parallel) collect
// the triangles of its grid cell that it overlaps, keep one contact per
// face, per shared edge and per shared vertex, cull the edge and vertex
// contacts that a face (or edge) of the same triangles already carries,
// evaluate the law; (3) scatter the forces to the nodes in particle order
// (deterministic, no atomics). No allocation in steps (1)-(3) once the
// buffers have grown to the contact count.
#pragma once

#include "contact/triangle_surface.h"
#include "contact/walls.h"
#include "particles/des_contact_law.h"
#include "particles/particle_storage.h"
#include "particles/state_archive.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace floe::contact
{
  class SurfaceContact
  {
  public:
    /// Contacts a sphere can hold with one surface at once (a concave
    /// corner of three faces needs 3); more are dropped and counted.
    static constexpr int max_contacts = 6;

    /// surface must outlive this object; skin (m) is the broad-phase margin.
    SurfaceContact(const TriangleSurface &surface, double skin);

    /// Add the surface forces to the particles; node_forces() then holds the
    /// force of the particles on each node.
    void compute(particles::ParticleStorage &p, const particles::DesContactLaw &law,
                 double dt, WallEnergy *energy);

    const std::vector<Vec3> &node_forces() const { return node_force_; }
    /// Force of the particles on the surface (N): the ice load.
    Vec3 resultant_force() const { return resultant_; }
    /// Moment of that force about point o (N m).
    Vec3 moment_about(const Vec3 &o) const { return moment_origin_ - o.cross(resultant_); }
    /// Normal contact force per unit area on each triangle (Pa) in the last
    /// compute(), for ParaView (computed on call: output times only).
    std::vector<double> triangle_pressure() const;
    std::size_t n_contacts() const { return n_contacts_; }
    /// Spring energy of particle i's contacts with the surface in the last
    /// compute(): 1/2 k_n delta^2 of each plus 1/2 k_t |xi|^2 of each
    /// tangential spring, the sphere's radius its effective radius as in
    /// compute() (the law's elastic energy; simulation/rubble_clearing.h
    /// books it when the particle is taken out of the run).
    double elastic_energy_of(std::size_t i, double radius,
                             const particles::DesContactLaw &law) const;
    /// Deepest overlap of the last compute() (m) and the particle that has it.
    double      max_overlap() const { return max_overlap_; }
    std::size_t deepest_particle() const { return deepest_; }
    std::size_t n_dropped() const { return n_dropped_; }
    std::size_t n_grid_builds() const { return n_builds_; }

    /// Checkpoint: every particle's tangential springs, the positions the
    /// broad-phase grid was built at (restore builds it from them again)
    /// and the ice load of the last compute().
    void save(particles::StateWriter &w, const std::string &prefix) const;
    void restore(const particles::StateReader &r, const std::string &prefix,
                 std::size_t n_particles);

  private:
    struct Candidate
    {
      ClosestPoint  cp;
      std::uint32_t triangle;
      std::uint32_t feature_id; ///< triangle, edge or node id
      double        distance;
    };
    struct Contact
    {
      Vec3          force;   ///< on the particle
      Vec3          point;   ///< contact point on the surface
      Vec3          weights; ///< barycentric on the triangle
      std::uint32_t triangle;
      double        normal_force;
      double        overlap;
    };
    /// Tangential spring of one contact, matched from step to step by normal.
    struct History
    {
      Vec3 normal = Vec3::Zero();
      Vec3 xi     = Vec3::Zero();
      bool used   = false;
    };

    bool needs_rebuild(double r_max) const;
    void build_grid(double r_max, const std::vector<Vec3> &position);
    std::size_t cell_of(const Vec3 &x) const; ///< npos outside the grid
    int  gather_candidates(const Vec3 &x, double r, Candidate *out, int capacity) const;
    int  cull(const Vec3 &x, Candidate *c, int n) const;

    const TriangleSurface &surface_;
    double skin_;

    // broad phase: uniform grid (CSR) over the surface, triangles inserted
    // into every cell their box grown by r_max + skin touches
    Vec3   origin_ = Vec3::Zero();
    double cell_   = 0.0;
    std::array<std::size_t, 3> dims_{{0, 0, 0}};
    std::vector<std::uint32_t> cell_start_, cell_triangles_;
    std::vector<Vec3>          built_position_;
    double                     built_r_max_ = 0.0;

    std::vector<std::array<History, max_contacts>> history_;
    std::vector<std::array<Contact, max_contacts>> contacts_;
    std::vector<std::uint8_t>                      n_contacts_of_;

    std::vector<Vec3>   node_force_;
    Vec3        resultant_     = Vec3::Zero();
    Vec3        moment_origin_ = Vec3::Zero(); ///< sum of point x force, about 0
    std::size_t n_contacts_ = 0, n_dropped_ = 0, n_builds_ = 0;
    double      max_overlap_ = 0.0;
    std::size_t deepest_     = 0;
  };
} // namespace floe::contact
