// ParaView output of the particles: one .vtu per snapshot (points with
// velocity, radius, intact-bond count, bond stress ratio) and one .pvd
// record that lists them with their times. Written with deal.II's
// DataOutBase (zero-dimensional patches, as deal.II's own particle output).
#pragma once

#include "particles/bond_list.h"
#include "particles/particle_storage.h"
#include "particles/sph.h"

#include <string>
#include <utility>
#include <vector>

namespace floe::simulation
{
  class ParticleOutput
  {
  public:
    /// Files go to directory/<basename>_NNNNN.vtu and directory/<basename>.pvd.
    ParticleOutput(std::string directory, std::string basename = "particles");

    /// Write one snapshot at simulated time t; returns the .vtu file name.
    /// With sph, every node also carries its SPH density and pressure (0
    /// where it has no SPH part); water and boundary particles are told
    /// apart by "material" (1 water, 2 boundary).
    std::string write(const particles::ParticleStorage &p,
                      const particles::BondList *bonds, double t,
                      const particles::Sph *sph = nullptr);
    std::size_t n_snapshots() const { return records_.size(); }

    /// The .pvd record: (time, .vtu name) of every snapshot so far.
    using Records = std::vector<std::pair<double, std::string>>;
    const Records &records() const { return records_; }
    /// Continue after a restart: take the records a checkpoint kept and
    /// rewrite the .pvd with them, dropping snapshots a killed run wrote
    /// after its last checkpoint (the next write() reuses their numbers).
    void restore_records(const Records &records);

  private:
    void write_pvd() const;
    std::string directory_, basename_;
    std::vector<std::pair<double, std::string>> records_;
    std::vector<int>    bond_count_;
    std::vector<double> stress_ratio_;
  };
} // namespace floe::simulation
