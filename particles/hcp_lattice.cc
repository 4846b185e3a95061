#include "particles/hcp_lattice.h"

#include "particles/neighbor_list.h"

#include <cmath>
#include <stdexcept>

namespace floe::particles
{
  std::vector<Vec3> hcp_positions(const HcpBox &box)
  {
    if (!(box.diameter > 0.0))
      throw std::invalid_argument("HCP lattice: the diameter must be positive");
    const int s = box.stacking_axis;
    if (box.row_axis == s || box.row_axis < -1 || box.row_axis > 2)
      throw std::invalid_argument("HCP lattice: the row axis must lie in the layers");
    const int a = box.row_axis >= 0 ? box.row_axis : (s + 1) % 3, b = 3 - s - a;
    const Vec3   ext = box.upper - box.lower;
    const double D   = box.diameter;
    const double eps = 1e-9 * D;
    if (ext.minCoeff() < -eps)
      throw std::invalid_argument("HCP lattice: upper corner below lower corner");
    const double row = D * std::sqrt(3.0) / 2.0;   // row spacing in a layer
    const double lay = D * std::sqrt(2.0 / 3.0);   // layer spacing
    const int n_layers = int(std::floor((ext[s] + eps) / lay)) + 1;
    std::vector<Vec3> x;
    for (int k = 0; k < n_layers; ++k)
      {
        // B layers sit over the triangle centres of A layers.
        const double off_a = (k % 2) ? 0.5 * D : 0.0;
        const double off_b = (k % 2) ? row / 3.0 : 0.0;
        for (int r = 0;; ++r)
          {
            const double yb = off_b + r * row;
            if (yb > ext[b] + eps)
              break;
            const double shift = (r % 2) ? 0.5 * D : 0.0;
            for (int c = 0;; ++c)
              {
                double xa = off_a + shift + c * D;
                // Wrap the doubled shift back so every row starts near 0.
                if (off_a + shift >= D - eps)
                  xa -= D;
                if (xa > ext[a] + eps)
                  break;
                Vec3 pnt;
                pnt[s] = k * lay;
                pnt[a] = xa;
                pnt[b] = yb;
                x.push_back(box.lower + pnt);
              }
          }
      }
    return x;
  }

  std::size_t add_hcp_particles(ParticleStorage &p, const HcpBox &box,
                                double dem_density, double sph_mass,
                                int material)
  {
    const std::size_t first = p.n_particles();
    const double      r     = 0.5 * box.diameter;
    const double      m     = dem_density * 4.0 / 3.0 * M_PI * r * r * r;
    for (const Vec3 &x : hcp_positions(box))
      p.add(x, r, m, sph_mass, material);
    return first;
  }

  std::size_t bond_touching_pairs(const ParticleStorage &p, BondList &bonds,
                                  const BondParameters &par, std::size_t first,
                                  double tolerance)
  {
    double r_max = 0.0;
    for (std::size_t i = first; i < p.n_particles(); ++i)
      r_max = std::max(r_max, p.radius[i]);
    NeighborList list(2.0 * tolerance * r_max);
    list.build(p);
    std::size_t added = 0;
    for (std::size_t i = first; i < p.n_particles(); ++i)
      for (std::uint32_t k = list.row_begin(i); k < list.row_begin(i + 1); ++k)
        {
          const std::uint32_t j = list.neighbor(k);
          if (j < first)
            continue;
          const double gap = (p.position[j] - p.position[i]).norm() -
                             p.radius[i] - p.radius[j];
          if (gap < tolerance * 2.0 * r_max)
            {
              bonds.add(p, std::uint32_t(i), j, par);
              ++added;
            }
        }
    return added;
  }
} // namespace floe::particles
