// ParaView output of the structure: one .vtu per snapshot (displacement,
// velocity, von Mises stress, on the deformed-shape-ready undeformed mesh:
// use ParaView's "Warp By Vector" on displacement) listed with its time in
// a .pvd record; and the natural mode shapes in one modes.vtu.
#pragma once

#include "structure/structure.h"

#include <string>
#include <utility>
#include <vector>

namespace floe::structure
{
  class StructureOutput
  {
  public:
    /// Files go to directory/<basename>_NNNNN.vtu and directory/<basename>.pvd.
    StructureOutput(std::string directory, std::string basename = "structure");

    /// Write one snapshot at simulated time t; returns the .vtu file name.
    std::string write(const Structure &s, double t);
    std::size_t n_snapshots() const { return records_.size(); }

    /// The .pvd record; restore_records continues it after a restart
    /// (rewriting the .pvd without what a killed run wrote past it).
    using Records = std::vector<std::pair<double, std::string>>;
    const Records &records() const { return records_; }
    void restore_records(const Records &records);

  private:
    void write_pvd() const;
    std::string directory_, basename_;
    std::vector<std::pair<double, std::string>> records_;
  };

  /// The computed mode shapes as fields mode_01_<f>Hz ... of one .vtu
  /// (mass-normalised, so scale them in ParaView); returns its path.
  std::string write_modes(const Structure &s, const std::string &directory);

  /// Von Mises stress of the displacement u, one value per cell (the
  /// average over its quadrature points) (Pa).
  std::vector<double> von_mises_per_cell(const Structure &s, const Vector &u);
} // namespace floe::structure
