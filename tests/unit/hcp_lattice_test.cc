// The HCP specimen (paper §3.2, "hexagonal close packing"): touching
// spheres, 12 neighbours inside (6 in the layer, 3 above, 3 below, the ones
// above mirroring the ones below: ABAB stacking, not FCC's ABC), the
// close-packing density sqrt(2)/D^3, and the paper's count: a 0.2 x 0.2 x
// 0.5 m box at D = 20 mm holds 3,906 spheres.
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
  using namespace floe;
  using particles::HcpBox;
  using particles::Vec3;

  TEST(Hcp, PaperSpecimenHas3906Particles)
  {
    HcpBox box;
    box.lower    = Vec3::Zero();
    box.upper    = Vec3(0.2, 0.2, 0.5);
    box.diameter = 0.02;
    EXPECT_EQ(particles::hcp_positions(box).size(), 3906u);
  }

  struct Lattice
  {
    particles::ParticleStorage p;
    particles::BondList        bonds;
    std::vector<int>           count;
    Vec3 lo, hi;
  };

  Lattice build(const HcpBox &box)
  {
    Lattice l;
    const std::size_t first = particles::add_hcp_particles(l.p, box, 900.0, 0.0);
    particles::bond_touching_pairs(l.p, l.bonds, particles::BondParameters{}, first);
    l.bonds.finalize(l.p.n_particles());
    l.bonds.intact_count(l.count);
    l.lo = l.hi = l.p.position[0];
    for (const Vec3 &x : l.p.position)
      {
        l.lo = l.lo.cwiseMin(x);
        l.hi = l.hi.cwiseMax(x);
      }
    return l;
  }

  bool interior(const Lattice &l, const Vec3 &x, double margin)
  {
    return ((x - l.lo).minCoeff() > margin) && ((l.hi - x).minCoeff() > margin);
  }

  TEST(Hcp, InteriorParticlesHaveTwelveTouchingBonds)
  {
    for (int axis : {2, 0, 1})
      {
        HcpBox box;
        box.lower         = Vec3(-0.05, 0.1, 0.02);
        box.upper         = box.lower + Vec3(0.16, 0.14, 0.18);
        box.diameter      = 0.02;
        box.stacking_axis = axis;
        const Lattice l = build(box);
        const double D = box.diameter;

        // Every bond joins touching spheres (centre distance D); no pair of
        // spheres overlaps.
        for (std::size_t b = 0; b < l.bonds.n_bonds(); ++b)
          EXPECT_NEAR((l.p.position[l.bonds.second(b)] - l.p.position[l.bonds.first(b)]).norm(),
                      D, 1e-9 * D);
        particles::NeighborList nl(0.0);
        nl.build(l.p);
        for (std::size_t i = 0; i < l.p.n_particles(); ++i)
          for (std::uint32_t k = nl.row_begin(i); k < nl.row_begin(i + 1); ++k)
            EXPECT_GT((l.p.position[nl.neighbor(k)] - l.p.position[i]).norm(), D * (1 - 1e-9));

        // A particle farther than 1.5 D from the lattice's bounding faces has
        // all its neighbours (they lie within D).
        std::size_t n_interior = 0;
        for (std::size_t i = 0; i < l.p.n_particles(); ++i)
          {
            EXPECT_LE(l.count[i], 12);
            if (!interior(l, l.p.position[i], 1.5 * D))
              continue;
            ++n_interior;
            EXPECT_EQ(l.count[i], 12) << "particle " << i;
            // 6 in the layer, 3 above and 3 below, above = mirror of below.
            std::vector<Vec3> up, down;
            int in_plane = 0;
            for (std::uint32_t k = l.bonds.incident_begin(i); k < l.bonds.incident_begin(i + 1); ++k)
              {
                const std::uint32_t b = l.bonds.incident(k);
                const std::uint32_t j = l.bonds.first(b) == i ? l.bonds.second(b) : l.bonds.first(b);
                Vec3 d = (l.p.position[j] - l.p.position[i]) / D;
                if (std::abs(d[axis]) < 1e-9)
                  ++in_plane;
                else
                  {
                    // layer spacing sqrt(2/3) D
                    EXPECT_NEAR(std::abs(d[axis]), std::sqrt(2.0 / 3.0), 1e-9);
                    const bool above = d[axis] > 0;
                    d[axis] = 0;
                    (above ? up : down).push_back(d);
                  }
              }
            EXPECT_EQ(in_plane, 6);
            ASSERT_EQ(up.size(), 3u);
            ASSERT_EQ(down.size(), 3u);
            for (const Vec3 &u : up)
              EXPECT_TRUE(std::any_of(down.begin(), down.end(),
                                      [&](const Vec3 &d) { return (d - u).norm() < 1e-9; }))
                << "not ABAB (HCP) stacking";
          }
        test::report("HCP interior particles checked, axis " + std::to_string(axis),
                     double(n_interior), 0.0);
        EXPECT_GT(n_interior, 20u) << "axis " << axis;
      }
  }

  // HcpBox::row_axis picks the in-layer axis of the close-packed rows:
  // every in-layer bond is then along that axis or at +-60 degrees to it,
  // so exactly one of x and y carries bonds (the other only +-30 degree
  // components), and interior particles keep their 12 bonds.
  TEST(Hcp, RowAxisTurnsTheLayers)
  {
    for (int row : {0, 1})
      {
        HcpBox box;
        box.upper    = Vec3(0.16, 0.16, 0.1);
        box.diameter = 0.02;
        box.row_axis = row;
        const Lattice l = build(box);
        const int across = 1 - row;
        std::size_t along_row = 0, along_across = 0;
        for (std::size_t b = 0; b < l.bonds.n_bonds(); ++b)
          {
            const Vec3 d = (l.p.position[l.bonds.second(b)] - l.p.position[l.bonds.first(b)]) / box.diameter;
            if (std::abs(d.z()) > 1e-9)
              continue;
            along_row += std::abs(std::abs(d[row]) - 1.0) < 1e-9;
            along_across += std::abs(d[across]) > 1.0 - 1e-9;
            // in the layer: along the row or at 60 degrees to it
            EXPECT_TRUE(std::abs(std::abs(d[row]) - 1.0) < 1e-9 || std::abs(std::abs(d[row]) - 0.5) < 1e-9);
          }
        EXPECT_GT(along_row, 100u) << "row axis " << row;
        EXPECT_EQ(along_across, 0u) << "row axis " << row;
        for (std::size_t i = 0; i < l.p.n_particles(); ++i)
          if (interior(l, l.p.position[i], 1.5 * box.diameter))
            EXPECT_EQ(l.count[i], 12);
      }
    HcpBox bad;
    bad.row_axis = bad.stacking_axis;
    EXPECT_THROW(particles::hcp_positions(bad), std::invalid_argument);
  }

  TEST(Hcp, InteriorDensityIsCloseAPacking)
  {
    // HCP fills pi/(3 sqrt 2) = 74.05% of space: sqrt(2)/D^3 spheres per
    // unit volume. Count the centres in an inner box away from the faces.
    HcpBox box;
    box.upper    = Vec3(0.4, 0.4, 0.4);
    box.diameter = 0.02;
    const std::vector<Vec3> x = particles::hcp_positions(box);
    const Vec3 a(0.1, 0.1, 0.1), b(0.3, 0.3, 0.3);
    const double count = double(std::count_if(x.begin(), x.end(), [&](const Vec3 &v) {
      return (v - a).minCoeff() >= 0 && (b - v).minCoeff() > 0;
    }));
    const double expected = std::sqrt(2.0) / std::pow(box.diameter, 3) * 0.2 * 0.2 * 0.2;
    // A 10 x 10 x 12 layer window: the boundary cut is at most one layer
    // of the ~12 in each direction, a few percent.
    test::report("HCP centres per volume in an inner window", count, expected);
    EXPECT_NEAR(count / expected, 1.0, 0.05);
  }
  // A sheet of HCP grains (Specimen/Lattice = hcp grains): 6 x 6 m, 3
  // layers of D = 0.1 m, grains of 1.3 m (13 D, the field cases' default).
  //  - no two centres closer than min_distance D = 0.98 D (the generator's
  //    rule: a broken bond releases at most a 2% overlap);
  //  - the grain boundaries cost centres: away from the edges the packing
  //    keeps more than 90% of HCP's (measured 0.917; 0.88 for grains of 8 D);
  //  - bonded with a tolerance of 0.15 D, middle-layer spheres keep at least
  //    10.5 bonds on average (measured 11.1; 12 inside a grain);
  //  - the lattice's orientation is gone at the sheet's scale: the in-layer
  //    bonds' sixfold order |<exp(6 i phi)>| is 1 for one lattice (every
  //    bond at a multiple of 60 degrees) and about 1/sqrt(N) for N grains
  //    at random angles; with the ~30 grains here (measured 0.23) it is
  //    asserted below 0.4;
  //  - the same seed gives the same sheet, another seed another.
  TEST(Hcp, GrainsTurnTheRowsAndKeepThePacking)
  {
    HcpBox box;
    box.diameter = 0.1;
    box.upper    = Vec3(6.0, 6.0, 2 * 0.1 * std::sqrt(2.0 / 3.0));
    particles::HcpGrains grains;
    grains.grain_size = 1.3;
    const std::vector<Vec3> x = particles::hcp_grain_positions(box, grains);
    const double D = box.diameter, L = 6.0, margin = 0.6;
    particles::ParticleStorage p;
    particles::add_spheres(p, x, D, 900.0, 0.0);
    {
      particles::NeighborList list(0.0);
      list.build(p);
      double closest = 1e9;
      for (std::size_t i = 0; i < x.size(); ++i)
        for (std::uint32_t k = list.row_begin(i); k < list.row_begin(i + 1); ++k)
          closest = std::min(closest, (x[list.neighbor(k)] - x[i]).norm());
      test::report("grains: closest centres / D", closest / D, 0.98);
      EXPECT_GE(closest, 0.98 * D * (1 - 1e-12));
    }
    const auto inner = [&](const Vec3 &v) {
      return v.x() > margin && v.x() < L - margin && v.y() > margin && v.y() < L - margin;
    };
    const double n_inner = double(std::count_if(x.begin(), x.end(), inner));
    const double hcp     = 3.0 * (L - 2 * margin) * (L - 2 * margin) / (0.5 * std::sqrt(3.0) * D * D);
    test::report("grains: centres per volume / HCP's", n_inner / hcp, 1.0);
    EXPECT_GT(n_inner / hcp, 0.90);
    EXPECT_LT(n_inner / hcp, 1.0 + 1e-9);

    particles::BondList bonds;
    particles::bond_touching_pairs(p, bonds, particles::BondParameters{}, 0, 0.15);
    bonds.finalize(p.n_particles());
    std::vector<int> count;
    bonds.intact_count(count);
    double sum = 0.0, n_middle = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (inner(x[i]) && std::abs(x[i].z() - box.upper.z() / 2) < 1e-6)
        sum += count[i], n_middle += 1.0;
    test::report("grains: mean bonds of a middle-layer interior sphere", sum / n_middle, 12.0);
    EXPECT_GE(sum / n_middle, 10.5);

    const auto sixfold_order = [](const particles::ParticleStorage &q, const particles::BondList &bl) {
      double c = 0.0, s = 0.0, n = 0.0;
      for (std::size_t b = 0; b < bl.n_bonds(); ++b)
        {
          const Vec3 d = q.position[bl.second(b)] - q.position[bl.first(b)];
          if (std::abs(d.z()) > 1e-6)
            continue;
          const double phi = std::atan2(d.y(), d.x());
          c += std::cos(6 * phi), s += std::sin(6 * phi), n += 1.0;
        }
      return std::hypot(c, s) / n;
    };
    test::report("grains: sixfold order of the in-layer bonds", sixfold_order(p, bonds), 0.0);
    EXPECT_LT(sixfold_order(p, bonds), 0.4);
    {
      // The check can fail: one lattice has order 1.
      const Lattice one = build(box);
      EXPECT_NEAR(sixfold_order(one.p, one.bonds), 1.0, 1e-9);
    }

    EXPECT_EQ(particles::hcp_grain_positions(box, grains), x);
    grains.seed = 2;
    EXPECT_NE(particles::hcp_grain_positions(box, grains), x);
    grains.grain_size = 1.5 * D;
    EXPECT_THROW(particles::hcp_grain_positions(box, grains), std::invalid_argument);
  }
} // namespace
