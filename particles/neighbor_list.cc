#include "particles/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace floe::particles
{
  void NeighborList::build(const ParticleStorage &p, const std::vector<double> &reach)
  {
    const std::size_t n = p.n_particles();
    ++n_builds_;
    drift_bound_ = 0.0;
    position_at_build_.assign(p.position.begin(), p.position.end());
    row_start_.assign(n + 1, 0);
    neighbor_.clear();
    if (n == 0)
      return;

    Vec3   lo = p.position[0], hi = p.position[0];
    double r_max = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      {
        if (!p.position[i].allFinite())
          throw std::runtime_error("particle " + std::to_string(i) +
                                   " has a non-finite position");
        lo    = lo.cwiseMin(p.position[i]);
        hi    = hi.cwiseMax(p.position[i]);
        r_max = std::max(r_max, reach[i]);
      }
    const double cell = 2.0 * r_max + skin_;
    int          dims[3];
    auto grid_cells = [&]() {
      for (int d = 0; d < 3; ++d)
        dims[d] = std::max(1, int(std::min(std::floor((hi[d] - lo[d]) / cell), 1e6)) + 1);
      return std::size_t(dims[0]) * dims[1] * dims[2];
    };
    std::size_t       n_cells   = grid_cells();
    const std::size_t max_cells = 64 * n + 1024;
    n_clamped_ = 0;
    if (n_cells > max_cells)
      {
        // A few particles far from the rest (a fragment thrown clear of a
        // breaking floe and drifting away) would make the grid of the whole
        // bounding box huge. The grid then covers the bulk only: per axis
        // the 0.1 to 99.9 percentile of the coordinates widened by one cell
        // (and at most max_cells cells in all), and every particle outside
        // it is put in the nearest boundary cell. Clamping a coordinate
        // into a range never lengthens the distance between two particles
        // along it, so every pair within reach still shares or neighbours a
        // cell: the list stays exact, only the outliers' rows cost more.
        std::vector<double> coordinate(n);
        const std::size_t   k_lo = n / 1000, k_hi = n - 1 - n / 1000;
        for (int d = 0; d < 3; ++d)
          {
            for (std::size_t i = 0; i < n; ++i)
              coordinate[i] = p.position[i][d];
            std::nth_element(coordinate.begin(), coordinate.begin() + k_lo, coordinate.end());
            const double q_lo = coordinate[k_lo];
            std::nth_element(coordinate.begin(), coordinate.begin() + k_hi, coordinate.end());
            lo[d] = std::max(lo[d], q_lo - cell);
            hi[d] = std::min(hi[d], coordinate[k_hi] + cell);
          }
        n_cells = grid_cells();
        if (n_cells > max_cells)
          {
            // Still too many (the bulk itself is spread out): shorten every
            // axis by the same factor.
            const double shrink = std::cbrt(double(max_cells) / double(n_cells));
            for (int d = 0; d < 3; ++d)
              dims[d] = std::max(1, int(dims[d] * shrink));
            n_cells = std::size_t(dims[0]) * dims[1] * dims[2];
          }
        for (std::size_t i = 0; i < n; ++i)
          for (int d = 0; d < 3; ++d)
            if (p.position[i][d] < lo[d] || p.position[i][d] >= lo[d] + dims[d] * cell)
              {
                ++n_clamped_;
                break;
              }
      }

    // Counting sort of particles into cells.
    particle_cell_.resize(n);
    cell_start_.assign(n_cells + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      {
        int c[3];
        for (int d = 0; d < 3; ++d)
          c[d] = int(std::clamp(std::floor((p.position[i][d] - lo[d]) / cell), 0.0,
                                double(dims[d] - 1)));
        particle_cell_[i] = (std::uint32_t(c[2]) * dims[1] + c[1]) * dims[0] + c[0];
        ++cell_start_[particle_cell_[i] + 1];
      }
    for (std::size_t c = 0; c < n_cells; ++c)
      cell_start_[c + 1] += cell_start_[c];
    cell_particle_.resize(n);
    {
      std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
      for (std::size_t i = 0; i < n; ++i)
        cell_particle_[fill[particle_cell_[i]]++] = std::uint32_t(i);
    }

    // Two passes (count, then fill) so the rows are built in parallel and
    // the result does not depend on the thread count.
    row_count_.assign(n, 0);
    auto visit = [&](std::size_t i, auto &&emit) {
      const std::uint32_t ci = particle_cell_[i];
      const int cx = ci % dims[0], cy = (ci / dims[0]) % dims[1],
                cz = ci / (dims[0] * dims[1]);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            {
              const int x = cx + dx, y = cy + dy, z = cz + dz;
              if (x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] ||
                  z >= dims[2])
                continue;
              const std::uint32_t c = (std::uint32_t(z) * dims[1] + y) * dims[0] + x;
              for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
                {
                  const std::uint32_t j = cell_particle_[k];
                  if (j <= i)
                    continue;
                  const double cut = reach[i] + reach[j] + skin_;
                  if ((p.position[j] - p.position[i]).squaredNorm() < cut * cut)
                    emit(j);
                }
            }
    };
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i)
      {
        std::uint32_t count = 0;
        visit(i, [&](std::uint32_t) { ++count; });
        row_count_[i] = count;
      }
    for (std::size_t i = 0; i < n; ++i)
      row_start_[i + 1] = row_start_[i] + row_count_[i];
    neighbor_.resize(row_start_[n]);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i)
      {
        std::uint32_t k = row_start_[i];
        visit(i, [&](std::uint32_t j) { neighbor_[k++] = j; });
        std::sort(neighbor_.begin() + row_start_[i],
                  neighbor_.begin() + row_start_[i + 1]);
      }
  }

  bool NeighborList::needs_rebuild(const ParticleStorage &p, double max_step)
  {
    if (position_at_build_.size() != p.n_particles())
      return true;
    drift_bound_ += max_step;
    const double half_skin = 0.5 * skin_;
    if (drift_bound_ < half_skin)
      return false;
    double max2 = 0.0;
    const std::size_t n = p.n_particles();
#pragma omp parallel for schedule(static) reduction(max : max2)
    for (std::size_t i = 0; i < n; ++i)
      max2 = std::max(max2, (p.position[i] - position_at_build_[i]).squaredNorm());
    // The exact drift is now known; restart the cheap bound from it.
    drift_bound_ = std::sqrt(max2);
    return drift_bound_ >= half_skin;
  }

  void NeighborList::save(StateWriter &w, const std::string &prefix) const
  {
    w.put(prefix + "/row_start", row_start_);
    w.put(prefix + "/neighbor", neighbor_);
    w.put(prefix + "/position_at_build", position_at_build_);
    w.put(prefix + "/drift_bound", drift_bound_);
    w.put_count(prefix + "/n_builds", n_builds_);
  }

  void NeighborList::restore(const StateReader &r, const std::string &prefix)
  {
    r.get(prefix + "/row_start", row_start_);
    r.get(prefix + "/neighbor", neighbor_);
    r.get(prefix + "/position_at_build", position_at_build_);
    drift_bound_ = r.get_double(prefix + "/drift_bound");
    n_builds_    = r.get_count(prefix + "/n_builds");
    const std::size_t n = position_at_build_.size();
    const bool never_built = row_start_.empty() && n == 0;
    if (!never_built && (row_start_.size() != n + 1 || row_start_.back() != neighbor_.size()))
      throw StateError("'" + prefix + "': the stored neighbour rows do not fit its pairs");
  }
} // namespace floe::particles
