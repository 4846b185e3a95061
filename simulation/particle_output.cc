#include "simulation/particle_output.h"

#include <deal.II/base/data_out_base.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <tuple>

namespace floe::simulation
{
  ParticleOutput::ParticleOutput(std::string directory, std::string basename)
    : directory_(std::move(directory)), basename_(std::move(basename))
  {}

  std::string ParticleOutput::write(const particles::ParticleStorage &p,
                                    const particles::BondList *bonds, double t,
                                    const particles::Sph *sph)
  {
    using namespace dealii;
    if (bonds)
      {
        bonds->intact_count(bond_count_);
        bonds->max_stress_ratio(stress_ratio_);
      }
    const std::size_t n = p.n_particles();
    // data rows: vx vy vz |v| radius bonds stress_ratio omega_mag material
    const unsigned int n_data = sph ? 11 : 9;
    std::vector<DataOutBase::Patch<0, 3>> patches(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        auto &patch       = patches[i];
        patch.vertices[0] = Point<3>(p.position[i].x(), p.position[i].y(), p.position[i].z());
        patch.patch_index = i;
        patch.data.reinit(n_data, 1);
        patch.data(0, 0) = p.velocity[i].x();
        patch.data(1, 0) = p.velocity[i].y();
        patch.data(2, 0) = p.velocity[i].z();
        patch.data(3, 0) = p.velocity[i].norm();
        patch.data(4, 0) = p.radius[i];
        patch.data(5, 0) = bonds ? bond_count_[i] : 0;
        patch.data(6, 0) = bonds ? stress_ratio_[i] : 0;
        patch.data(7, 0) = p.angular_velocity[i].norm();
        patch.data(8, 0) = p.material_id[i];
        if (sph)
          {
            const bool has = sph->kind(i) != particles::SphKind::none;
            patch.data(9, 0)  = has ? sph->density(i) : 0.0;
            patch.data(10, 0) = has ? sph->pressure(i) : 0.0;
          }
      }
    std::vector<std::string> names = {"velocity", "velocity", "velocity",
                                      "speed", "radius", "intact_bonds",
                                      "bond_stress_ratio", "spin", "material"};
    if (sph)
      {
        names.push_back("sph_density");
        names.push_back("sph_pressure");
      }
    std::vector<std::tuple<unsigned int, unsigned int, std::string,
                           DataComponentInterpretation::DataComponentInterpretation>>
      vectors = {{0, 2, "velocity", DataComponentInterpretation::component_is_part_of_vector}};

    std::ostringstream name;
    name << basename_ << "_" << std::setw(5) << std::setfill('0') << records_.size() << ".vtu";
    const std::string path = directory_ + "/" + name.str();
    {
      // Write to a temporary file first so a killed run never leaves a
      // half-written snapshot under the final name.
      const std::string tmp = path + ".tmp";
      std::ofstream     out(tmp);
      DataOutBase::VtkFlags flags(t, records_.size());
      DataOutBase::write_vtu(patches, names, vectors, flags, out);
      out.close();
      std::rename(tmp.c_str(), path.c_str());
    }
    records_.emplace_back(t, name.str());
    write_pvd();
    return path;
  }

  void ParticleOutput::write_pvd() const
  {
    const std::string pvd = directory_ + "/" + basename_ + ".pvd";
    std::ofstream     out(pvd + ".tmp");
    dealii::DataOutBase::write_pvd_record(out, records_);
    out.close();
    std::rename((pvd + ".tmp").c_str(), pvd.c_str());
  }

  void ParticleOutput::restore_records(const Records &records)
  {
    records_ = records;
    write_pvd();
  }
} // namespace floe::simulation
