// Cell-list neighbour search with a Verlet skin. The list is a half list
// (j > i) in compressed-row form, rows sorted by j, so it is deterministic
// and the contact history can be carried from one build to the next by a
// merge. It is rebuilt only when some particle has moved more than half the
// skin since the last build.
#pragma once

#include "particles/particle_storage.h"
#include "particles/state_archive.h"

#include <cstdint>
#include <vector>

namespace floe::particles
{
  class NeighborList
  {
  public:
    /// skin: extra distance beyond r_i + r_j kept in the list (m).
    explicit NeighborList(double skin = 0.0) : skin_(skin) {}

    void   set_skin(double skin) { skin_ = skin; }
    double skin() const { return skin_; }

    /// Build from scratch: pairs with |x_i - x_j| < r_i + r_j + skin.
    void build(const ParticleStorage &p) { build(p, p.radius); }
    /// The same with another reach per particle than its DEM radius: pairs
    /// with |x_i - x_j| < reach_i + reach_j + skin (SPH: reach = h, so the
    /// list holds the kernel support 2h plus the skin).
    void build(const ParticleStorage &p, const std::vector<double> &reach);

    /// True if a particle moved more than skin/2 since the last build. The
    /// caller passes the largest displacement of the last step so that the
    /// full scan is only made when a cheap bound says it might be needed.
    bool needs_rebuild(const ParticleStorage &p, double max_step);

    std::size_t n_pairs() const { return neighbor_.size(); }
    std::size_t n_builds() const { return n_builds_; }
    /// Particles that the last build found far from the rest and put in
    /// the boundary cells of a grid around the bulk (0 when the grid
    /// covers every particle).
    std::size_t n_clamped() const { return n_clamped_; }
    /// Row i holds the neighbours j > i of particle i in [row_begin(i), row_begin(i+1)).
    std::uint32_t row_begin(std::size_t i) const { return row_start_[i]; }
    std::uint32_t neighbor(std::size_t k) const { return neighbor_[k]; }
    const std::vector<std::uint32_t> &row_starts() const { return row_start_; }
    const std::vector<std::uint32_t> &neighbors() const { return neighbor_; }

    /// Checkpoint: the list, the positions it was built at and the drift
    /// bound, so that a restarted run rebuilds on the same steps as an
    /// uninterrupted one (the cell grid is scratch and not kept).
    void save(StateWriter &w, const std::string &prefix) const;
    void restore(const StateReader &r, const std::string &prefix);

  private:
    double                     skin_;
    std::vector<std::uint32_t> row_start_, neighbor_;
    std::vector<Vec3>          position_at_build_;
    double                     drift_bound_ = 0.0;
    std::size_t                n_builds_    = 0;
    std::size_t                n_clamped_   = 0;

    // Cell grid (reused between builds; resized only when the box grows).
    std::vector<std::uint32_t> cell_start_, cell_particle_, particle_cell_;
    std::vector<std::uint32_t> row_count_;
  };
} // namespace floe::particles
