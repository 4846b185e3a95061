// A bonded DS ice block floating in SPH water (issue 4): freeboard against
// Archimedes, h (1 - rho_b/rho_w), within 5%.
//
// In SPH water the water particles cannot enter the lattice (the DS parts'
// own pressure keeps them out), so the water displaces the block's
// envelope: rho_b is the bulk density M / (A h) of the block, i.e. the
// nodal density (m_DEM + m_SPH)/V_sphere times the HCP packing fraction
// pi/(3 sqrt 2) = 0.7405 (each sphere owns a D^3/sqrt 2 cell), and h = N s.
// (The hydrostatic model, acting sphere by sphere, uses the nodal density;
// see tests/unit/hydrostatic_water_test.cc.)
//
// The freeboard must be resolved by the water spacing: with ice of 900
// kg/m^3 it is 12% of h, which would need a block many layers thick (and,
// not to capsize, wider still) - tens of thousands of water particles. This
// test floats a light block (rho_DEM 300 + rho_SPH 100, the paper's DS
// SPH density) whose freeboard is 0.70 h = 2.3 dx. Water dx = D = 50 mm,
// one h = 1.2 D, Tait with c = 10 sqrt(g H_water), alpha = 0.1, delta = 0.1. The water
// level is the mean top of the water columns at least 2h away from the
// block. FLOE_FLOAT_T=seconds and FLOE_FLOAT_N=spheres across (6) change
// the run; FLOE_FLOAT_DIAG=1 prints the water's vertical pressure force on
// the DS parts by layer, FLOE_FLOAT_HOLD=d holds the block with its bottom
// face d below the level and prints the water's force on it (docs/sph.md).
#include "water_support.h"

#include <gtest/gtest.h>

#include <map>

using namespace floe;
using particles::Vec3;

namespace
{
  struct FloatResult
  {
    double freeboard = 0, expected_bulk = 0, expected_nodal = 0, max_ice_speed = 0;
    double freeboard_min = 1e9, freeboard_max = -1e9; ///< over the averaging window
  };

  FloatResult run_floating(double rho_dem, double t_end, int n_wide = 6)
  {
    const double D = 0.05, r = 0.5 * D, s = D * std::sqrt(2.0 / 3.0), g = 9.81;
    const int    N = 4;
    const double rho_sph = 100.0, rho_w = 1000.0, H = 0.25;
    const double V = 4.0 / 3.0 * M_PI * r * r * r;
    test::WaterScene sc;
    particles::SphParameters par;
    par.smoothing_length = 1.2 * D;
    par.eos.type         = particles::SphEosType::tait;
    par.eos.sound_speed  = 10.0 * std::sqrt(g * H);
    par.eos.cutoff       = 0.0;
    par.alpha            = 0.1;
    par.density_diffusion = 0.1; // delta-SPH, the parameter file's default
    par.gravity           = Vec3(0, 0, -g);
    par.skin             = 0.2 * D;
    sc.sph.set_parameters(par);

    // The tank leaves the same 0.175-0.18 m of water around every block.
    const double grow = (n_wide - 6) * D;
    const Vec3 tank_lo(0, 0, 0), tank_hi(0.7 + grow, 0.6 + grow * std::sqrt(3.0) / 2.0, 0.45);
    // The block: 6 D x 6 rows x 4 layers, centred, lowest spheres resting on
    // the still water surface.
    particles::HcpBox box;
    box.diameter = D;
    const Vec3 ext(n_wide * D, (n_wide - 0.5) * D * std::sqrt(3.0) / 2.0, (N - 1) * s);
    box.lower = Vec3(0.5 * (tank_hi.x() - ext.x()), 0.5 * (tank_hi.y() - ext.y()), H + r);
    box.upper = box.lower + ext;
    particles::add_hcp_particles(sc.p, box, rho_dem, rho_sph * V);
    const std::size_t n_ice = sc.p.n_particles();
    particles::BondParameters bp;
    bp.bond_modulus    = 1e7;
    bp.normal_strength = bp.shear_strength = 1e9;
    particles::bond_touching_pairs(sc.p, sc.bonds, bp, 0);
    for (std::size_t i = 0; i < n_ice; ++i)
      sc.sph.add(i, particles::SphKind::ds, rho_sph, rho_sph);

    particles::WaterBlock w;
    w.lower = tank_lo;
    w.upper = Vec3(tank_hi.x(), tank_hi.y(), H);
    w.spacing = D;
    w.density = rho_w;
    w.surface = H;
    particles::add_water_block(sc.p, sc.sph, w);
    particles::TankBoundary t;
    t.lower = tank_lo;
    t.upper = tank_hi;
    t.spacing = D;
    t.density = rho_w;
    t.surface = H;
    particles::add_tank_boundary(sc.p, sc.sph, t);
    sc.sph.resize(sc.p.n_particles());
    sc.use_bonds = true;
    sc.use_sph   = true;
    sc.gravity   = Vec3(0, 0, -g);
    sc.finalize(0.1 * D);
    const double m = sc.p.mass(0), pn = M_PI * r / 2 * bp.bond_modulus;
    sc.dt = std::min(0.3 * std::sqrt(m / pn), sc.sph.cfl_time_step(std::sqrt(2 * g * H)));

    std::vector<double> z0(n_ice);
    for (std::size_t i = 0; i < n_ice; ++i)
      z0[i] = sc.p.position[i].z();
    // The block and the water surface: the block's top (top centres + s/2,
    // moved with the block's mean displacement) and the water level (mean
    // top of the water columns 2h or more from the block, + dx/2).
    const Vec3 lo = box.lower - Vec3(2.4 * D, 2.4 * D, 0), hi = box.upper + Vec3(2.4 * D, 2.4 * D, 0);
    auto block_top = [&]() {
      double dz = 0;
      for (std::size_t i = 0; i < n_ice; ++i)
        dz += sc.p.position[i].z() - z0[i];
      return box.lower.z() + (N - 1) * s + s / 2 + dz / n_ice;
    };
    auto water_level = [&]() {
      std::map<std::pair<int, int>, double> column_top;
      for (std::size_t i = n_ice; i < sc.p.n_particles(); ++i)
        {
          if (sc.p.material_id[i] != particles::water_material)
            continue;
          const Vec3 &x = sc.p.position[i];
          if (x.x() > lo.x() && x.x() < hi.x() && x.y() > lo.y() && x.y() < hi.y())
            continue;
          auto key = std::make_pair(int(std::floor(x.x() / D)), int(std::floor(x.y() / D)));
          auto it  = column_top.find(key);
          if (it == column_top.end() || it->second < x.z())
            column_top[key] = x.z();
        }
      double level = 0;
      for (const auto &c : column_top)
        level += c.second;
      return level / column_top.size() + 0.5 * D;
    };
    // The release at half the draft sets the tank sloshing (period about
    // 2 L / sqrt(g H) = 0.9 s, barely damped at alpha = 0.1): the freeboard
    // is averaged over the last 1.8 s, sampled every 0.02 s.
    const double t_average = std::max(0.0, t_end - 1.8);
    double next_sample = t_average, sum_freeboard = 0;
    int    n_samples = 0;
    FloatResult res;
    // FLOE_FLOAT_HOLD=d: a diagnostic, not the test. The block is lowered
    // at 0.05 m/s until its bottom face is d below the still water level
    // and then held there; the water's vertical pressure force on it,
    // averaged over the last 0.5 s, is printed against rho_w g A d_now,
    // A the lowest layer's cells of D x D sqrt(3)/2 each (39 for the 6-wide
    // block) and d_now the bottom face's depth below the measured level.
    const char  *hold_env = std::getenv("FLOE_FLOAT_HOLD");
    const double hold     = hold_env ? std::atof(hold_env) : -1.0;
    const double lower_speed = 0.05, bottom0 = box.lower.z() - s / 2;
    double hold_force = 0, hold_depth = 0;
    int    n_hold = 0;
    // The water's vertical pressure force on DS part i (its SPH pairs with
    // the water particles), shared by FLOE_FLOAT_HOLD and FLOE_FLOAT_DIAG.
    auto water_force_on = [&](std::size_t i) {
      const double hh = par.smoothing_length;
      const Vec3  &xi = sc.p.position[i];
      const double Vi = sc.p.mass_sph[i] / sc.sph.density(i);
      double       fz = 0;
      for (std::size_t j = n_ice; j < sc.p.n_particles(); ++j)
        {
          if (sc.p.material_id[j] != particles::water_material)
            continue;
          const Vec3   r = xi - sc.p.position[j];
          const double d = r.norm();
          if (d >= 2 * hh || d == 0)
            continue;
          const double Vj = sc.p.mass_sph[j] / sc.sph.density(j);
          fz -= Vi * Vj * (sc.sph.pressure(i) + sc.sph.pressure(j)) *
                particles::CubicSplineKernel::derivative(d, hh) / d * r.z();
        }
      return fz;
    };
    auto water_force_on_block = [&]() {
      double fz = 0;
      for (std::size_t i = 0; i < n_ice; ++i)
        fz += water_force_on(i);
      return fz;
    };
    while (sc.time < t_end)
      {
        sc.water_step();
        if (hold >= 0)
          {
            const double travel = std::min(lower_speed * sc.time, bottom0 - (H - hold));
            const double vz     = lower_speed * sc.time < bottom0 - (H - hold) ? -lower_speed : 0.0;
            for (std::size_t i = 0; i < n_ice; ++i)
              {
                sc.p.position[i].z() = z0[i] - travel;
                sc.p.velocity[i]     = Vec3(0, 0, vz);
                sc.p.angular_velocity[i].setZero();
              }
            if (sc.time > t_end - 0.5 && sc.time >= next_sample)
              {
                hold_force += water_force_on_block();
                hold_depth += water_level() - (bottom0 - travel);
                ++n_hold;
              }
          }
        if (sc.time > t_end - 0.5)
          res.max_ice_speed = std::max(res.max_ice_speed, test::max_speed(sc.p, 0));
        if (sc.time >= next_sample)
          {
            const double f = block_top() - water_level();
            sum_freeboard += f;
            res.freeboard_min = std::min(res.freeboard_min, f);
            res.freeboard_max = std::max(res.freeboard_max, f);
            ++n_samples;
            next_sample += 0.02;
          }
      }
    if (n_hold > 0)
      {
        // The block's footprint: its lowest layer's lattice cells.
        std::size_t n_bottom = 0;
        for (std::size_t i = 0; i < n_ice; ++i)
          n_bottom += z0[i] < box.lower.z() + 0.5 * s;
        const double A = n_bottom * D * D * std::sqrt(3.0) / 2.0, depth = hold_depth / n_hold;
        std::printf("HOLD target %.4f m: bottom face %.4f m below the level; water force %.3f N "
                    "against rho_w g A d %.3f N (ratio %.4f; offset %.2f mm)\n",
                    hold, depth, hold_force / n_hold, rho_w * g * A * depth,
                    hold_force / n_hold / (rho_w * g * A * depth),
                    1e3 * (hold_force / n_hold / (rho_w * g * A) - depth));
      }
    if (std::getenv("FLOE_FLOAT_DIAG"))
      {
        // Vertical pressure force of the water on the DS parts, by layer
        // and by whether the DS part is on the block's side (an outer row).
        double zmin = 1e9, xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
        for (std::size_t i = 0; i < n_ice; ++i)
          {
            const Vec3 &x = sc.p.position[i];
            zmin = std::min(zmin, x.z()), xmin = std::min(xmin, x.x()), xmax = std::max(xmax, x.x());
            ymin = std::min(ymin, x.y()), ymax = std::max(ymax, x.y());
          }
        double by_layer[8][2] = {};
        for (std::size_t i = 0; i < n_ice; ++i)
          {
            const Vec3 &xi = sc.p.position[i];
            const int layer = std::min(7, int(std::lround((xi.z() - zmin) / s)));
            const bool side = xi.x() < xmin + 0.4 * D || xi.x() > xmax - 0.4 * D ||
                              xi.y() < ymin + 0.4 * D || xi.y() > ymax - 0.4 * D;
            by_layer[layer][side ? 1 : 0] += water_force_on(i);
          }
        double weight = 0;
        for (std::size_t i = 0; i < n_ice; ++i)
          weight += sc.p.mass(i) * g;
        std::printf("DIAG weight %.2f N\n", weight);
        for (int l = 0; l < 8; ++l)
          std::printf("DIAG layer %d: interior %.2f N, side %.2f N\n", l, by_layer[l][0], by_layer[l][1]);
      }
    const double rho_nodal = rho_dem + rho_sph;
    const double rho_bulk  = rho_nodal * M_PI / (3.0 * std::sqrt(2.0));
    res.freeboard      = sum_freeboard / n_samples;
    res.expected_bulk  = N * s * (1 - rho_bulk / rho_w);
    res.expected_nodal = N * s * (1 - rho_nodal / rho_w);
    return res;
  }
} // namespace

// After 6 s the block has settled; its freeboard averaged over the last
// 1.8 s is within 5% of Archimedes' with the density diffusion of delta-SPH
// (delta = 0.1, the parameter file's default). Without it the block floated
// 13.6% high: the continuity density under the block carried an odd-even
// over-pressure in the first water layer that the diffusion takes out
// (docs/sph.md, "Floating DS ice block").
TEST(FloatingBlockSph, FreeboardInSphWater)
{
  const FloatResult r = run_floating(300.0, std::getenv("FLOE_FLOAT_T") ? std::atof(std::getenv("FLOE_FLOAT_T")) : 6.0,
                                     std::getenv("FLOE_FLOAT_N") ? std::atoi(std::getenv("FLOE_FLOAT_N")) : 6);
  test::report("SPH water: freeboard vs h(1 - rho_bulk/rho_w) (m)", r.freeboard, r.expected_bulk);
  test::report("SPH water: freeboard vs h(1 - rho_nodal/rho_w) (m)", r.freeboard, r.expected_nodal);
  test::report("SPH water: ice max speed, last 0.5 s (m/s)", r.max_ice_speed, 0.0);
  test::report("SPH water: freeboard, lowest sample of the window (m)", r.freeboard_min, r.expected_bulk);
  test::report("SPH water: freeboard, highest sample of the window (m)", r.freeboard_max, r.expected_bulk);
  EXPECT_NEAR(r.freeboard, r.expected_bulk, 0.05 * r.expected_bulk);
}
