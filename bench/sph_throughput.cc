// SPH throughput (docs/performance.md, "SPH"): SPH particle-steps per second
// of particles::Sph::compute (neighbour rebuilds included) on
//  (a) ds: the lab specimen's 3,906 DS parts (0.2 x 0.2 x 0.5 m HCP, D = 20
//      mm, rho_SPH = 100 kg/m^3, c = 1650 m/s, h = 1.2 D, cubic spline),
//      random velocities in [-1, 1]^3 cm/s so the densities change;
//  (b) water: a 0.5 m cube of water at rest, dx = 12.5 mm (64,000 water
//      particles) in a 3-layer boundary tank, Tait, c = 10 sqrt(g H), h = 1.3 dx,
//      without and with the density diffusion (delta = 0.1).
// usage: floe_bench_sph_throughput THREADS [STEPS]
#include "particles/hcp_lattice.h"
#include "particles/integrator.h"
#include "particles/sph.h"
#include "particles/water_tank.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace floe::particles;

namespace
{
  double run(ParticleStorage &p, Sph &sph, const Vec3 &g, double dt, int steps, double &cpu_ratio)
  {
    double max_step = 0.0, t_sph = 0.0;
    const auto c0 = std::clock();
    const auto w0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k)
      {
        p.clear_forces();
        const auto t0 = std::chrono::steady_clock::now();
        sph.compute(p, dt, max_step);
        t_sph += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        max_step = advance_symplectic_euler(p, g, dt);
      }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    cpu_ratio = double(std::clock() - c0) / CLOCKS_PER_SEC / wall;
    return t_sph;
  }
} // namespace

int main(int argc, char **argv)
{
  const int threads = argc > 1 ? std::atoi(argv[1]) : 1;
  const int steps   = argc > 2 ? std::atoi(argv[2]) : 200;
  omp_set_num_threads(threads);
  {
    ParticleStorage p;
    Sph             sph;
    SphParameters   par;
    const double    D = 0.02;
    par.smoothing_length = 1.2 * D;
    par.skin             = 0.1 * D;
    sph.set_parameters(par);
    HcpBox box;
    box.upper    = Vec3(0.2, 0.2, 0.5);
    box.diameter = D;
    const double V = M_PI * D * D * D / 6;
    add_hcp_particles(p, box, 800.0, 100.0 * V);
    std::mt19937_64 gen(12345);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      {
        sph.add(i, SphKind::ds, 100.0, 100.0);
        p.velocity[i] = Vec3(u(gen), u(gen), u(gen));
      }
    double cpu = 0;
    const double t = run(p, sph, Vec3::Zero(), 3.1e-6, steps, cpu);
    std::printf("ds     threads %d: %zu DS parts, %zu pairs, %d steps, %.3f s in Sph::compute: "
                "%.3f M SPH particle-steps/s (cpu/wall %.2f)\n",
                threads, sph.n_sph(), sph.n_pairs(), steps, t, sph.n_sph() * double(steps) / t / 1e6, cpu);
  }
  // The water twice: without and with the density diffusion (delta = 0.1,
  // the parameter file's default), whose cost is the extra pair term.
  for (const double delta : {0.0, 0.1})
    {
      ParticleStorage p;
      Sph             sph;
      SphParameters   par;
      const double    dx = 0.0125, H = 0.5, g = 9.81;
      par.smoothing_length  = 1.3 * dx;
      par.skin              = 0.2 * dx;
      par.eos.type          = SphEosType::tait;
      par.eos.sound_speed   = 10 * std::sqrt(g * H);
      par.eos.cutoff        = 0.0;
      par.density_diffusion = delta;
      par.gravity           = Vec3(0, 0, -g);
      sph.set_parameters(par);
      WaterBlock w;
      w.upper   = Vec3(H, H, H);
      w.spacing = dx;
      w.surface = H;
      add_water_block(p, sph, w);
      TankBoundary tb;
      tb.upper   = Vec3(H, H, H);
      tb.spacing = dx;
      tb.surface = H;
      add_tank_boundary(p, sph, tb);
      double cpu = 0;
      const int n = std::max(1, steps / 4);
      const double t = run(p, sph, Vec3(0, 0, -g), sph.cfl_time_step(std::sqrt(2 * g * H)), n, cpu);
      std::printf("water  threads %d, delta %.1f: %zu water + %zu boundary, %zu pairs, %d steps, "
                  "%.3f s in Sph::compute: %.3f M SPH particle-steps/s (cpu/wall %.2f)\n",
                  threads, delta, sph.n_of(SphKind::water), sph.n_of(SphKind::boundary),
                  sph.n_pairs(), n, t, sph.n_sph() * double(n) / t / 1e6, cpu);
    }
  return 0;
}
