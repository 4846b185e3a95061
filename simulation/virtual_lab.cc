#include "simulation/virtual_lab.h"

#include "particles/hcp_lattice.h"
#include "simulation/ice_packing.h"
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
      particles::add_spheres(p, ice_centres(c, box), c.diameter, c.dem_density, c.sph_mass());
    if (c.has("bonds"))
      particles::bond_touching_pairs(p, bonds, c.bond, first, ice_bond_tolerance(c));
    bonds.finalize(p.n_particles());

    Vec3 lo = p.position[0], hi = p.position[0];
    for (const Vec3 &x : p.position)
      {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
      }
    const double r = 0.5 * c.diameter;
    contact::Wall w;
    // Uniaxial tests: the middle third along the axis, for the lateral strain.
    const auto keep_mid_section = [&](const Vec3 &axis) {
      const double a0 = lo.dot(axis), a1 = hi.dot(axis);
      const double s0 = a0 + (a1 - a0) / 3.0, s1 = a0 + 2.0 * (a1 - a0) / 3.0;
      for (std::size_t i = first; i < p.n_particles(); ++i)
        if (p.position[i].dot(axis) >= s0 && p.position[i].dot(axis) <= s1)
          g.mid_section.push_back(std::uint32_t(i));
      g.lateral0 = 1.0;
      g.lateral0 = lab_lateral_strain(g, p) + 1.0; // mean distance from the axis
    };
    if (c.test == LabTest::uniaxial_tension)
      {
        const int a = c.tension_axis;
        g.axis = Vec3::Unit(a);
        // One strip per grip (a strip wider than the specimen), its whole
        // mean velocity prescribed (no free direction).
        const double depth = c.grip_depth * c.diameter;
        const double one_strip = 10.0 * (hi - lo).norm() + c.diameter;
        g.grips[0].select(p, first, p.n_particles(), g.axis, Vec3::Zero(), depth, one_strip);
        g.grips[1].select(p, first, p.n_particles(), -g.axis, Vec3::Zero(), depth, one_strip);
        const auto centroid = [&](const particles::VelocityBand &grip) {
          double s = 0.0;
          for (std::size_t i : grip.indices())
            s += p.position[i].dot(g.axis);
          return s / double(grip.indices().size());
        };
        const double c0 = centroid(g.grips[0]), c1 = centroid(g.grips[1]);
        g.length0 = c1 - c0;
        // Start in the homogeneous stretching that the grips drive (v
        // growing linearly from the fixed grip's centroid to the moving
        // one's, so both grips' means start at their velocities): a
        // specimen at rest would take the moving grip's whole momentum in
        // its first step, as an impulse on the load record and a stress wave.
        for (std::size_t i = first; i < p.n_particles(); ++i)
          p.velocity[i] = c.loading_speed * (p.position[i].dot(g.axis) - c0) / g.length0 * g.axis;
        g.area    = c.size[std::size_t((a + 1) % 3)] * c.size[std::size_t((a + 2) % 3)];
        keep_mid_section(g.axis);
        return g;
      }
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
        keep_mid_section(Vec3::UnitZ());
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
    if (g.grips[1].n_particles() > 0)
      return g.grips[1].reaction().dot(g.axis); // the pull on the ice
    return walls[g.loading_wall].reaction.z() * (walls[g.loading_wall].velocity.z() < 0 ? 1.0 : -1.0);
  }

  double lab_displacement(const LabGeometry &g, const contact::Walls &walls)
  {
    if (g.grips[1].n_particles() > 0)
      return g.grips[1].displacement().dot(g.axis); // the fixed grip's mean stays put
    return -walls[g.loading_wall].displacement.z();
  }

  void constrain_grips(const CaseParameters &c, LabGeometry &g, particles::ParticleStorage &p,
                       double dt)
  {
    g.grips[0].constrain(p, Vec3::Zero(), dt);
    g.grips[1].constrain(p, c.loading_speed * g.axis, dt);
  }

  double lab_lateral_strain(const LabGeometry &g, const particles::ParticleStorage &p)
  {
    if (g.mid_section.empty())
      return 0.0;
    // Distances from the section's own axis (the specimen's centre line).
    const auto across = [&g](const Vec3 &x) { return Vec3(x - g.axis * g.axis.dot(x)); };
    Vec3 centre = Vec3::Zero();
    for (auto i : g.mid_section)
      centre += across(p.position[i]);
    centre /= double(g.mid_section.size());
    double mean = 0;
    for (auto i : g.mid_section)
      mean += (across(p.position[i]) - centre).norm();
    mean /= g.mid_section.size();
    return mean / g.lateral0 - 1.0;
  }

  namespace
  {
    /// Slope of the lateral against the axial strain over the window of the
    /// modulus fit (10% to 50% of the peak load): Poisson's ratio up to sign.
    double lateral_slope(const LabGeometry &g, const std::vector<double> &disp,
                         const std::vector<double> &load, const std::vector<double> &lateral,
                         std::size_t peak)
    {
      std::size_t first = 0;
      while (first < peak && load[first] < 0.1 * load[peak])
        ++first;
      std::size_t last = first;
      while (last <= peak && load[last] <= 0.5 * load[peak])
        ++last;
      std::vector<double> axial(disp.size());
      for (std::size_t k = 0; k < disp.size(); ++k)
        axial[k] = disp[k] / g.length0;
      return fit_linear(axial, lateral, first, last).slope;
    }
  } // namespace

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
    if (c.test == LabTest::uniaxial_compression || c.test == LabTest::uniaxial_tension)
      {
        // eq 11: E = F / (eps a^2) on the linear part, the slope dF/d(dl)
        // times l / a^2 (tension: l the grips' gauge length).
        const double strength = res.peak_load / g.area;
        const double modulus  = fit.slope * g.length0 / g.area;
        res.strain_at_peak    = res.displacement_at_peak / g.length0;
        // Lateral strain: the specimen widens as it shortens, narrows as it lengthens.
        const double lateral_per_axial = lateral_slope(g, disp, load, lateral, peak);
        if (c.test == LabTest::uniaxial_compression)
          {
            res.compressive_strength = strength;
            res.compressive_modulus  = modulus;
            res.poissons_ratio       = lateral_per_axial;
          }
        else
          {
            res.tensile_strength = strength;
            res.tensile_modulus  = modulus;
            res.poissons_ratio   = -lateral_per_axial;
          }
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
