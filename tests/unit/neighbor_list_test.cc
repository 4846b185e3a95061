// The cell-list neighbour search against the O(n^2) definition: every pair
// with |x_i - x_j| < r_i + r_j + skin, once, as j > i, rows sorted.
#include "test_support.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

namespace
{
  using namespace floe;
  using particles::NeighborList;
  using particles::ParticleStorage;
  using particles::Vec3;
  using Pairs = std::set<std::pair<std::uint32_t, std::uint32_t>>;

  Pairs brute_force(const ParticleStorage &p, double skin)
  {
    Pairs out;
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      for (std::size_t j = i + 1; j < p.n_particles(); ++j)
        {
          const double cut = p.radius[i] + p.radius[j] + skin;
          if ((p.position[j] - p.position[i]).squaredNorm() < cut * cut)
            out.emplace(std::uint32_t(i), std::uint32_t(j));
        }
    return out;
  }

  /// The list as a set, checking its form on the way: j > i, rows sorted,
  /// no duplicates.
  Pairs listed(const NeighborList &nl, std::size_t n)
  {
    Pairs out;
    EXPECT_EQ(nl.row_starts().size(), n + 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = nl.row_begin(i); k < nl.row_begin(i + 1); ++k)
        {
          const std::uint32_t j = nl.neighbor(k);
          EXPECT_GT(j, i);
          if (k > nl.row_begin(i))
            EXPECT_LT(nl.neighbor(k - 1), j) << "row " << i << " not sorted";
          out.emplace(std::uint32_t(i), j);
        }
    EXPECT_EQ(out.size(), nl.n_pairs());
    return out;
  }

  /// n spheres of radius r0 x U(0.5, 1.5) at uniform random positions in a
  /// box sized for a volume fraction of roughly phi.
  ParticleStorage random_set(std::size_t n, double r0, double phi, unsigned seed,
                             const Vec3 &aspect = Vec3::Ones())
  {
    test::Random    rnd(seed);
    ParticleStorage p;
    const double volume = n * 4.0 / 3.0 * test::pi * r0 * r0 * r0 / phi;
    const double side   = std::cbrt(volume / (aspect.x() * aspect.y() * aspect.z()));
    for (std::size_t i = 0; i < n; ++i)
      {
        const Vec3 x(rnd.uniform(0, side * aspect.x()), rnd.uniform(0, side * aspect.y()),
                     rnd.uniform(0, side * aspect.z()));
        p.add(x - Vec3(0.3, -1.0, 2.0), r0 * rnd.uniform(0.5, 1.5), 1.0);
      }
    return p;
  }

  TEST(NeighborList, EqualsBruteForceOnRandomSets)
  {
    const double r0 = 0.01;
    unsigned     seed = 1;
    for (std::size_t n : {1u, 2u, 7u, 60u, 500u, 2500u})
      for (double phi : {0.05, 0.4})
        for (double skin : {0.0, 0.1 * r0, 1.5 * r0})
          {
            const ParticleStorage p = random_set(n, r0, phi, seed++);
            NeighborList nl(skin);
            nl.build(p);
            const Pairs expected = brute_force(p, skin);
            EXPECT_EQ(listed(nl, n), expected)
              << "n " << n << " phi " << phi << " skin " << skin;
            if (n >= 500)
              EXPECT_GT(expected.size(), n / 10) << "too sparse to test anything";
          }
  }

  TEST(NeighborList, EqualsBruteForceOnElongatedAndClusteredSets)
  {
    const double r0 = 0.01;
    // A slab and a rod (cells of very different counts per axis).
    for (const Vec3 &aspect : {Vec3(8, 8, 0.1), Vec3(0.05, 0.05, 30)})
      {
        const ParticleStorage p = random_set(1500, r0, 0.3, 77, aspect);
        NeighborList nl(0.2 * r0);
        nl.build(p);
        EXPECT_EQ(listed(nl, p.n_particles()), brute_force(p, 0.2 * r0));
      }
    // Two dense clusters far apart, plus coincident points.
    ParticleStorage p = random_set(400, r0, 0.5, 5);
    const ParticleStorage q = random_set(400, r0, 0.5, 6);
    for (std::size_t i = 0; i < q.n_particles(); ++i)
      p.add(q.position[i] + Vec3(0.5, 0.2, -0.1), q.radius[i], 1.0);
    p.add(p.position[3], r0, 1.0);
    p.add(p.position[3], 0.7 * r0, 1.0);
    NeighborList nl(0.05 * r0);
    nl.build(p);
    EXPECT_EQ(listed(nl, p.n_particles()), brute_force(p, 0.05 * r0));
  }

  // A few particles far from the rest (a fragment thrown clear of a
  // breaking floe, drifting tens of metres off): the grid of the whole
  // bounding box would need billions of cells. The grid then covers the
  // bulk and the outliers are clamped into its boundary cells, which must
  // keep the list exact, the outliers' own pairs included. Also two equal
  // clusters 1e5 cell sizes apart (no bulk to trim to: the grid is
  // coarsened instead).
  TEST(NeighborList, EqualsBruteForceWithParticlesFarFromTheRest)
  {
    const double r0 = 0.01, skin = 0.2 * r0;
    ParticleStorage p = random_set(2000, r0, 0.3, 11);
    const std::size_t bulk = p.n_particles();
    p.add(Vec3(400.0, -3.0, 0.1), r0, 1.0);        // an outlier with a partner
    p.add(Vec3(400.0 + 1.5 * r0, -3.0, 0.1), r0, 1.0);
    p.add(Vec3(-2.0e3, 7.0e2, 1.0e4), r0, 1.0);     // alone, far along every axis
    p.add(Vec3(0.05, 1.0e12, 0.05), r0, 1.0);       // absurdly far
    NeighborList nl(skin);
    nl.build(p);
    const Pairs expected = brute_force(p, skin);
    EXPECT_EQ(listed(nl, p.n_particles()), expected);
    EXPECT_TRUE(expected.count({std::uint32_t(bulk), std::uint32_t(bulk + 1)})) << "the outliers' pair";
    EXPECT_EQ(nl.n_clamped(), 4u);

    ParticleStorage two = random_set(500, r0, 0.3, 12);
    const ParticleStorage q = random_set(500, r0, 0.3, 13);
    for (std::size_t i = 0; i < q.n_particles(); ++i)
      two.add(q.position[i] + Vec3(1e5 * (2 * r0 + skin), 0, 0), q.radius[i], 1.0);
    NeighborList n2(skin);
    n2.build(two);
    EXPECT_EQ(listed(n2, two.n_particles()), brute_force(two, skin));

    // A compact set is never clamped.
    NeighborList n3(skin);
    n3.build(q);
    EXPECT_EQ(n3.n_clamped(), 0u);
  }

  // Particles exactly on cell faces, edges and corners (issue "Hard cases
  // stay numerically stable": particles on cell boundaries at start): a
  // cubic lattice at half the cell size 2 r + skin, starting at the box's
  // low corner (the grid's origin), so that every other plane of particles
  // sits on a cell face and the farthest ones on the last face of the box;
  // at a quarter of it too, and with the lattice shifted by -0 (negative
  // zero) and by one cell. The list must still equal the O(n^2) one.
  TEST(NeighborList, EqualsBruteForceWithParticlesOnCellBoundaries)
  {
    const double r = 0.01, skin = 0.002, cell = 2 * r + skin;
    for (const double spacing : {0.5 * cell, 0.25 * cell, cell})
      for (const Vec3 &origin : {Vec3(0, 0, 0), Vec3(-0.0, -0.0, -0.0), Vec3(cell, -cell, 3 * cell)})
        {
          ParticleStorage p;
          const int n = spacing < 0.3 * cell ? 9 : 7;
          for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
              for (int k = 0; k < n; ++k)
                p.add(origin + spacing * Vec3(i, j, k), r, 1.0);
          NeighborList nl(skin);
          nl.build(p);
          const Pairs expected = brute_force(p, skin);
          EXPECT_EQ(listed(nl, p.n_particles()), expected)
            << "spacing " << spacing / cell << " cells, origin " << origin.transpose();
          if (spacing < cell)
            EXPECT_GT(expected.size(), p.n_particles()) << "too sparse to test anything";
        }
  }

  // The Verlet-skin guarantee: while no particle has moved more than
  // skin/2 since the build, every pair that touches now is in the list;
  // once one has, needs_rebuild() says so.
  TEST(NeighborList, SkinGuaranteesTouchingPairsUntilRebuild)
  {
    const double r0 = 0.01, skin = 0.2 * r0;
    ParticleStorage p = random_set(800, r0, 0.45, 42);
    NeighborList    nl(skin);
    nl.build(p);
    const Pairs built = listed(nl, p.n_particles());

    test::Random rnd(43);
    std::vector<Vec3> start = p.position;
    double moved = 0.0;
    bool   crossed = false;
    for (int step = 0; step < 60; ++step)
      {
        double max_step = 0;
        for (std::size_t i = 0; i < p.n_particles(); ++i)
          {
            // A common drift plus a random part: the largest displacement
            // crosses skin/2 after about 35 steps.
            const Vec3 d = Vec3(0.012 * skin, 0, 0) + rnd.vector(0.003 * skin);
            p.position[i] += d;
            max_step = std::max(max_step, d.norm());
          }
        for (std::size_t i = 0; i < p.n_particles(); ++i)
          moved = std::max(moved, (p.position[i] - start[i]).norm());
        const bool rebuild = nl.needs_rebuild(p, max_step);
        if (moved < 0.5 * skin)
          {
            EXPECT_FALSE(rebuild) << "step " << step;
            for (const auto &pair : brute_force(p, 0.0))
              EXPECT_TRUE(built.count(pair)) << "touching pair missing from the list";
          }
        else
          {
            EXPECT_TRUE(rebuild) << "moved " << moved << " > skin/2 without a rebuild";
            crossed = true;
            break;
          }
      }
    EXPECT_TRUE(crossed);
    // Move one particle past skin/2: a rebuild is requested and is exact.
    nl.build(p);
    EXPECT_FALSE(nl.needs_rebuild(p, 0.0));
    p.position[0] += Vec3(0.6 * skin, 0, 0);
    EXPECT_TRUE(nl.needs_rebuild(p, 0.6 * skin));
    nl.build(p);
    EXPECT_EQ(listed(nl, p.n_particles()), brute_force(p, skin));
    EXPECT_FALSE(nl.needs_rebuild(p, 0.0));
  }
} // namespace
