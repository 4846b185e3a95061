// simulation/fnv1a.h against the published FNV-1a 64-bit test vectors
// (Fowler, Noll, Vo: "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c,
// "foobar" -> 85944171f73967e8), and the calibration cache's own basis.
#include "simulation/fnv1a.h"

#include <gtest/gtest.h>

TEST(Fnv1a, PublishedTestVectorsOnTheStandardBasis)
{
  EXPECT_EQ(floe::fnv1a_hex(""), "cbf29ce484222325");
  EXPECT_EQ(floe::fnv1a_hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(floe::fnv1a_hex("foobar"), "85944171f73967e8");
}

TEST(Fnv1a, TheCalibrationCacheBasisStartsFromItsOwnValue)
{
  // The empty text hashes to the basis itself: 1469598103934665603 is
  // 0x14650fb0739d0383.
  EXPECT_EQ(floe::fnv1a_hex("", floe::fnv1a_calibration_cache_basis), "14650fb0739d0383");
  EXPECT_NE(floe::fnv1a_hex("a", floe::fnv1a_calibration_cache_basis), floe::fnv1a_hex("a"));
}
