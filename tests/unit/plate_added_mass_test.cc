// The water's inertia under a floating sheet (particles/plate_added_mass.h).
//
//  - The added-mass operator against the baffled piston: a flat patch
//    moving normal to a rigid plane bounding deep water, in potential flow,
//    carries the added mass rho_w/(2 pi) int int dA dA'/|x - x'|. A square of
//    side L: (4/3)(1 - sqrt 2 + 3 ln(1 + sqrt 2)) rho_w L^3/(2 pi) =
//    0.47320 rho_w L^3; a disc of radius R: 8/3 rho_w R^3 (the low-frequency
//    radiation mass of a baffled piston). The square is tiled by whole
//    cells, so its only error is the quadrature (0.5%); the disc is a
//    staircase of cells of the same area (2%: a square and a disc of equal
//    area already differ by 1.2%).
//  - A floating bonded block released 3 mm above its equilibrium heaves at
//    omega^2 = k/(M + m_a), k = rho_w g dV_sub/dz the stack's own
//    hydrostatic stiffness, m_a the rectangle's baffled-piston mass: within
//    2% in period on cells of 0.15 m (an eighth of the block), and closer
//    than on cells of 0.3 m (the bilinear shares blur the block's edges over
//    half a cell, which lowers m_a: -1.5% and -3.4% in period measured);
//    without the plate added mass at omega^2 = k/M (1%), which shows the
//    period is measured right. The block is 1.2 m square
//    and stiff (its flexural length (D_f/(rho_w g))^1/4 = 2.0 m is longer
//    than it), so it heaves as a rigid piston.
//  - The energy the water takes equals the work its force does, and a
//    floating block's mechanical energy plus it is conserved within the
//    integrator's error (0.5% of the initial heave energy).
//  - Both solvers (dense, fft) solve the same system: the same forces to
//    the solve's tolerance, the same heave.
#include "particles/bond_list.h"
#include "particles/hcp_lattice.h"
#include "particles/plate_added_mass.h"
#include "water_support.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

using namespace floe;
using particles::Vec3;

namespace
{
  constexpr double rho_w = 1025.0;

  /// int int dA dA'/|x - x'| over an a x b rectangle (closed form; a = b = 1
  /// gives 2.97321).
  double rectangle_self_integral(double a, double b)
  {
    const double d = std::hypot(a, b);
    return 2.0 / 3.0 * (a * a * a + b * b * b - d * d * d) + 2.0 * a * b * b * std::asinh(a / b) +
           2.0 * a * a * b * std::asinh(b / a);
  }

  particles::PlateAddedMass grid(double s, std::size_t n)
  {
    particles::PlateAddedMassParameters a;
    a.density   = rho_w;
    a.cell_size = s;
    a.footprint = 1.0;
    a.x_upper = a.y_upper = s * double(n);
    return particles::PlateAddedMass(a);
  }

  /// Added mass of the cells, all accelerated at 1 m/s^2: minus the sum of
  /// the water's forces.
  double uniform_added_mass(const particles::PlateAddedMass &plate,
                            const std::vector<std::size_t> &cells, double area)
  {
    const auto w = plate.water_force(cells, std::vector<double>(cells.size(), area),
                                     std::vector<double>(cells.size(), 1.0));
    double m = 0.0;
    for (double f : w)
      m -= f;
    return m;
  }
} // namespace

TEST(PlateAddedMass, RectangleIntegralIsTheUnitSquaresConstant)
{
  EXPECT_NEAR(rectangle_self_integral(1, 1),
              4.0 / 3.0 * (1 - std::sqrt(2.0) + 3 * std::log(1 + std::sqrt(2.0))), 1e-12);
  EXPECT_NEAR(rectangle_self_integral(2, 0.5), rectangle_self_integral(0.5, 2), 1e-12);
}

TEST(PlateAddedMass, SquareHasTheBaffledPistonMass)
{
  for (std::size_t n : {4, 8, 16})
    {
      const double L = 2.0, s = L / double(n);
      const auto plate = grid(s, n);
      std::vector<std::size_t> cells;
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i = 0; i < n; ++i)
          cells.push_back(plate.cell_of((double(i) + 0.5) * s, (double(j) + 0.5) * s));
      ASSERT_EQ(plate.n_cells(), n * n);
      const double m     = uniform_added_mass(plate, cells, s * s);
      const double exact = rho_w * rectangle_self_integral(L, L) / (2.0 * M_PI);
      test::report("square piston " + std::to_string(n) + "^2 cells: added mass (kg)", m, exact);
      EXPECT_NEAR(m, exact, 0.005 * exact);
    }
}

TEST(PlateAddedMass, DiscHasTheBaffledPistonMass)
{
  const std::size_t n = 24;
  const double      s = 0.1, R = 1.0, c0 = 0.5 * s * double(n);
  const auto plate = grid(s, n);
  std::vector<std::size_t> cells;
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i)
      if (std::hypot((double(i) + 0.5) * s - c0, (double(j) + 0.5) * s - c0) < R)
        cells.push_back(plate.cell_of((double(i) + 0.5) * s, (double(j) + 0.5) * s));
  const double R_area = std::sqrt(double(cells.size()) * s * s / M_PI); // the same area
  const double m      = uniform_added_mass(plate, cells, s * s);
  const double exact  = 8.0 / 3.0 * rho_w * R_area * R_area * R_area;
  test::report("disc piston (" + std::to_string(cells.size()) + " cells): added mass (kg)", m, exact);
  EXPECT_NEAR(m, exact, 0.02 * exact);
}

TEST(PlateAddedMass, RefusesBadGrids)
{
  particles::PlateAddedMassParameters a;
  a.cell_size = 0.0;
  a.footprint = 1.0;
  a.x_upper = a.y_upper = 1.0;
  EXPECT_THROW(particles::PlateAddedMass{a}, std::invalid_argument);
  a.cell_size = 1e-3; // 10^6 cells
  EXPECT_THROW(particles::PlateAddedMass{a}, std::invalid_argument);
}

namespace
{
  struct Heave
  {
    double period = 0.0, expected = 0.0, energy_error = 0.0, water_energy_peak = 0.0;
  };

  /// A 12 x 14-row x 3-layer block of D = 0.1 m floating in still water,
  /// lifted 3 mm from its equilibrium and released; the period of its mean
  /// height over two cycles.
  Heave heave(bool with_plate, double cell = 0.0,
              particles::AddedMassSolver solver = particles::AddedMassSolver::dense)
  {
    const double D = 0.1, r = 0.5 * D, s_layer = D * std::sqrt(2.0 / 3.0), g = 9.81;
    const int    layers = 3;
    const double V = 4.0 / 3.0 * M_PI * r * r * r;
    test::WaterScene sc;
    particles::HcpBox box;
    box.lower    = Vec3::Zero();
    box.diameter = D;
    box.upper    = Vec3(11.5 * D, 13.5 * D * std::sqrt(3.0) / 2.0, (layers - 1) * s_layer);
    particles::add_hcp_particles(sc.p, box, 800.0, 100.0 * V);
    particles::BondParameters bp;
    bp.bond_modulus    = 1e8;
    bp.normal_strength = bp.shear_strength = 1e12; // must not break
    particles::bond_touching_pairs(sc.p, sc.bonds, bp, 0);
    sc.use_bonds = true;
    sc.gravity   = Vec3(0, 0, -g);
    const std::size_t n = sc.p.n_particles();

    // Equilibrium level: sum V_cap = M / rho_w (bisection), and the stack's
    // hydrostatic stiffness there by a central difference.
    double M = 0.0, x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (std::size_t i = 0; i < n; ++i)
      {
        M += sc.p.mass(i);
        x0 = std::min(x0, sc.p.position[i].x()), x1 = std::max(x1, sc.p.position[i].x());
        y0 = std::min(y0, sc.p.position[i].y()), y1 = std::max(y1, sc.p.position[i].y());
      }
    const double level = test::floating_level(sc.p, rho_w, -r, (layers - 1) * s_layer + r), dz = 1e-4;
    const auto displaced = [&](double l) { return test::displaced_volume(sc.p, l); };
    const double k     = rho_w * g * (displaced(level + dz) - displaced(level - dz)) / (2 * dz);

    particles::HydrostaticWaterParameters w;
    w.density = rho_w;
    w.level   = level - 0.003; // the block starts 3 mm above its equilibrium
    sc.hydrostatic = std::make_unique<particles::HydrostaticWater>(w);
    // The block's plan: its footprint per node times the nodes, in the
    // rectangle of its lattice extents (one spacing wider than the centres).
    const double footprint = 0.5 * std::sqrt(3.0) * D * D / layers;
    double a = (x1 - x0) + D, b = (y1 - y0) + 0.5 * std::sqrt(3.0) * D;
    const double scale = std::sqrt(double(n) * footprint / (a * b));
    a *= scale, b *= scale;
    const double m_a = with_plate ? rho_w * rectangle_self_integral(a, b) / (2.0 * M_PI) : 0.0;
    if (with_plate)
      {
        particles::PlateAddedMassParameters pa;
        pa.density   = rho_w;
        pa.level     = w.level;
        pa.cell_size = cell;
        pa.footprint = footprint;
        pa.solver    = solver;
        pa.x_lower = x0 - 1.0, pa.x_upper = x1 + 1.0, pa.y_lower = y0 - 1.0, pa.y_upper = y1 + 1.0;
        sc.plate = std::make_unique<particles::PlateAddedMass>(pa);
      }
    sc.finalize(0.1 * D);
    const double pn = M_PI * r / 2 * bp.bond_modulus;
    sc.dt = 0.3 * std::sqrt(sc.p.mass(0) / pn);

    Heave h;
    h.expected = 2.0 * M_PI * std::sqrt((M + m_a) / k);
    // Mean height about its equilibrium (the start minus 3 mm): the upward
    // zero crossings, interpolated; two full periods after the first.
    double z_eq = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      z_eq += sc.p.position[i].z();
    z_eq = z_eq / double(n) - 0.003;
    const auto mean_offset = [&] {
      double z = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        z += sc.p.position[i].z();
      return z / double(n) - z_eq;
    };
    const auto energy = [&] {
      double e = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        e += 0.5 * sc.p.mass(i) * sc.p.velocity[i].squaredNorm() + sc.p.mass(i) * g * sc.p.position[i].z() +
             sc.hydrostatic->potential(r, sc.p.position[i].z(), g);
      return e + sc.bond_energy + (sc.plate ? sc.plate->energy_taken() : 0.0);
    };
    sc.water_step(); // the bond energy of the start
    const double e0 = energy(), heave_energy = 0.5 * k * 0.003 * 0.003;
    std::vector<double> crossings;
    double previous = mean_offset(), t_prev = sc.time;
    while (crossings.size() < 3 && sc.time < 10.0 * h.expected)
      {
        sc.water_step();
        const double z = mean_offset();
        if (previous < 0.0 && z >= 0.0)
          crossings.push_back(t_prev + (sc.time - t_prev) * (-previous) / (z - previous));
        previous = z, t_prev = sc.time;
        h.energy_error = std::max(h.energy_error, std::abs(energy() - e0) / heave_energy);
        if (sc.plate)
          h.water_energy_peak = std::max(h.water_energy_peak, sc.plate->energy_taken() / heave_energy);
      }
    h.period = crossings.size() == 3 ? 0.5 * (crossings[2] - crossings[0]) : 0.0;
    return h;
  }
} // namespace

TEST(PlateAddedMass, FloatingBlockHeavesWithTheWatersInertia)
{
  const Heave free = heave(false);
  test::report("heave period without the plate added mass (s)", free.period, free.expected);
  EXPECT_NEAR(free.period, free.expected, 0.01 * free.expected);
  const Heave plate = heave(true, 0.15), coarse = heave(true, 0.3);
  test::report("heave period, plate added mass on cells of 0.15 m (s)", plate.period, plate.expected);
  test::report("heave period, plate added mass on cells of 0.3 m (s)", coarse.period, coarse.expected);
  EXPECT_NEAR(plate.period, plate.expected, 0.02 * plate.expected);
  EXPECT_LT(std::abs(plate.period - plate.expected), std::abs(coarse.period - coarse.expected));
  // The water holds up to most of the heave energy (m_a >> M) and gives it
  // back: the ledger with the water's share closes.
  test::report("largest energy error / heave energy", plate.energy_error, 0.0);
  EXPECT_GT(plate.water_energy_peak, 0.5);
  EXPECT_LT(plate.energy_error, 0.005);
  // The fft solver solves the same system to the same tolerance: the same
  // heave (1e-6 of the period, far below the 2% the model is held to). On
  // the coarse cells: on a grid this small the dense products are cheaper.
  const Heave fft = heave(true, 0.3, particles::AddedMassSolver::fft);
  test::report("heave period, fft solver, cells of 0.3 m (s)", fft.period, coarse.period);
  EXPECT_NEAR(fft.period, coarse.period, 1e-6 * coarse.period);
  EXPECT_LT(fft.energy_error, 0.005);
}

// A piece pushed below the lid is a body of its own (Water/Added mass
// depth): a floating 1 x 1 m patch of 100 nodes in equilibrium (no net
// force) with a broken piece standing on end 0.55 m below it, ten nodes in
// a vertical line under one cell centre, lifted by their buoyancy B - m g.
// Without a lid depth the piece shares that cell's column with the patch
// above it, and the column's water force is shared by mass: the patch is
// pushed down by a part of the piece's buoyancy (measured 12.6%) before
// the piece has reached it, and the piece rises a little slower (-2.8%).
// That is the column model's artefact, not the water's: the patch is
// pushed because the piece is in its column, whatever the water between. With a lid depth of 0.2 m (the piece deeper than 2 d) the
// piece takes no share: it rises at exactly (B - m g)/m and the patch feels
// nothing. With its top at 0.3 m, between d and 2 d, its top node takes
// part of a share: the push on the patch lies between the two.
TEST(PlateAddedMass, IceBelowTheLidIsNotTiedToTheSheet)
{
  const double g = 9.81, m = 9.0, net_up = 0.14 * m * g; // buoyancy minus weight per node (N)
  struct Result
  {
    double piece_acceleration = 0.0, force_on_patch = 0.0;
  };
  const auto run = [&](double lid_depth, double top_depth) {
    particles::ParticleStorage p;
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i)
        p.add(Vec3(0.05 + 0.1 * i, 0.05 + 0.1 * j, 0.0), 0.05, m);
    const std::size_t first = p.n_particles();
    for (int k = 0; k < 10; ++k)
      p.add(Vec3(0.625, 0.625, -top_depth - 0.1 * k), 0.05, m); // a cell centre
    p.update_inverse_masses();
    p.clear_forces();
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      p.force[i].z() = m * g + (i >= first ? net_up : 0.0); // the patch floats
    particles::PlateAddedMassParameters a;
    a.density   = rho_w;
    a.cell_size = 0.25;
    a.footprint = 0.01;
    a.lid_depth = lid_depth;
    a.x_upper = a.y_upper = 1.0;
    particles::PlateAddedMass plate(a);
    plate.compute(p, Vec3(0, 0, -g), p.n_particles());
    Result r;
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      if (i >= first)
        r.piece_acceleration += (p.force[i].z() - m * g) / m / 10.0;
      else
        r.force_on_patch += p.force[i].z() - m * g;
    return r;
  };
  const double free_rise = net_up / m, buoyancy = 10.0 * net_up;
  const Result tied = run(0.0, 0.55), below = run(0.2, 0.55), part = run(0.2, 0.3);
  test::report("no lid depth: force on the patch / the piece's buoyancy", tied.force_on_patch / buoyancy,
               0.0);
  test::report("no lid depth: the piece's acceleration (m/s^2)", tied.piece_acceleration, free_rise);
  test::report("lid 0.2 m deep, piece 0.55 m down: acceleration (m/s^2)", below.piece_acceleration,
               free_rise);
  test::report("lid 0.2 m deep, piece 0.3 m down: force on the patch / buoyancy",
               part.force_on_patch / buoyancy, 0.0);
  EXPECT_LT(tied.force_on_patch, -0.05 * buoyancy); // the artefact is there without the depth
  EXPECT_LT(tied.piece_acceleration, free_rise);
  EXPECT_NEAR(below.piece_acceleration, free_rise, 1e-12);
  EXPECT_NEAR(below.force_on_patch, 0.0, 1e-9);
  EXPECT_LT(part.force_on_patch, 0.0);
  EXPECT_GT(part.force_on_patch, tied.force_on_patch);
  particles::PlateAddedMassParameters bad;
  bad.cell_size = 0.25, bad.footprint = 0.01, bad.lid_depth = -1.0;
  bad.x_upper = bad.y_upper = 1.0;
  EXPECT_THROW(particles::PlateAddedMass{bad}, std::invalid_argument);
}

// The solve itself, and its independence of the thread count. A floating
// patch of 20 x 20 nodes, one at each cell centre (so each node is its
// cell's whole column), takes a vertical force wave that changes every
// step, so that the conjugate gradients iterate from the last step's
// solution with the first step's preconditioner. Its last row is held above
// the water for the first three steps and then lowered into it, so that 20
// cells join a system already factored (and a new factor is taken). Each
// step the columns' accelerations
// a = (F + W)/m must satisfy the added-mass system: the water's force W
// equals -(M_a a) from the operator itself (water_force) to the solver's
// tolerance (1e-10 of |F|; checked at 1e-9). And the forces on two threads
// are the same bits as on one (docs/reliability.md: a run repeats bit for
// bit on any thread count). Both solvers (Water/Added mass solver): the
// fft one, matrix-free, takes no factor, and its forces equal the dense
// one's to the tolerance (checked at 1e-8 of the largest).
TEST(PlateAddedMass, SolvesTheSystemTheSameOnAnyThreadCount)
{
  const double s = 0.125, m = 9.0, g = 9.81; // s exact in binary: the nodes sit on the centres
  const int    n = 20, steps = 6, lowered_at = 3;
  std::size_t  factors = 0, cells_at_end = 0;
  int          iterations = 0;
  const auto run = [&](int threads, double &worst_residual, particles::AddedMassSolver solver) {
    omp_set_num_threads(threads);
    particles::ParticleStorage p;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        p.add(Vec3(s * (i + 2.5), s * (j + 2.5), j == n - 1 ? 1.0 : 0.0), 0.05, m);
    p.update_inverse_masses();
    particles::PlateAddedMassParameters a;
    a.density   = rho_w;
    a.cell_size = s;
    a.footprint = s * s; // each node covers its cell
    a.x_upper = a.y_upper = 24 * s;
    a.solver              = solver;
    particles::PlateAddedMass plate(a);
    std::vector<double> forces;
    worst_residual = 0.0;
    for (int k = 0; k < steps; ++k)
      {
        if (k == lowered_at)
          for (int i = 0; i < n; ++i)
            p.position[std::size_t(i + n * (n - 1))].z() = 0.0;
        p.clear_forces();
        std::vector<double> F(p.n_particles());
        for (std::size_t i = 0; i < p.n_particles(); ++i)
          {
            const Vec3 &x = p.position[i];
            F[i] = 0.3 * m * g * std::sin(2.0 * M_PI * x.x() / 1.3 + 0.4 * k) * std::cos(x.y() / 0.7);
            p.force[i].z() = m * g + F[i]; // the floating patch's buoyancy, and the wave
          }
        plate.compute(p, Vec3(0, 0, -g), p.n_particles());
        iterations = std::max(iterations, plate.last_iterations());
        EXPECT_TRUE(plate.last_converged()) << "step " << k;
        EXPECT_LE(plate.last_relative_residual(), 1e-10) << "step " << k;
        std::vector<std::size_t> cells;
        std::vector<double>      W, acc;
        double                   f_norm = 0.0;
        for (std::size_t i = 0; i < p.n_particles(); ++i)
          {
            forces.push_back(p.force[i].z());
            if (p.position[i].z() > 0.5)
              continue; // above the water
            const int ii = int(i) % n, jj = int(i) / n;
            cells.push_back(std::size_t(ii + 2) + 24 * std::size_t(jj + 2));
            W.push_back(p.force[i].z() - m * g - F[i]);
            acc.push_back((F[i] + W.back()) / m);
            f_norm += F[i] * F[i];
          }
        const auto direct = plate.water_force(cells, std::vector<double>(cells.size(), s * s), acc);
        double r = 0.0;
        for (std::size_t c = 0; c < cells.size(); ++c)
          r += (direct[c] - W[c]) * (direct[c] - W[c]);
        worst_residual = std::max(worst_residual, std::sqrt(r / f_norm));
      }
    factors      = plate.n_factorizations();
    cells_at_end = plate.n_system_cells();
    omp_set_num_threads(1);
    return forces;
  };
  std::vector<double> dense;
  for (const auto solver : {particles::AddedMassSolver::dense, particles::AddedMassSolver::fft})
    {
      const bool fft = solver == particles::AddedMassSolver::fft;
      SCOPED_TRACE(fft ? "fft solver" : "dense solver");
      double residual_1 = 0.0, residual_2 = 0.0;
      iterations = 0;
      const auto one = run(1, residual_1, solver), two = run(2, residual_2, solver);
      test::report(std::string("largest |W - (-M_a a)| / |F| over the steps, 1 thread, ") +
                     (fft ? "fft" : "dense") + " solver",
                   residual_1, 0.0);
      test::report(std::string("most CG iterations of a solve, ") + (fft ? "fft" : "dense") + " solver",
                   iterations, 0.0);
      EXPECT_EQ(factors, fft ? 0u : 2u) << "dense: one factor at the start and one when the row joined";
      EXPECT_LT(residual_1, 1e-9);
      EXPECT_LT(residual_2, 1e-9);
      EXPECT_EQ(cells_at_end, std::size_t(n * n)) << "the lowered row did not join";
      ASSERT_EQ(one.size(), two.size());
      std::size_t differ = 0;
      for (std::size_t i = 0; i < one.size(); ++i)
        differ += one[i] != two[i];
      EXPECT_EQ(differ, 0u) << "forces that differ between 1 and 2 threads";
      if (!fft)
        {
          dense = one;
          continue;
        }
      ASSERT_EQ(one.size(), dense.size());
      double largest = 0.0, worst = 0.0;
      for (std::size_t i = 0; i < one.size(); ++i)
        largest = std::max(largest, std::abs(dense[i])),
        worst   = std::max(worst, std::abs(one[i] - dense[i]));
      test::report("largest |fft - dense| node force / largest force", worst / largest, 0.0);
      EXPECT_LT(worst, 1e-8 * largest);
    }
}
