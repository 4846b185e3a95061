// The plate added mass's cost (docs/performance.md, "Plate added mass"):
// particles::PlateAddedMass::compute + finish_step on the JZ20-2 field sheet
// (12 x 8 m, 3 HCP layers of D = 121.6 mm: 22,572 nodes, cells of 4 D),
// floating in hydrostatic water, against the bond forces of the same sheet
// (BondList::compute, the step's largest kernel) in the same run. Each step
// the sheet gets a travelling vertical force wave, so the cell accelerations
// change and the conjugate gradients work every step.
// usage: floe_bench_plate_added_mass THREADS [STEPS [CELL [SOLVER]]]
//   CELL the cell size in diameters (4), SOLVER dense or fft (dense).
#include "particles/bond_list.h"
#include "particles/hcp_lattice.h"
#include "particles/hydrostatic_water.h"
#include "particles/integrator.h"
#include "particles/plate_added_mass.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace floe::particles;

int main(int argc, char **argv)
{
  const int threads = argc > 1 ? std::atoi(argv[1]) : 1;
  const int steps   = argc > 2 ? std::atoi(argv[2]) : 500;
  const double cell = argc > 3 ? std::atof(argv[3]) : 4.0;
  const bool   fft  = argc > 4 && std::strcmp(argv[4], "fft") == 0;
  if (argc > 4 && !fft && std::strcmp(argv[4], "dense") != 0)
    {
      std::fprintf(stderr, "floe_bench_plate_added_mass: SOLVER is dense or fft, not '%s'\n", argv[4]);
      return 2;
    }
  omp_set_num_threads(threads);
  const double D = 0.1216, r = 0.5 * D, V = 4.0 / 3.0 * M_PI * r * r * r;
  ParticleStorage p;
  HcpBox box;
  box.upper    = Vec3(12.0, 8.0, 0.1986);
  box.diameter = D;
  add_hcp_particles(p, box, 800.0, 100.0 * V);
  BondList bonds;
  BondParameters bp;
  bp.bond_modulus    = 1.276e9;
  bp.normal_strength = bp.shear_strength = 1e12; // the benchmark must not break bonds
  bond_touching_pairs(p, bonds, bp, 0);
  bonds.finalize(p.n_particles());
  HydrostaticWaterParameters w;
  w.level = 0.15; // about the sheet's draft
  HydrostaticWater water(w);
  PlateAddedMassParameters a;
  a.level     = w.level;
  a.cell_size = cell * D;
  a.solver    = fft ? AddedMassSolver::fft : AddedMassSolver::dense;
  a.footprint = 0.5 * std::sqrt(3.0) * D * D / 3.0;
  a.x_lower = -2.0, a.x_upper = 14.0, a.y_lower = -2.0, a.y_upper = 10.0;
  PlateAddedMass plate(a);
  const Vec3   g(0, 0, -9.81);
  const double dt = 1.8e-5;
  long   iterations = 0;
  double t_bonds = 0.0, t_plate = 0.0, t_compute = 0.0, t_integrate = 0.0, t_finish = 0.0;
  const auto seconds = [](auto t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  for (int k = 0; k < steps; ++k)
    {
      p.clear_forces();
      auto t0 = std::chrono::steady_clock::now();
      bonds.compute(p, dt, k * dt, nullptr, nullptr);
      t_bonds += seconds(t0);
      water.compute(p, g);
      for (std::size_t i = 0; i < p.n_particles(); ++i)
        p.force[i].z() += 50.0 * std::sin(0.8 * p.position[i].x() - 20.0 * k * dt);
      t0 = std::chrono::steady_clock::now();
      plate.compute(p, g, p.n_particles());
      t_compute += seconds(t0);
      iterations += plate.last_iterations();
      const auto t1 = std::chrono::steady_clock::now();
      advance_symplectic_euler(p, g, dt);
      t_integrate += seconds(t1);
      const auto t2 = std::chrono::steady_clock::now();
      plate.finish_step(p, dt);
      t_finish += seconds(t2);
      t_plate += seconds(t0);
    }
  // t_plate includes the integrator (a fraction of the bond time): it is
  // reported as an upper bound of the plate's own cost.
  std::printf("threads %d, %zu nodes, %zu bonds, %s solver, cells of %.3g D: %zu of %zu in the "
              "system, %d steps\n",
              threads, p.n_particles(), bonds.n_bonds(), fft ? "fft" : "dense", cell,
              plate.n_system_cells(), plate.n_cells(), steps);
  std::printf("bond forces            %.3f ms/step\n", 1e3 * t_bonds / steps);
  std::printf("plate added mass (+ integrator) %.3f ms/step (%.2f of the bond forces), "
              "%zu factorisations, %.1f CG iterations per step\n",
              1e3 * t_plate / steps, t_plate / t_bonds, plate.n_factorizations(),
              double(iterations) / steps);
  std::printf("  of which compute %.3f, integrator %.3f, finish_step %.3f ms/step\n", 1e3 * t_compute / steps,
              1e3 * t_integrate / steps, 1e3 * t_finish / steps);
}
