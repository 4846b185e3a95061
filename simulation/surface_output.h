// ParaView output of the structure's contact surfaces as the particles see
// them: one .vtu per snapshot and group (triangles at their current
// position, the normal contact pressure on each triangle and the contact
// force on each node) and one .pvd per group. deal.II's DataOutBase with
// triangle patches, as the particle output uses point patches.
#pragma once

#include "contact/surface_coupling.h"

#include <string>
#include <utility>
#include <vector>

namespace floe::simulation
{
  class SurfaceOutput
  {
  public:
    /// Files go to directory/<group>_NNNNN.vtu and directory/<group>.pvd.
    explicit SurfaceOutput(std::string directory);
    void write(const contact::SurfaceCoupling &c, double t);

    /// Per group, its .pvd record; restore_records continues them after a
    /// restart (rewriting each .pvd without what a killed run wrote past it).
    using Records = std::vector<std::pair<std::string, std::vector<std::pair<double, std::string>>>>;
    const Records &records() const { return records_; }
    void restore_records(const Records &records);

  private:
    void write_pvd(const Records::value_type &group) const;
    std::string directory_;
    Records     records_;
  };
} // namespace floe::simulation
