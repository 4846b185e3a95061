#include "simulation/virtual_lab.h"

#include "particles/hcp_lattice.h"
#include "simulation/lab_analysis.h"

#include <cmath>
#include <limits>

namespace floe::simulation
{
  using particles::Vec3;

  LabGeometry build_lab(const CaseParameters &c, particles::ParticleStorage &p,
                        particles::BondList &bonds, contact::Walls &walls)
  {
    LabGeometry       g;
    particles::HcpBox box;
    box.lower         = Vec3::Zero();
    box.upper         = Vec3(c.size[0], c.size[1], c.size[2]);
    box.diameter      = c.diameter;
    box.stacking_axis = 2;
    const std::size_t first =
      particles::add_hcp_particles(p, box, c.dem_density, c.sph_mass());
    if (c.has("bonds"))
      particles::bond_touching_pairs(p, bonds, c.bond, first);
    bonds.finalize(p.n_particles());

    Vec3 lo = p.position[0], hi = p.position[0];
    for (const Vec3 &x : p.position)
      {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
      }
    const double r = 0.5 * c.diameter;
    contact::Wall w;
    if (c.test == LabTest::uniaxial_compression)
      {
        // Plates touch the end spheres: no initial overlap, no initial gap.
        w.name   = "bottom plate";
        w.shape  = contact::WallShape::plane;
        w.point  = Vec3(0, 0, lo.z() - r);
        w.normal = Vec3::UnitZ();
        walls.add(w);
        w.name     = "top plate";
        w.point    = Vec3(0, 0, hi.z() + r);
        w.normal   = -Vec3::UnitZ();
        w.velocity = Vec3(0, 0, -c.loading_speed);
        g.loading_wall = walls.add(w);
        g.length0 = (hi.z() - lo.z()) + 2 * r;
        g.area    = c.size[0] * c.size[1];
        // Middle third of the specimen for the lateral strain.
        const double z0 = lo.z() + (hi.z() - lo.z()) / 3.0, z1 = lo.z() + 2 * (hi.z() - lo.z()) / 3.0;
        for (std::size_t i = first; i < p.n_particles(); ++i)
          if (p.position[i].z() >= z0 && p.position[i].z() <= z1)
            g.mid_section.push_back(std::uint32_t(i));
        g.lateral0 = 1.0;
        g.lateral0 = lab_lateral_strain(g, p) + 1.0; // mean radial distance
      }
    else
      {
        const double xc = 0.5 * (lo.x() + hi.x());
        // Each cylinder (axis y at x = xa) is placed so that it just touches
        // the nearest sphere under (or over) it: the lattice need not have a
        // column exactly at the support, and the test starts without a gap
        // or an overlap.
        auto touching_height = [&](double xa, double R, bool below) {
          double z = below ? std::numeric_limits<double>::max() : -std::numeric_limits<double>::max();
          for (std::size_t i = first; i < p.n_particles(); ++i)
            {
              const double dx = p.position[i].x() - xa, reach = R + p.radius[i];
              if (std::abs(dx) >= reach)
                continue;
              const double dz = std::sqrt(reach * reach - dx * dx);
              z = below ? std::min(z, p.position[i].z() - dz) : std::max(z, p.position[i].z() + dz);
            }
          return z;
        };
        w.shape  = contact::WallShape::cylinder;
        w.normal = Vec3::UnitY();
        w.name   = "left support";
        w.radius = c.roller_radius;
        w.point  = Vec3(xc - 0.5 * c.span, 0, touching_height(xc - 0.5 * c.span, c.roller_radius, true));
        walls.add(w);
        w.name  = "right support";
        w.point = Vec3(xc + 0.5 * c.span, 0, touching_height(xc + 0.5 * c.span, c.roller_radius, true));
        walls.add(w);
        w.name     = "indenter";
        w.radius   = c.indenter_radius;
        w.point    = Vec3(xc, 0, touching_height(xc, c.indenter_radius, false));
        w.velocity = Vec3(0, 0, -c.loading_speed);
        g.loading_wall = walls.add(w);
        g.width  = c.size[1];
        g.height = c.size[2];
        g.span   = c.span;
      }
    return g;
  }

  double lab_load(const LabGeometry &g, const contact::Walls &walls)
  {
    return walls[g.loading_wall].reaction.z() * (walls[g.loading_wall].velocity.z() < 0 ? 1.0 : -1.0);
  }

  double lab_displacement(const LabGeometry &g, const contact::Walls &walls)
  {
    return -walls[g.loading_wall].displacement.z();
  }

  double lab_lateral_strain(const LabGeometry &g, const particles::ParticleStorage &p)
  {
    if (g.mid_section.empty())
      return 0.0;
    double cx = 0, cy = 0;
    for (auto i : g.mid_section)
      {
        cx += p.position[i].x();
        cy += p.position[i].y();
      }
    cx /= g.mid_section.size();
    cy /= g.mid_section.size();
    double mean = 0;
    for (auto i : g.mid_section)
      mean += std::hypot(p.position[i].x() - cx, p.position[i].y() - cy);
    mean /= g.mid_section.size();
    return mean / g.lateral0 - 1.0;
  }

  LabResult analyse_lab(const CaseParameters &c, const LabGeometry &g,
                        const std::vector<double> &disp,
                        const std::vector<double> &load,
                        const std::vector<double> &lateral)
  {
    LabResult res;
    res.test = c.test;
    if (load.empty())
      return res;
    const std::size_t peak   = index_of_peak(load);
    res.peak_load            = load[peak];
    res.displacement_at_peak = disp[peak];
    const LinearFit fit      = fit_loading_branch(disp, load);
    res.fit_r2               = fit.r2;
    res.fit_points           = fit.n_points;
    if (c.test == LabTest::uniaxial_compression)
      {
        res.compressive_strength = res.peak_load / g.area;
        res.strain_at_peak       = res.displacement_at_peak / g.length0;
        // eq 11: E_c = F / (eps a^2) on the linear part: slope dF/d(dl) l / a^2
        res.compressive_modulus = fit.slope * g.length0 / g.area;
        // Poisson: lateral against axial strain over the same window.
        std::size_t first = 0;
        while (first < peak && load[first] < 0.1 * load[peak])
          ++first;
        std::size_t last = first;
        while (last <= peak && load[last] <= 0.5 * load[peak])
          ++last;
        std::vector<double> axial(disp.size());
        for (std::size_t k = 0; k < disp.size(); ++k)
          axial[k] = disp[k] / g.length0;
        const LinearFit lat = fit_linear(axial, lateral, first, last);
        res.poissons_ratio  = lat.slope; // lateral grows as the specimen shortens
      }
    else
      {
        const double L = g.span, b = g.width, h = g.height;
        // eq 19 generalised to a b x h section: E_b = L^3 F / (4 b h^3 da)
        res.flexural_modulus  = std::pow(L, 3) / (4.0 * b * h * h * h) * fit.slope;
        res.flexural_strength = 3.0 * res.peak_load * L / (2.0 * b * h * h);
        res.strain_at_peak    = 6.0 * h * res.displacement_at_peak / (L * L);
      }
    return res;
  }
} // namespace floe::simulation
