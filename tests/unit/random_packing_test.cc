// The random packing of Specimen/Lattice = random (particles/random_packing.h):
// no two spheres overlap, every centre lies in the box, the count is the
// solid fraction's, the same seed gives the same packing, and the bonds of
// its touching pairs point every way in the plane: the sixfold order
// |<w e^{6 i theta}>| of their in-plane directions, which is 1 for an HCP
// lattice (every bond along one of its three row directions or 30 degrees
// off them), is near 0, and the fabric's xx and yy parts are equal.
#include "particles/random_packing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
  using namespace floe;
  using particles::HcpBox;
  using particles::Vec3;

  /// A field sheet's patch: 3 layers' height of D = 121.6 mm (JZ20-2).
  HcpBox sheet_patch()
  {
    HcpBox box;
    box.diameter = 0.1216;
    box.lower    = Vec3::Zero();
    box.upper    = Vec3(3.0, 3.0, 2.0 * 0.1216 * std::sqrt(2.0 / 3.0));
    return box;
  }

  struct Fabric
  {
    std::size_t bonds = 0;
    double      order6 = 0.0, fxx = 0.0, fyy = 0.0, closest = 1e9;
  };

  /// Pairs closer than (1 + gap) D: their sixfold in-plane order and
  /// fabric tensor's xx, yy, over the pairs within 30 degrees of the plane
  /// (HCP's bonds to the next layer, 35 degrees up, point between its rows).
  Fabric fabric(const std::vector<Vec3> &x, double D, double gap)
  {
    Fabric               f;
    std::complex<double> s6 = 0.0;
    double               w_sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = i + 1; j < x.size(); ++j)
        {
          const Vec3   r = x[j] - x[i];
          const double d = r.norm();
          f.closest      = std::min(f.closest, d);
          if (d >= (1.0 + gap) * D || std::abs(r.z()) > 0.5 * d)
            continue;
          const double w = std::hypot(r.x(), r.y()) / d;
          s6 += w * std::polar(1.0, 6.0 * std::atan2(r.y(), r.x()));
          w_sum += w;
          f.fxx += r.x() * r.x() / (d * d);
          f.fyy += r.y() * r.y() / (d * d);
          ++f.bonds;
        }
    f.order6 = std::abs(s6) / w_sum;
    f.fxx /= double(f.bonds);
    f.fyy /= double(f.bonds);
    return f;
  }

  TEST(RandomPacking, SpheresDoNotOverlapAndFillTheBoxToTheFraction)
  {
    const HcpBox                box = sheet_patch();
    particles::RandomPacking    rp;
    const std::vector<Vec3>     x = particles::random_packing_positions(box, rp);
    const double                D = box.diameter;
    const Vec3                  e = box.upper - box.lower;
    const double volume = (e.x() + D) * (e.y() + D) * (e.z() + D);
    EXPECT_EQ(x.size(), std::size_t(std::llround(rp.solid_fraction * volume / (M_PI * D * D * D / 6.0))));
    for (const Vec3 &q : x)
      for (int d = 0; d < 3; ++d)
        {
          ASSERT_GE(q[d], box.lower[d]);
          ASSERT_LE(q[d], box.upper[d]);
        }
    // No overlap at all: a bonded pair's contact would start preloaded.
    EXPECT_GE(fabric(x, D, 0.1).closest, D);
  }

  TEST(RandomPacking, BondsPointEveryWayInThePlane)
  {
    const HcpBox            box = sheet_patch();
    const std::vector<Vec3> x   = particles::random_packing_positions(box, {});
    const Fabric            f   = fabric(x, box.diameter, 0.1);
    // About 4 of its 6.5 bonds per sphere at 0.1 D lie near the plane.
    EXPECT_GT(2.0 * double(f.bonds) / double(x.size()), 3.0);
    // Isotropic angles give |order6| of order 1/sqrt(bonds), 0.02 here,
    // and the walls order a slab a little (0.04-0.09 over seeds). HCP: 1.
    EXPECT_LT(f.order6, 0.15);
    EXPECT_NEAR(f.fxx / f.fyy, 1.0, 0.05);
    const std::vector<Vec3> hcp = particles::hcp_positions(box);
    EXPECT_GT(fabric(hcp, box.diameter, 1e-6).order6, 0.99);
  }

  TEST(RandomPacking, NoSphereIsLeftWithoutABond)
  {
    // A JZ9-3 tension specimen (2 m x 32 D x 3 layers' height, D = 68.4 mm)
    // whose seed-1 packing left one sphere in a corner, 1.1 D from every
    // other: in a grip it took the grip's whole motion (docs/validation.md,
    // "A random packing"). Every sphere kept has a neighbour within the
    // bond gap, and the packing kept is the whole one less such spheres.
    HcpBox box;
    box.diameter = 0.0684;
    box.lower    = Vec3::Zero();
    box.upper    = Vec3(2.0, 32 * 0.0684, 2.0 * 0.0684 * std::sqrt(2.0 / 3.0));
    particles::RandomPacking keep_all;
    keep_all.bond_gap          = -1.0;
    const auto          all    = particles::random_packing_positions(box, keep_all);
    const auto          bonded = particles::random_packing_positions(box, {});
    const double        reach  = 1.1 * box.diameter;
    const auto has_neighbour = [&](const std::vector<Vec3> &x, std::size_t i) {
      for (std::size_t j = 0; j < x.size(); ++j)
        if (j != i && (x[j] - x[i]).norm() < reach)
          return true;
      return false;
    };
    std::size_t loose = 0;
    for (std::size_t i = 0; i < all.size(); ++i)
      loose += !has_neighbour(all, i);
    std::printf("  spheres without a neighbour within 1.1 D, left undropped: %zu\n", loose);
    for (std::size_t i = 0; i < bonded.size(); ++i)
      ASSERT_TRUE(has_neighbour(bonded, i)) << "sphere " << i << " has no bond";
    EXPECT_EQ(bonded.size(), all.size() - loose);
  }

  TEST(RandomPacking, SameSeedSamePacking)
  {
    HcpBox box = sheet_patch();
    box.upper  = Vec3(2.0, 2.0, box.upper.z());
    particles::RandomPacking a, b;
    b.seed = 2;
    const auto x1 = particles::random_packing_positions(box, a);
    const auto x2 = particles::random_packing_positions(box, a);
    const auto x3 = particles::random_packing_positions(box, b);
    ASSERT_EQ(x1.size(), x2.size());
    for (std::size_t i = 0; i < x1.size(); ++i)
      EXPECT_EQ(x1[i], x2[i]);
    EXPECT_NE(x1[0], x3[0]);
  }

  TEST(RandomPacking, AFractionTheBoxCannotHoldIsRefusedByName)
  {
    HcpBox box = sheet_patch();
    box.upper  = Vec3(1.0, 1.0, box.upper.z());
    particles::RandomPacking rp;
    rp.solid_fraction = 0.68;
    rp.max_sweeps     = 2000;
    try
      {
        particles::random_packing_positions(box, rp);
        FAIL() << "a 0.68 random packing of a 3-layer slab was accepted";
      }
    catch (const std::runtime_error &e)
      {
        EXPECT_NE(std::string(e.what()).find("Packing fraction"), std::string::npos) << e.what();
      }
  }
} // namespace
