// Stability suite: "an adaptive option lowers dt when SPH velocities grow"
// (issue "Hard cases stay numerically stable"). The start-up CFL step
// 0.25 h/(c + v_max) assumes v_max = sqrt(2 g depth), the free fall from the
// water depth; water that falls from higher outruns it. Here the dam-break
// column (cases/dam-break: 800 particles, c = 10.59 m/s) is released 0.3 m
// above the tank floor and falls, strikes and splashes for 0.35 s (about
// 3 m/s, against the 1.5 m/s assumed). Bounds, at every series row:
//  - with Time/Adaptive SPH step the step stays within the CFL step of the
//    speeds then, to 2% (the step is chosen at its start; the speed grows
//    within it), and it was lowered below the start-up one;
//  - without it the fixed step exceeds the CFL step by more than 5% (the
//    scene does outrun the start-up estimate, so the test can fail);
//  - finite.
#include "analysis/series_file.h"
#include "lab_support.h"
#include "simulation/parameters.h"
#include "simulation/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace
{
  struct Fall
  {
    double worst_ratio = 0.0; ///< max over rows of dt / (0.25 h/(c + v_water))
    double start_step = 0.0, smallest_step = 0.0;
    bool   finite = true;
  };

  Fall drop_water(bool adaptive)
  {
    const floe::test::TempDir dir(adaptive ? "adaptive-on" : "adaptive-off");
    const auto c = floe::test::quiet_case(
      FLOE_SOURCE_DIR "/cases/dam-break/case.prm",
      {{"Water/Block lower", "0, 0, 0.3"},
       {"Water/Block upper", "0.05715, 0.02286, 0.4143"},
       {"Water/Level", "0.4143"},
       {"Water/Tank upper", "0.28575, 0.02286, 0.45"},
       {"Time/End time", "0.35"},
       {"Time/Adaptive SPH step", adaptive ? "true" : "false"}},
      dir);
    std::ostringstream info;
    floe::simulation::Simulation sim(c, info);
    sim.setup();
    sim.run();
    Fall f;
    f.start_step    = sim.report().time_step;
    f.smallest_step = sim.smallest_time_step();
    const double h = sim.report().smoothing_length, sound = c.sph.eos.sound_speed;
    const floe::analysis::SeriesFile s(dir.path() + "/series.h5");
    const auto &dt = s.column("time_step");
    const auto &v  = s.column("water_max_speed");
    for (std::size_t r = 0; r < dt.size(); ++r)
      f.worst_ratio = std::max(f.worst_ratio, dt[r] / (0.25 * h / (sound + v[r])));
    const auto &p = sim.particles();
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      f.finite = f.finite && p.position[i].allFinite() && p.velocity[i].allFinite();
    return f;
  }

  TEST(Stability, AdaptiveStepFollowsTheSphSpeeds)
  {
    const Fall fixed = drop_water(false), adaptive = drop_water(true);
    if (std::getenv("FLOE_TEST_VERBOSE"))
      std::printf("  [floe] falling water: dt / CFL step at most %.4f fixed, %.4f adaptive "
                  "(smallest step %.3g s, start-up %.3g s)\n",
                  fixed.worst_ratio, adaptive.worst_ratio, adaptive.smallest_step,
                  adaptive.start_step);
    EXPECT_GT(fixed.worst_ratio, 1.05) << "the fall no longer outruns the start-up estimate";
    EXPECT_LT(adaptive.worst_ratio, 1.02);
    EXPECT_LT(adaptive.smallest_step, adaptive.start_step);
    EXPECT_EQ(fixed.smallest_step, fixed.start_step);
    EXPECT_TRUE(fixed.finite && adaptive.finite);
  }
} // namespace
