// The random packing's cost at setup (docs/performance.md, "Random
// packing"): particles::random_packing_positions for the JZ20-2 sheets of
// docs/validation.md ("A random packing"): 3 layers' height of D = 121.6 mm,
// 5.6 x 6 m, 12 x 6 m and 10 x 18 m, at the default fraction 0.55, against
// the HCP lattice of the same box (hcp_positions). One thread: the packing
// is serial.
// usage: floe_bench_random_packing
#include "particles/random_packing.h"

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace floe::particles;

int main()
{
  const double D = 0.1216;
  const double sizes[][2] = {{5.6, 6.0}, {12.0, 6.0}, {10.0, 18.0}};
  std::printf("%-12s %10s %12s %10s %12s\n", "sheet (m)", "spheres", "packing (s)", "HCP", "HCP (s)");
  for (const auto &s : sizes)
    {
      HcpBox box;
      box.diameter = D;
      box.lower    = Vec3::Zero();
      box.upper    = Vec3(s[0], s[1], 2.0 * D * std::sqrt(2.0 / 3.0));
      const auto t0 = std::chrono::steady_clock::now();
      const auto x  = random_packing_positions(box, RandomPacking{});
      const auto t1 = std::chrono::steady_clock::now();
      const auto h  = hcp_positions(box);
      const auto t2 = std::chrono::steady_clock::now();
      std::printf("%5.1f x %-4.1f %10zu %12.2f %10zu %12.4f\n", s[0], s[1], x.size(),
                  std::chrono::duration<double>(t1 - t0).count(), h.size(),
                  std::chrono::duration<double>(t2 - t1).count());
    }
}
