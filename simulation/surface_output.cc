#include "simulation/surface_output.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/grid/reference_cell.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <tuple>

namespace floe::simulation
{
  SurfaceOutput::SurfaceOutput(std::string directory)
    : directory_(std::move(directory))
  {}

  void SurfaceOutput::write(const contact::SurfaceCoupling &c, double t)
  {
    using namespace dealii;
    const contact::TriangleSurface &s = c.triangles();
    const std::vector<double> pressure = c.contact().triangle_pressure();
    const auto &force    = c.contact().node_forces();
    // One patch per triangle; data per patch vertex: pressure (constant on
    // the triangle), then the nodal contact force (3 components).
    std::vector<DataOutBase::Patch<2, 3>> patches(s.n_triangles());
    for (std::size_t k = 0; k < s.n_triangles(); ++k)
      {
        auto &p          = patches[k];
        p.reference_cell = ReferenceCells::Triangle;
        p.n_subdivisions = 1;
        p.patch_index    = k;
        p.data.reinit(4, 3);
        for (unsigned v = 0; v < 3; ++v)
          {
            const std::uint32_t node = s.triangles[k][v];
            for (unsigned d = 0; d < 3; ++d)
              p.vertices[v][d] = s.position[node][d];
            p.data(0, v) = pressure.size() == s.n_triangles() ? pressure[k] : 0.0;
            for (unsigned d = 0; d < 3; ++d)
              p.data(1 + d, v) = force.size() == s.n_nodes() ? force[node][d] : 0.0;
          }
      }
    const std::vector<std::string> names = {"contact_pressure", "node_force_x", "node_force_y",
                                            "node_force_z"};
    const std::vector<std::tuple<unsigned int, unsigned int, std::string,
                                 DataComponentInterpretation::DataComponentInterpretation>>
      vectors = {{1, 3, "node_force", DataComponentInterpretation::component_is_part_of_vector}};
    auto it = records_.begin();
    for (; it != records_.end() && it->first != c.name(); ++it)
      ;
    if (it == records_.end())
      {
        records_.push_back({c.name(), {}});
        it = records_.end() - 1;
      }
    std::ostringstream name;
    name << c.name() << "_" << std::setw(5) << std::setfill('0') << it->second.size() << ".vtu";
    {
      std::ofstream out(directory_ + "/" + name.str());
      DataOutBase::VtkFlags flags;
      flags.time = t;
      DataOutBase::write_vtu(patches, names, vectors, flags, out);
    }
    it->second.push_back({t, name.str()});
    write_pvd(*it);
  }

  void SurfaceOutput::write_pvd(const Records::value_type &group) const
  {
    const std::string pvd = directory_ + "/" + group.first + ".pvd";
    {
      std::ofstream out(pvd + ".tmp");
      dealii::DataOutBase::write_pvd_record(out, group.second);
    }
    std::rename((pvd + ".tmp").c_str(), pvd.c_str());
  }

  void SurfaceOutput::restore_records(const Records &records)
  {
    records_ = records;
    for (const auto &g : records_)
      write_pvd(g);
  }
} // namespace floe::simulation
