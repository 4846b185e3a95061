// Rubble clearing (Loading/Rubble clearing = near structure): a diagnostic
// that takes the small pieces of broken ice near the structure out of the
// run as they form (docs/validation.md, "Clearing the rubble").
//
// Why: on the JZ20-2 cone floe's sheets are crushed against a wedge of
// their own rubble that lies on the cone's face and does not ride up or
// clear around it, where in the field the broken ice is carried away
// around the cone. Whether that rubble is what keeps floe's sheets from
// failing again and again at the cusps' scale is a question a run can
// answer only if the rubble can be taken away. This is that experiment's
// tool, not a model of the ice: a cleared piece leaves the ice's momentum
// and energy balance (the energy ledger books what it takes), and the load
// it would have carried is not on the structure.
//
// What is rubble: a piece (spheres joined by intact bonds) of fewer than
// `piece_size` spheres, of which at least one sphere's surface lies within
// `reach` of a contact surface of the structure (the distance to its
// nearest triangle, Ericson's closest point). The sheet and larger floes
// stay. The search runs every `interval` of simulated time, between steps.
//
// Where it goes: each cleared piece is moved rigidly (its bonds and their
// forces unchanged) to a parking lot beside the sheet and downstream of
// the structure, in rows along the drift with gaps wider than any contact
// reach, at the height it had, so its gravity and bond energies do not
// change; there its nodes get infinite mass (inverse mass and inertia 0,
// the SPH boundary particles' convention) and zero velocity, so no force
// moves it again and the water's added mass leaves it out. Its kinetic
// energy and buoyancy potential leave the ledger as `cleared`.
#pragma once

#include "contact/triangle_surface.h"
#include "particles/bond_list.h"
#include "particles/particle_storage.h"
#include "particles/state_archive.h"

#include <cstddef>
#include <string>
#include <vector>

namespace floe::simulation
{
  using particles::Vec3;

  struct RubbleClearingParameters
  {
    bool        on         = false;
    std::size_t piece_size = 50;   ///< a piece of fewer spheres than this is rubble
    double      reach      = 2.0;  ///< m from a contact surface to a sphere's surface
    double      interval   = 0.05; ///< s between searches
  };

  /// One search that cleared something.
  struct ClearingEvent
  {
    double      time = 0.0;
    std::size_t pieces = 0, spheres = 0;
    double      mass = 0.0;    ///< kg
    Vec3        momentum = Vec3::Zero(); ///< kg m/s the pieces carried away
  };

  class RubbleClearing
  {
  public:
    /// drift: the ice's direction of travel (its horizontal part is used,
    /// normalised; std::invalid_argument if it has none, or without ice or
    /// a surface).
    /// The parking lot is laid out from the ice [0, n_ice) and the
    /// surfaces as they are now (call once the scene is built).
    RubbleClearing(const RubbleClearingParameters &par, const Vec3 &drift,
                   const particles::ParticleStorage &p, std::size_t n_ice,
                   const std::vector<const contact::TriangleSurface *> &surfaces);

    const RubbleClearingParameters &parameters() const { return par_; }
    /// True once the simulated time t has reached the next search.
    bool due(double t) const { return t >= next_search_; }

    /// The spheres of the rubble pieces now (an ice particle list, piece
    /// by piece), and sets the next search one interval on. Spheres
    /// already cleared are never found again.
    const std::vector<std::size_t> &find_rubble(const particles::ParticleStorage &p,
                                                const particles::BondList &bonds,
                                                std::size_t n_ice,
                                                const std::vector<const contact::TriangleSurface *> &surfaces,
                                                double t);
    /// Move the pieces find_rubble found to the parking lot and hold them
    /// there; logs a ClearingEvent at time t if there were any.
    void park_rubble(particles::ParticleStorage &p, double t);

    /// Per ice particle, after find_rubble: 1 + the number of its rubble
    /// piece in this search, 0 for every other particle.
    const std::vector<std::size_t> &piece_labels() const { return label_; }

    bool cleared(std::size_t i) const { return cleared_[i] != 0; }
    std::size_t n_cleared_spheres() const { return n_cleared_; }
    const std::vector<ClearingEvent> &events() const { return events_; }

    /// The clearing log as CSV (time, pieces, spheres, mass, momentum),
    /// rewritten whole so that a restarted run's file matches its state.
    void write_csv(const std::string &file) const;

    /// Checkpoint: the cleared flags, the lot's cursor, the next search
    /// and the log.
    void save(particles::StateWriter &w, const std::string &prefix) const;
    void restore(const particles::StateReader &r, const std::string &prefix);

  private:
    std::size_t root(std::size_t i);
    bool        near_structure(const Vec3 &x, double radius,
                               const std::vector<const contact::TriangleSurface *> &surfaces) const;

    RubbleClearingParameters par_;
    Vec3   along_, across_; ///< the drift and the horizontal normal to it
    // The parking lot: rows along the drift from lot_start_ (a coordinate
    // along it) over lot_length_, the first row at lot_side_ across it.
    double lot_start_ = 0.0, lot_length_ = 0.0, lot_side_ = 0.0, gap_ = 0.0;
    double r_max_ = 0.0; ///< the ice's largest radius; spheres keep their radii
    double cursor_along_ = 0.0, row_across_ = 0.0, row_depth_ = 0.0;
    double next_search_  = 0.0;

    std::vector<unsigned char> cleared_;
    std::size_t                n_cleared_ = 0;
    std::vector<ClearingEvent> events_;

    // Scratch of a search (sized once): union-find parents and piece sizes,
    // the found spheres and where each found piece starts among them.
    std::vector<std::size_t> parent_, size_, found_, piece_start_, label_;
    std::vector<unsigned char> piece_near_;
  };
} // namespace floe::simulation
