#include "particles/hcp_lattice.h"

#include "particles/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <random>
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

  std::vector<Vec3> hcp_grain_positions(const HcpBox &box, const HcpGrains &grains)
  {
    if (box.stacking_axis != 2)
      throw std::invalid_argument("HCP grains: the layers must be normal to z");
    const double g = grains.grain_size, D = box.diameter;
    if (!(g >= 2.0 * D))
      throw std::invalid_argument("HCP grains: the grain size must be at least two diameters");
    const Vec3   ext = box.upper - box.lower;
    const double eps = 1e-9 * D;
    // Seeds on a jittered grid (+-0.4 g) that covers the plan with one row
    // of grains beyond each edge; an angle and an offset per grain.
    std::mt19937_64 rng(grains.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int nx = int(std::ceil(ext.x() / g)) + 3, ny = int(std::ceil(ext.y() / g)) + 3;
    struct Grain
    {
      double x, y, angle, ox, oy;
    };
    std::vector<Grain> seeds;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        {
          Grain s;
          s.x     = box.lower.x() + (i - 1 + 0.5 + 0.8 * (unit(rng) - 0.5)) * g;
          s.y     = box.lower.y() + (j - 1 + 0.5 + 0.8 * (unit(rng) - 0.5)) * g;
          s.angle = unit(rng) * M_PI / 3.0;
          s.ox    = unit(rng) * D;
          s.oy    = unit(rng) * D;
          seeds.push_back(s);
        }
    const auto nearest = [&](double x, double y) {
      // The nearest seed lies within two grid cells of the point's cell.
      const int ci = int(std::floor((x - box.lower.x()) / g)) + 1, cj = int(std::floor((y - box.lower.y()) / g)) + 1;
      std::size_t best = 0;
      double      d2   = 1e300;
      for (int j = std::max(0, cj - 2); j <= std::min(ny - 1, cj + 2); ++j)
        for (int i = std::max(0, ci - 2); i <= std::min(nx - 1, ci + 2); ++i)
          {
            const Grain &s = seeds[std::size_t(i + nx * j)];
            const double e = (x - s.x) * (x - s.x) + (y - s.y) * (y - s.y);
            if (e < d2)
              d2 = e, best = std::size_t(i + nx * j);
          }
      return best;
    };
    // Each grain's lattice over a square of 4 g about its seed (its Voronoi
    // cell lies within 1.9 g of the seed), turned and shifted, kept where
    // the grain is the nearest and inside the box.
    // Points of a grain's lattice just beyond its cell (within one D of the
    // boundary) are kept aside: the second pass below fills the boundary's
    // gaps with them.
    std::vector<Vec3> x, spill;
    for (std::size_t k = 0; k < seeds.size(); ++k)
      {
        const Grain &s = seeds[k];
        HcpBox local;
        local.diameter = D;
        local.lower    = Vec3(-2.0 * g, -2.0 * g, 0.0);
        local.upper    = Vec3(2.0 * g, 2.0 * g, ext.z());
        const double c = std::cos(s.angle), sn = std::sin(s.angle);
        for (const Vec3 &q : hcp_positions(local))
          {
            const double lx = q.x() + s.ox, ly = q.y() + s.oy;
            const double px = s.x + c * lx - sn * ly, py = s.y + sn * lx + c * ly;
            if (px < box.lower.x() - eps || px > box.upper.x() + eps || py < box.lower.y() - eps ||
                py > box.upper.y() + eps)
              continue;
            const std::size_t m = nearest(px, py);
            if (m == k)
              x.emplace_back(px, py, box.lower.z() + q.z());
            else if (std::hypot(px - s.x, py - s.y) - std::hypot(px - seeds[m].x, py - seeds[m].y) < 2.0 * D)
              spill.emplace_back(px, py, box.lower.z() + q.z());
          }
      }
    // Across the boundaries: drop the later of two centres closer than
    // min_distance D, the cells' own points first, then the spilled ones
    // where they fit. A centre is dropped only by one that is kept, so in
    // order: every kept centre drops its later neighbours within reach.
    x.insert(x.end(), spill.begin(), spill.end());
    ParticleStorage points;
    for (const Vec3 &q : x)
      points.add(q, 0.5 * D, 1.0);
    NeighborList list(0.0); // pairs closer than D, row i holding j > i
    list.build(points);
    const double dmin2 = grains.min_distance * grains.min_distance * D * D;
    std::vector<char> dropped(x.size(), 0);
    std::vector<Vec3> kept;
    for (std::size_t i = 0; i < x.size(); ++i)
      {
        if (dropped[i])
          continue;
        kept.push_back(x[i]);
        for (std::uint32_t k = list.row_begin(i); k < list.row_begin(i + 1); ++k)
          if ((x[list.neighbor(k)] - x[i]).squaredNorm() < dmin2)
            dropped[list.neighbor(k)] = 1;
      }
    return kept;
  }

  std::size_t add_spheres(ParticleStorage &p, const std::vector<Vec3> &centres, double diameter,
                          double dem_density, double sph_mass, int material)
  {
    const std::size_t first = p.n_particles();
    const double      r     = 0.5 * diameter;
    const double      m     = dem_density * 4.0 / 3.0 * M_PI * r * r * r;
    for (const Vec3 &x : centres)
      p.add(x, r, m, sph_mass, material);
    return first;
  }

  std::size_t add_hcp_particles(ParticleStorage &p, const HcpBox &box,
                                double dem_density, double sph_mass,
                                int material)
  {
    return add_spheres(p, hcp_positions(box), box.diameter, dem_density, sph_mass, material);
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

  SheetLayers sheet_layers(double thickness, double diameter)
  {
    SheetLayers l;
    const double layer = diameter * std::sqrt(2.0 / 3.0);
    const double n     = std::round((thickness - diameter) / layer) + 1.0;
    l.n      = n >= 1.0 ? unsigned(n) : 0u;
    l.misfit = std::abs((n - 1.0) * layer + diameter - thickness);
    // The centres span (n - 1) layers; a part-per-million margin keeps the
    // last layer inside the filled box against round-off.
    l.centres = l.n > 0 ? (n - 1.0) * layer * (1 + 1e-6) + 1e-9 : 0.0;
    return l;
  }
} // namespace floe::particles
