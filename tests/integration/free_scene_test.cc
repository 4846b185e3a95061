// Free scenes (Test = none) with the field-case drivers:
//  - Specimen/Float puts a bonded block at its floating equilibrium in the
//    hydrostatic water: the submerged cap volumes carry the weight
//    (Archimedes, rho_w sum V_sub = sum m, to 1e-9), and the block then stays
//    put (mean height within 1 mm over 0.3 s);
//  - Loading/Pusher velocity with a ramp: the pusher wall ends the ramp at
//    the given velocity and has moved v (t - T_ramp/2) (kinematics, 1e-9).
//  - Loading/Driver = band: the band moves at the ice velocity on average
//    horizontally (1e-12, each node within 2%), and once the
//    block moves steadily the band's force is the water's linear drag
//    c_lin rho_w V_sub v = c_lin M v (Archimedes: rho_w V_sub = M), to 3%,
//    and its work is the drag's dissipation plus the kinetic energy (3%);
//    the same with the band on the far and both lateral edges (Band edges);
//  - a block released off its floating draft bobs and settles: the energy
//    ledger with the buoyancy potential and the drag's take closes within
//    1% of the energy the drag took;
//  - Specimen/Cut-out leaves out exactly the lattice's spheres that would
//    reach into its cylinder (counted from the lattice itself).
#include "lab_support.h"
#include "test_support.h"

#include "analysis/series_file.h"
#include "particles/hcp_lattice.h"
#include "particles/hydrostatic_water.h"
#include "simulation/input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace floe::test;

TEST(FreeScene, FloatStartsAtArchimedesEquilibrium)
{
  TempDir dir("float");
  const CaseParameters c = quiet_case(source_dir + "/cases/floating-block/case.prm",
                                      {{"Specimen/Float", "true"},
                                       {"Time/End time", "0.3"}},
                                      dir);
  std::ostringstream info;
  Simulation sim(c, info);
  sim.setup();
  const auto &p = sim.particles();
  double mass = 0.0, volume = 0.0, z0 = 0.0;
  for (std::size_t i = 0; i < p.n_particles(); ++i)
    {
      mass += p.mass(i);
      volume += floe::particles::submerged_cap_volume(p.radius[i], p.position[i].z(), c.water.level);
      z0 += p.position[i].z();
    }
  z0 /= double(p.n_particles());
  EXPECT_NEAR(c.water.density * volume / mass, 1.0, 1e-9);
  sim.run();
  double z1 = 0.0;
  for (std::size_t i = 0; i < p.n_particles(); ++i)
    z1 += p.position[i].z();
  z1 /= double(p.n_particles());
  EXPECT_LT(std::abs(z1 - z0), 1e-3) << "the floated block moved";
}

TEST(FreeScene, PusherRampsToTheIceVelocity)
{
  TempDir dir("pusher");
  const CaseParameters c = quiet_case(source_dir + "/cases/floating-block/case.prm",
                                      {{"Scene/Effects", "bonds, contact, gravity, walls, hydrostatic water"},
                                       {"Specimen/Float", "true"},
                                       {"Loading/Pusher velocity", "0.4, 0, 0"},
                                       {"Loading/Pusher ramp time", "0.1"},
                                       {"Time/End time", "0.25"}},
                                      dir);
  std::ostringstream info;
  Simulation sim(c, info);
  sim.setup();
  ASSERT_EQ(sim.walls().size(), 1u);
  sim.run();
  const auto &w = sim.walls()[0];
  EXPECT_EQ(w.name, "pusher");
  EXPECT_NEAR(w.velocity.x(), 0.4, 1e-12);
  const double t = sim.time();
  EXPECT_NEAR(w.displacement.x(), 0.4 * (t - 0.05), 1e-3 * 0.4 * t);
  EXPECT_GT(w.reaction.norm(), 0.0) << "the pusher must be driving the block";
}

namespace
{
  // Drives the floating block by a band of Band depth 0.06 m on `edges` and
  // checks where its nodes are and the drag balance.
  void check_band_carries_the_drag(const std::string &edges)
  {
  TempDir dir("band");
  const double v = 0.4;
  const CaseParameters c = quiet_case(source_dir + "/cases/floating-block/case.prm",
                                      {{"Specimen/Float", "true"},
                                       {"Loading/Pusher velocity", "0.4, 0, 0"},
                                       {"Loading/Pusher ramp time", "0.1"},
                                       {"Loading/Driver", "band"},
                                       {"Loading/Band depth", "0.06"},
                                       {"Loading/Band edges", edges},
                                       {"Time/End time", "1.0"}},
                                      dir);
  std::ostringstream info;
  Simulation sim(c, info);
  sim.setup();
  const auto &band = sim.band();
  const auto &p    = sim.particles();
  // Depth 0.06 m = 1.2 D from the far edge: the two rearmost HCP columns
  // (x rows 0.5 D apart in alternate layers), not the whole block.
  EXPECT_GT(band.n_particles(), 0u);
  EXPECT_LT(band.n_particles(), edges == "far" ? p.n_particles() / 3 : p.n_particles());
  // Every band node lies within the depth of an edge it holds.
  double x_far = 1e9, y_lo = 1e9, y_hi = -1e9;
  for (std::size_t i = 0; i < p.n_particles(); ++i)
    {
      x_far = std::min(x_far, p.position[i].x());
      y_lo  = std::min(y_lo, p.position[i].y());
      y_hi  = std::max(y_hi, p.position[i].y());
    }
  std::size_t on_sides_only = 0;
  for (const std::size_t i : band.indices())
    {
      const bool far  = p.position[i].x() <= x_far + 0.06 + 1e-12;
      const bool side = p.position[i].y() <= y_lo + 0.06 + 1e-12 || p.position[i].y() >= y_hi - 0.06 - 1e-12;
      EXPECT_TRUE(far || (edges != "far" && side)) << "node " << i << " is in no band edge";
      on_sides_only += !far;
    }
  if (edges == "far")
    EXPECT_EQ(on_sides_only, 0u);
  else
    EXPECT_GT(on_sides_only, 0u) << "the lateral edges are not held";
  EXPECT_TRUE(sim.walls().size() == 0u) << "Driver = band adds no pusher wall";
  sim.run();
  double mass = 0.0, vx = 0.0;
  for (std::size_t i = 0; i < p.n_particles(); ++i)
    {
      mass += p.mass(i);
      vx += p.mass(i) * p.velocity[i].x();
    }
  // Each strip's mean horizontal velocity is prescribed, so the band's is
  // (to round-off); its nodes keep their own motion within a stiff block.
  double band_mass = 0.0;
  floe::particles::Vec3 band_momentum = floe::particles::Vec3::Zero();
  for (const std::size_t i : band.indices())
    {
      band_mass += p.mass(i);
      band_momentum += p.mass(i) * p.velocity[i];
      EXPECT_NEAR(p.velocity[i].x(), v, 0.02 * v);
    }
  EXPECT_NEAR(band_momentum.x() / band_mass, v, 1e-12);
  EXPECT_NEAR(band_momentum.y() / band_mass, 0.0, 1e-12);
  // The block follows its band (a stiff bonded block: its mean velocity is
  // the band's to 1%), and the band carries the whole drag.
  EXPECT_NEAR(vx / mass, v, 0.01 * v);
  // The band's force, averaged over the steady second half (the soft
  // block's elastic vibration makes the single samples swing by several %).
  const floe::analysis::SeriesFile series(dir.path() + "/series.h5");
  const auto &time = series.column("time");
  const auto &fx = series.column("band_fx"), &fy = series.column("band_fy");
  double sum_x = 0.0, sum_y = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < time.size(); ++k)
    if (time[k] >= 0.5)
      {
        sum_x += fx[k];
        sum_y += fy[k];
        ++n;
      }
  EXPECT_GT(n, 10u);
  const double drag = c.water.linear_drag * mass * v;
  EXPECT_NEAR(sum_x / n, drag, 0.03 * drag);
  EXPECT_NEAR(sum_y / n, 0.0, 0.01 * drag);
  EXPECT_NEAR(band.displacement().x(), v * (sim.time() - 0.05), 1e-3 * v * sim.time());
  // The driver's work is what the water dissipated plus the block's kinetic
  // energy: with v(t) ramped linearly over T_r, int c M v^2 dt =
  // c M v^2 (t - 2 T_r / 3), plus M v^2 / 2 (3%: the block lags its band).
  const double t = sim.time(), ramp = 0.1;
  const double expected = c.water.linear_drag * mass * v * v * (t - 2.0 * ramp / 3.0) + 0.5 * mass * v * v;
  EXPECT_NEAR(band.work(), expected, 0.03 * expected);
  }
} // namespace

TEST(FreeScene, VelocityBandDrivesTheSheetAgainstTheDrag)
{
  check_band_carries_the_drag("far");
}

// Band edges = far and sides: the lateral edges join the band in strips
// along the drift; the band still carries the whole drag, c M v.
TEST(FreeScene, VelocityBandOnThreeEdgesCarriesTheDrag)
{
  check_band_carries_the_drag("far and sides");
}

TEST(FreeScene, BobbingBlockEnergyBalanceCloses)
{
  TempDir dir("bobbing");
  // Not floated: the case's level leaves the block above its draft, so it
  // sinks in, bobs and is damped by the linear drag (5 1/s) over 1 s.
  const CaseParameters c = quiet_case(source_dir + "/cases/floating-block/case.prm",
                                      {{"Specimen/Float", "false"},
                                       {"Time/End time", "1.0"}},
                                      dir);
  std::ostringstream info;
  Simulation sim(c, info);
  sim.setup();
  const double e0 = sim.energy().total();
  sim.run();
  const auto e = sim.energy();
  report("bobbing block: drag took (J)", e.water_drag, 0.0);
  report("bobbing block: imbalance / drag", e.imbalance(e0) / e.water_drag, 0.0);
  ASSERT_GT(e.water_drag, 0.0) << "the block did not move through the water";
  EXPECT_GT(e.buoyancy, 0.0);
  EXPECT_LT(std::abs(e.imbalance(e0)), 0.01 * e.water_drag);
}

TEST(FreeScene, IceThicknessGivesWholeHcpLayers)
{
  // Ice/Thickness h sets the sheet's layer count n from
  // h = (n - 1) D sqrt(2/3) + D: the paper's Table 5 diameters for
  // h = 320 mm give 3, 4, 5 and 6 layers. The built sheet's surface-to-
  // surface height is then (n - 1) D sqrt(2/3) + D (HCP geometry, to 1e-9 m).
  const std::vector<std::pair<double, unsigned>> table5 = {
    {0.1216, 3}, {0.0928, 4}, {0.075, 5}, {0.063, 6}};
  for (const auto &[D, layers] : table5)
    {
      TempDir dir("thickness");
      const CaseParameters c = quiet_case(source_dir + "/cases/floating-block/case.prm",
                                          {{"Ice/Thickness", "0.32"},
                                           {"Specimen/Particle diameter", std::to_string(D)},
                                           {"Specimen/Size", "1.0, 1.0, 0.5"}},
                                          dir);
      EXPECT_EQ(c.sheet_layers, layers) << "D = " << D;
      std::ostringstream info;
      Simulation sim(c, info);
      sim.setup();
      const auto &p = sim.particles();
      double lo = 1e300, hi = -1e300;
      for (std::size_t i = 0; i < p.n_particles(); ++i)
        {
          lo = std::min(lo, p.position[i].z() - p.radius[i]);
          hi = std::max(hi, p.position[i].z() + p.radius[i]);
        }
      EXPECT_NEAR(hi - lo, (layers - 1) * D * std::sqrt(2.0 / 3.0) + D, 1e-9) << "D = " << D;
      EXPECT_NEAR(hi - lo, 0.32, 0.01 * 0.32) << "D = " << D; // Table 5's D fit h within 1%
    }
  // A thickness between two layer counts is refused, naming the entry.
  try
    {
      read_case(source_dir + "/cases/floating-block/case.prm",
                {{"Ice/Thickness", "0.27"}, {"Specimen/Particle diameter", "0.1216"}});
      ADD_FAILURE() << "h = 0.27 m with D = 0.1216 m was accepted";
    }
  catch (const floe::simulation::InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("Ice/Thickness"), std::string::npos) << e.what();
    }
}

namespace
{
  std::string floating_block() { return source_dir + "/cases/floating-block/case.prm"; }

  /// The HCP lattice of a case's whole ice block (Specimen/Position, Size,
  /// Particle diameter), before any cut: what a cut's count is taken from.
  std::vector<floe::particles::Vec3> block_lattice(const CaseParameters &c)
  {
    floe::particles::HcpBox box;
    box.lower    = floe::particles::Vec3(c.position[0], c.position[1], c.position[2]);
    box.upper    = box.lower + floe::particles::Vec3(c.size[0], c.size[1], c.size[2]);
    box.diameter = c.diameter;
    return floe::particles::hcp_positions(box);
  }

  /// The case with these overrides is refused when read, naming the entry.
  void expect_refused(const std::string &case_file, const Overrides &o, const std::string &entry)
  {
    try
      {
        read_case(case_file, o);
        ADD_FAILURE() << "accepted, where " << entry << " should have been refused";
      }
    catch (const floe::simulation::InputError &e)
      {
        EXPECT_EQ(e.entry(), entry);
      }
  }

  /// The number of spheres a case's free scene builds.
  std::size_t spheres_built(const std::string &name, const Overrides &o)
  {
    TempDir dir(name);
    Overrides with_end = o;
    with_end.emplace_back("Time/End time", "0.001");
    const CaseParameters c = quiet_case(floating_block(), with_end, dir);
    std::ostringstream info;
    Simulation sim(c, info);
    sim.setup();
    return sim.particles().n_particles();
  }
} // namespace

TEST(FreeScene, CutOutLeavesOutTheSpheresReachingIntoTheCylinder)
{
  // Specimen/Cut-out x, y, R: the block is the lattice less every sphere
  // that would reach into the vertical cylinder of radius R about (x, y).
  // Counted here from the lattice itself (particles::hcp_positions of the
  // same box): the spheres kept are exactly those whose centre lies at
  // least R + D/2 from the axis, none is closer, and the cut takes some
  // but not all (a circle of R = 0.2 m about the block's front-edge centre).
  const double D = 0.05, R = 0.2, cx = 0.5, cy = 0.2;
  TempDir dir("cut-out");
  const CaseParameters c = quiet_case(floating_block(),
                                      {{"Specimen/Cut-out", "0.5, 0.2, 0.2"},
                                       {"Time/End time", "0.001"}},
                                      dir);
  ASSERT_EQ(c.diameter, D);
  std::ostringstream info;
  Simulation sim(c, info);
  sim.setup();
  const auto &p = sim.particles();
  const auto lattice = block_lattice(c);
  std::size_t outside = 0;
  for (const auto &x : lattice)
    outside += std::hypot(x.x() - cx, x.y() - cy) >= R + 0.5 * D;
  ASSERT_GT(outside, 0u);
  ASSERT_LT(outside, lattice.size());
  EXPECT_EQ(p.n_particles(), outside);
  for (std::size_t i = 0; i < p.n_particles(); ++i)
    EXPECT_GE(std::hypot(p.position[i].x() - cx, p.position[i].y() - cy) - p.radius[i], R - 1e-12)
      << "particle " << i;
  // A negative radius, or a cut-out in a lab test, is refused by name.
  expect_refused(floating_block(), {{"Specimen/Cut-out", "0, 0, -1"}}, "Specimen/Cut-out");
  expect_refused(source_dir + "/cases/lab-tension/case.prm", {{"Specimen/Cut-out", "0, 0, 0.1"}},
                 "Specimen/Cut-out");
}

TEST(FreeScene, CuspKeepsTheSpheresWhollyBehindItsTwoFaces)
{
  // Specimen/Cusp x, y, angle: the block is the lattice less every sphere
  // that reaches ahead of either face of a wedge with its apex at (x, y),
  // pointing along +x, opening backwards at the interior angle. Counted here
  // from the lattice itself by plane geometry written out independently of
  // the code: a sphere is kept when its centre lies at least D/2 behind
  // both faces, i.e. when the apex-to-centre vector, turned into the frame
  // of each face, is D/2 deep behind it. For 90 degrees the faces are the
  // lines x - x0 = -|y - y0|, so the test is x0 - x - |y - y0| >= D/sqrt(2).
  const double D = 0.05, x0 = 0.5, y0 = 0.2;
  TempDir dir("cusp");
  const CaseParameters c = quiet_case(floating_block(),
                                      {{"Specimen/Cusp", "0.5, 0.2, 90"},
                                       {"Time/End time", "0.001"}},
                                      dir);
  ASSERT_EQ(c.diameter, D);
  std::ostringstream info;
  Simulation sim(c, info);
  sim.setup();
  const auto &p = sim.particles();
  const auto lattice = block_lattice(c);
  std::size_t behind = 0;
  for (const auto &x : lattice)
    behind += x0 - x.x() - std::abs(x.y() - y0) >= std::sqrt(2.0) * 0.5 * D;
  ASSERT_GT(behind, 0u);
  ASSERT_LT(behind, lattice.size());
  EXPECT_EQ(p.n_particles(), behind);
  for (std::size_t i = 0; i < p.n_particles(); ++i)
    EXPECT_GE((x0 - p.position[i].x() - std::abs(p.position[i].y() - y0)) / std::sqrt(2.0),
              p.radius[i] - 1e-12)
      << "particle " << i;
  // An angle outside (0, 180], a cusp in a lab test and a cusp with a
  // cut-out are refused by name.
  for (const Overrides &o :
       {Overrides{{"Specimen/Cusp", "0, 0, -30"}}, Overrides{{"Specimen/Cusp", "0, 0, 200"}},
        Overrides{{"Specimen/Cusp", "0, 0, 90"}, {"Specimen/Cut-out", "0, 0, 0.1"}}})
    expect_refused(floating_block(), o, "Specimen/Cusp");
  // Cusp spacing: a row of 90-degree cusps 0.2 m apart, each sphere cut by
  // its nearest apex's faces, |y - y0| folded into [0, s/2]; the zigzag
  // keeps spheres that the single cusp cuts away.
  const double s = 0.2;
  std::size_t kept = 0;
  for (const auto &x : lattice)
    {
      const double dy = std::abs(std::remainder(x.y() - y0, s));
      kept += x0 - x.x() - dy >= std::sqrt(2.0) * 0.5 * D;
    }
  EXPECT_EQ(spheres_built("cusp-row", {{"Specimen/Cusp", "0.5, 0.2, 90"},
                                       {"Specimen/Cusp spacing", "0.2"}}),
            kept);
  EXPECT_GT(kept, behind);
  expect_refused(floating_block(), {{"Specimen/Cusp spacing", "1"}}, "Specimen/Cusp spacing");
  // A cusp whose apex lies behind the whole block leaves nothing: refused
  // when the scene is set up, by name.
  try
    {
      spheres_built("cusp-empty", {{"Specimen/Cusp", "-1, 0.2, 90"}});
      ADD_FAILURE() << "a cusp that leaves no sphere was accepted";
    }
  catch (const floe::simulation::InputError &e)
    {
      EXPECT_EQ(e.entry(), "Specimen/Cusp");
    }
  expect_refused(source_dir + "/cases/lab-tension/case.prm", {{"Specimen/Cusp", "0, 0, 90"}},
                 "Specimen/Cusp");
}

// Water/Added mass margin: a floated block carried sideways by a current
// leaves a plate added mass's grid that has no margin, and the run warns
// once; with a margin wider than the drift it stays in the grid. The drift
// itself is the linear drag's: with rho_w V_sub = M (floated) the block
// accelerates at c_lin (u - v), so it moves u (t - (1 - e^{-c_lin t})/c_lin)
// along the current, 0.2531 m for u = 0.8 m/s, c_lin = 5 1/s, t = 0.5 s
// (the added mass is vertical only and must not slow it).
TEST(FreeScene, IceLeavingTheAddedMassGridIsWarnedOnceAndAWiderMarginKeepsIt)
{
  const double u = 0.8, c_lin = 5.0, t = 0.5;
  const double drift = u * (t - (1.0 - std::exp(-c_lin * t)) / c_lin);
  const auto run = [&](const std::string &margin, std::string &log, double &moved) {
    TempDir dir("added-mass-margin-" + margin);
    const CaseParameters c = quiet_case(source_dir + "/cases/floating-block/case.prm",
                                        {{"Specimen/Float", "true"},
                                         {"Time/End time", std::to_string(t)},
                                         {"Water/Current", "0, " + std::to_string(u) + ", 0"},
                                         {"Water/Plate added mass", "true"},
                                         {"Water/Added mass cell size", "0.1"},
                                         {"Water/Added mass margin", margin}},
                                        dir);
    std::ostringstream info;
    Simulation sim(c, info);
    sim.setup();
    const auto  &p  = sim.particles();
    double       y0 = 0.0;
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      y0 += p.position[i].y();
    sim.run();
    double y1 = 0.0;
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      y1 += p.position[i].y();
    moved = (y1 - y0) / double(p.n_particles());
    log   = info.str();
    return sim.plate_added_mass()->n_outside();
  };
  const auto count = [](const std::string &log, const std::string &what) {
    std::size_t n = 0;
    for (auto k = log.find(what); k != std::string::npos; k = log.find(what, k + 1))
      ++n;
    return n;
  };
  const std::string warning = "have left the plate added mass's grid";
  std::string       log;
  double            moved = 0.0;
  // No margin: the grid ends one cell (0.1 m) beyond the block's side.
  EXPECT_GT(run("0", log, moved), 0u) << "the block did not leave the grid";
  EXPECT_NEAR(moved, drift, 0.02 * drift);
  EXPECT_EQ(count(log, warning), 1u) << log;
  EXPECT_NE(log.find("Water/Added mass margin (now 0 m)"), std::string::npos) << log;
  // A margin of 0.5 m holds the 0.25 m drift.
  EXPECT_EQ(run("0.5", log, moved), 0u);
  EXPECT_NEAR(moved, drift, 0.02 * drift);
  EXPECT_EQ(count(log, warning), 0u) << log;
}
