// Rubble clearing (Loading/Rubble clearing, simulation/rubble_clearing.h):
//  - the pieces found are exactly those of fewer than Clearing piece size
//    spheres with a sphere's surface within Clearing reach of a surface,
//    on a layout whose distances are set by hand;
//  - a parked piece keeps its shape to round-off, is held still with
//    infinite mass, and lies beyond the reach of the sheet and surface;
//  - the contact springs the ledger books when a piece leaves are the
//    law's own energy (the compute()'s elastic energy, pair and surface);
//  - in a run (cases/block-on-cantilever, bonds weakened so the block
//    shatters on the beam) the energy ledger stays balanced across the
//    clearing, to 1% of the energy the clearing took out.
#include "analysis/series_file.h"
#include "contact/surface_contact.h"
#include "particles/bond_list.h"
#include "particles/neighbor_list.h"
#include "particles/pair_contacts.h"
#include "simulation/rubble_clearing.h"
#include "simulation/simulation.h"

#include "lab_support.h"
#include "structure_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace
{
  using namespace floe;
  using particles::Vec3;

  floe::test::MeshFolderCleanup cleanup;
  constexpr double r = 0.05; // sphere radius (m)

  /// The plane x = 0 over |y|, |z| < 10 m as two triangles (normal +x).
  contact::TriangleSurface wall_plane()
  {
    contact::TriangleSurface s;
    s.name     = "wall";
    s.position = {Vec3(0, -10, -10), Vec3(0, 10, -10), Vec3(0, 10, 10), Vec3(0, -10, 10)};
    s.velocity.assign(4, Vec3::Zero());
    s.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.finalize();
    return s;
  }

  /// A chain of n touching spheres along y at (x, y0 + 2 r k, z), bonded
  /// neighbour to neighbour; returns the index of its first sphere.
  std::size_t add_chain(particles::ParticleStorage &p, std::vector<std::pair<std::size_t, std::size_t>> &bonds,
                        std::size_t n, double x, double y0, double z)
  {
    const std::size_t first = p.n_particles();
    for (std::size_t k = 0; k < n; ++k)
      {
        p.add(Vec3(x, y0 + 2 * r * double(k), z), r, 900 * 4.0 / 3.0 * M_PI * r * r * r);
        if (k > 0)
          bonds.emplace_back(first + k - 1, first + k);
      }
    return first;
  }

  struct Layout
  {
    particles::ParticleStorage p;
    particles::BondList        bonds;
    contact::TriangleSurface   surface = wall_plane();
    std::size_t sheet, near3, far3, near1, beyond1, near49;
  };

  /// Pieces at set distances from the plane x = 0, reach 1 m, piece size 50.
  /// The sphere surface's distance to the plane is x - r.
  void build(Layout &l)
  {
    std::vector<std::pair<std::size_t, std::size_t>> b;
    l.sheet   = add_chain(l.p, b, 50, 0.5, -5, 0.0);  // 50 spheres: not rubble though near
    l.near3   = add_chain(l.p, b, 3, 0.8, 0, 1.0);    // surface 0.75 m away: cleared
    l.far3    = add_chain(l.p, b, 3, 1.2, 0, 2.0);    // 1.15 m: stays
    l.near1   = add_chain(l.p, b, 1, 1.0, 0, 3.0);    // 0.95 m: cleared
    l.beyond1 = add_chain(l.p, b, 1, 1.06, 0, 4.0);   // 1.01 m: stays
    l.near49  = add_chain(l.p, b, 49, 0.3, -5, 5.0);  // 49 spheres, 0.25 m: cleared
    particles::BondParameters par;
    for (const auto &[i, j] : b)
      l.bonds.add(l.p, std::uint32_t(i), std::uint32_t(j), par);
    l.bonds.finalize(l.p.n_particles());
  }

  simulation::RubbleClearingParameters clearing_parameters()
  {
    simulation::RubbleClearingParameters c;
    c.on         = true;
    c.piece_size = 50;
    c.reach      = 1.0;
    c.interval   = 0.05;
    return c;
  }
} // namespace

TEST(RubbleClearing, FindsTheSmallPiecesWithinReachAndNothingElse)
{
  Layout l;
  build(l);
  const std::vector<const contact::TriangleSurface *> surfaces = {&l.surface};
  simulation::RubbleClearing c(clearing_parameters(), Vec3(1, 0, 0), l.p, l.p.n_particles(), surfaces);
  EXPECT_FALSE(c.due(0.049));
  EXPECT_TRUE(c.due(0.05));
  const auto &found = c.find_rubble(l.p, l.bonds, l.p.n_particles(), surfaces, 0.05);

  std::vector<std::size_t> expected;
  for (std::size_t k = 0; k < 3; ++k)
    expected.push_back(l.near3 + k);
  expected.push_back(l.near1);
  for (std::size_t k = 0; k < 49; ++k)
    expected.push_back(l.near49 + k);
  std::vector<std::size_t> got(found.begin(), found.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, expected);
  // Labels: one per piece, the same within a piece, none elsewhere.
  const auto &label = c.piece_labels();
  EXPECT_EQ(label[l.sheet], 0u);
  EXPECT_EQ(label[l.far3], 0u);
  EXPECT_EQ(label[l.beyond1], 0u);
  EXPECT_NE(label[l.near3], 0u);
  EXPECT_EQ(label[l.near3], label[l.near3 + 2]);
  EXPECT_NE(label[l.near3], label[l.near1]);
  EXPECT_NE(label[l.near1], label[l.near49]);
  EXPECT_EQ(label[l.near49], label[l.near49 + 48]);
  EXPECT_FALSE(c.due(0.099)) << "the next search is one interval on";
}

TEST(RubbleClearing, ParkedPiecesKeepTheirShapeAndHoldStillOutOfReach)
{
  Layout l;
  build(l);
  for (auto &v : l.p.velocity)
    v = Vec3(0.3, -0.1, 0.2);
  const std::vector<const contact::TriangleSurface *> surfaces = {&l.surface};
  const std::size_t n = l.p.n_particles();
  simulation::RubbleClearing c(clearing_parameters(), Vec3(1, 0, 0), l.p, n, surfaces);
  const std::vector<Vec3> before = l.p.position;
  const std::vector<std::size_t> found = c.find_rubble(l.p, l.bonds, n, surfaces, 0.05);
  c.park_rubble(l.p, 0.05);

  ASSERT_EQ(c.events().size(), 1u);
  EXPECT_EQ(c.events()[0].pieces, 3u);
  EXPECT_EQ(c.events()[0].spheres, 53u);
  EXPECT_EQ(c.n_cleared_spheres(), 53u);
  const double m = l.p.mass(0);
  EXPECT_NEAR(c.events()[0].momentum.x(), 53 * m * 0.3, 1e-12);
  for (const std::size_t i : found)
    {
      EXPECT_TRUE(c.cleared(i));
      EXPECT_EQ(l.p.velocity[i], Vec3::Zero());
      EXPECT_EQ(l.p.angular_velocity[i], Vec3::Zero());
      EXPECT_EQ(l.p.inv_mass[i], 0.0);
      EXPECT_EQ(l.p.inv_inertia[i], 0.0);
      EXPECT_EQ(l.p.position[i].z(), before[i].z()) << "moved horizontally only";
      // Beyond the reach of the plane, downstream of it.
      EXPECT_GT(l.p.position[i].x() - r, 1.0);
    }
  // Rigid: each piece's shape to round-off.
  for (std::size_t k = 1; k < 49; ++k)
    EXPECT_LT(((l.p.position[l.near49 + k] - l.p.position[l.near49]) -
               (before[l.near49 + k] - before[l.near49])).norm(), 1e-12);
  // Every parked sphere is beyond the reach of every sphere left in the run
  // and apart from the other pieces.
  const auto &label = c.piece_labels();
  for (const std::size_t i : found)
    for (std::size_t j = 0; j < n; ++j)
      {
        const double gap = (l.p.position[i] - l.p.position[j]).norm() - 2 * r;
        if (!c.cleared(j))
          EXPECT_GT(gap, 1.0);
        else if (label[j] != label[i])
          EXPECT_GT(gap, 0.0);
      }
  // Cleared spheres are never found again.
  EXPECT_TRUE(c.find_rubble(l.p, l.bonds, n, surfaces, 0.1).empty());
}

// The spring energy booked for a contact that the clearing breaks is the
// law's own: for a pair and for a sphere on a surface, after a compute()
// that loaded both springs (an overlap and a tangential slide), the
// booked energy equals the elastic energy compute() reported, to round-off.
TEST(RubbleClearing, BookedContactEnergyIsTheLawsSpringEnergy)
{
  particles::DesContactParameters cp;
  cp.stiffness_scale = 152.38;
  cp.friction        = 0.3;
  const particles::DesContactLaw law(cp);
  const double dt = 1e-6, m = 1.0;

  particles::ParticleStorage p;
  p.add(Vec3(0, 0, 0), r, m);
  p.add(Vec3(2 * r - 1e-4, 0, 0), r, m);
  p.velocity[1] = Vec3(0, 0.5, 0);
  particles::BondList bonds;
  bonds.finalize(2);
  particles::NeighborList list(0.01);
  list.build(p);
  particles::PairContacts pairs;
  pairs.rebuild(list, bonds, 2);
  particles::ContactEnergy e;
  for (int k = 0; k < 3; ++k)
    pairs.compute(p, bonds, law, dt, &e);
  ASSERT_GT(e.elastic, 0.0);
  EXPECT_NEAR(pairs.elastic_energy_between(p, law, {1, 0}), e.elastic, 1e-12 * e.elastic);
  EXPECT_NEAR(pairs.elastic_energy_between(p, law, {1, 2}), e.elastic, 1e-12 * e.elastic);
  EXPECT_EQ(pairs.elastic_energy_between(p, law, {1, 1}), 0.0) << "a pair within one piece stays";
  EXPECT_EQ(pairs.elastic_energy_between(p, law, {0, 0}), 0.0);

  const contact::TriangleSurface plane = wall_plane();
  contact::SurfaceContact surface(plane, 0.01);
  particles::ParticleStorage q;
  q.add(Vec3(r - 2e-4, 0, 0), r, m); // 0.2 mm into the plane x = 0
  q.velocity[0] = Vec3(0, 0.2, 0.1);
  contact::WallEnergy w;
  for (int k = 0; k < 3; ++k)
    {
      q.clear_forces();
      w = contact::WallEnergy(); // compute() adds its energies to it
      surface.compute(q, law, dt, &w);
    }
  ASSERT_GT(w.elastic, 0.0);
  EXPECT_NEAR(surface.elastic_energy_of(0, r, law), w.elastic, 1e-12 * w.elastic);
}

// A run: the block of cases/block-on-cantilever with bonds so weak that it
// shatters when it lands on the beam (32 ms after its 5 mm drop); every
// piece of fewer than 10 spheres is within 2 m of the beam, so the search
// after the landing clears them. The ledger books what they took out
// (kinetic energy, contact springs), so its imbalance moves across the
// clearing by less than 1% of that energy; left unbooked it would move by
// all of it.
TEST(RubbleClearing, TheLedgerStaysBalancedAcrossAClearing)
{
  const floe::test::TempDir dir("rubble-clearing");
  const auto c = floe::test::quiet_case(FLOE_SOURCE_DIR "/cases/block-on-cantilever/case.prm",
                                        {{"Time/End time", "0.045"},
                                         {"Bonds/Normal strength", "2e3"},
                                         {"Bonds/Shear strength", "2e3"},
                                         {"Loading/Rubble clearing", "near structure"},
                                         {"Loading/Clearing piece size", "10"},
                                         {"Loading/Clearing interval", "0.005"},
                                         {"Output/Series interval", "1e-4"}},
                                        dir);
  std::ostringstream info;
  simulation::Simulation sim(c, info);
  sim.setup();
  sim.run();

  const analysis::SeriesFile s(dir.path() + "/series.h5");
  const auto &cleared = s.column("cleared_spheres"), &booked = s.column("cleared_energy"),
             &imbalance = s.column("energy_imbalance");
  ASSERT_GT(cleared.back(), 50.0) << "the block did not shatter into rubble";
  std::size_t k = 1;
  while (cleared[k] == 0.0)
    ++k;
  // From the sample before the clearing to two after it (the contact
  // springs leave the ledger at the next force computation).
  ASSERT_LT(k + 2, imbalance.size());
  const double taken = booked[k + 2] - booked[k - 1];
  const double moved = imbalance[k + 2] - imbalance[k - 1];
  std::printf("  [floe] cleared %g spheres, %.4g J booked; the imbalance moved by %.3g J\n",
              cleared[k], taken, moved);
  ASSERT_GT(taken, 0.0);
  EXPECT_LT(std::abs(moved), 0.01 * taken);
  // The parked spheres hold still to the end.
  const auto &p = sim.particles();
  std::size_t still = 0;
  for (std::size_t i = 0; i < sim.n_ice(); ++i)
    if (p.inv_mass[i] == 0.0)
      {
        EXPECT_EQ(p.velocity[i], Vec3::Zero());
        ++still;
      }
  EXPECT_EQ(double(still), cleared.back());
}
