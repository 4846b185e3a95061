// Two-way particle-structure coupling (issue "Contact"): particles against
// the contact surface of a deal.II structure, the structure advanced with
// the impulse the particles gave it (contact/surface_coupling.h).
//  - A cluster of steel spheres settling on a cantilever near its tip: the
//    tip deflection equals the static deflection under the spheres' weight
//    within 2% (the weight put on the same surface points by hand, solved
//    by the structure's own static solve: no particle in the reference).
//  - One sphere dropped on the cantilever: k = 1 and k = 10 particle
//    substeps per structure step give the same peak contact force and the
//    same peak tip deflection within 2%.
//  - A sphere against the JZ20-2 cone mesh (meshes/jz20-2-cone.geo, degree
//    2): the contact force is normal to the cone within 0.5 degrees.
//  - Ice placed inside the structure is refused before the run.
//  - The ice load's interval mean (series <group>_Fz_mean) integrates to
//    the momentum the ice gave the structure (Newton's third law).
#include "analysis/series_file.h"
#include "contact/surface_coupling.h"
#include "particles/integrator.h"
#include "simulation/input_error.h"
#include "simulation/simulation.h"
#include "structure/parameters.h"
#include "structure/structure.h"

#include "lab_support.h"
#include "structure_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace
{
  using namespace floe;
  using particles::Vec3;
  using structure::Structure;

  floe::test::MeshFolderCleanup cleanup;
  constexpr double pi = floe::test::beam_pi;

  particles::DesContactLaw wall_law(double mu, double damping = 0.7)
  {
    particles::DesContactParameters p;
    p.stiffness_scale = 152.38; // eq 9
    p.friction        = mu;
    p.normal_damping  = damping;
    return particles::DesContactLaw(p);
  }

  /// A 1 m steel cantilever (0.1 x 0.05 m) whose top and sides are the contact surface.
  structure::StructureParameters beam(double zeta, double f_a, double f_b)
  {
    floe::test::Beam b;
    b.L  = 1.0;
    b.nx = 10;
    b.ny = 2;
    b.nz = 2;
    auto p                = floe::test::beam_parameters(b, 2);
    p.contact_groups      = {"sides"};
    p.damping_ratio       = zeta;
    p.damping_frequencies = {{f_a, f_b}};
    return p;
  }

  double tip_deflection(const Structure &s)
  {
    return s.monitor_value(s.displacement(), 0)[2];
  }

  /// Advance particles and structure together for t_end: k particle steps
  /// of dt per structure step. Calls watch(t) after every particle step.
  template <class Watch>
  void co_simulate(Structure &s, contact::SurfaceCoupling &c, particles::ParticleStorage &p,
                   const particles::DesContactLaw &law, const Vec3 &g, double dt, unsigned k,
                   double t_end, Watch &&watch)
  {
    s.set_time_step(k * dt);
    double t = 0.0;
    while (t < t_end - 0.5 * dt)
      {
        c.begin_step(t);
        for (unsigned sub = 0; sub < k; ++sub)
          {
            p.clear_forces();
            c.particle_substep(p, law, t, dt, nullptr);
            particles::advance_symplectic_euler(p, g, dt);
            t += dt;
            watch(t);
          }
        c.end_step();
        s.clear_load();
        s.apply_surface_forces();
        s.advance();
      }
  }
} // namespace

TEST(Coupling, SpheresOnCantileverTipGiveTheStaticDeflection)
{
  const Vec3   g(0, 0, -9.81);
  const double r = 0.01, rho = 7850.0, m = rho * 4.0 / 3.0 * pi * r * r * r;
  const auto   law = wall_law(0.3);
  // 4 x 2 spheres on the top face (z = 0.05) between x = 0.9 and 0.96.
  particles::ParticleStorage p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j)
      p.add(Vec3(0.9 + 0.02 * i, 0.04 + 0.02 * j, 0.05 + r - m * 9.81 / law.normal_stiffness(r)), r, m);
  p.update_inverse_masses();
  const double weight = 8 * m * 9.81;

  // Reference: the weights put on the top surface by hand, static solve.
  double reference = 0.0;
  {
    Structure s(beam(0.0, 40, 250));
    s.setup();
    auto &surf = s.surface("sides");
    surf.clear_forces();
    // the surface's triangles as contact/ sees them (no contact computed)
    const contact::SurfaceCoupling view(surf, 0.01);
    const contact::TriangleSurface &tri = view.triangles();
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      {
        // the top-face triangle right below the sphere
        const Vec3 below(p.position[i].x(), p.position[i].y(), 0.05);
        for (std::size_t t = 0; t < tri.n_triangles(); ++t)
          {
            const auto &v  = tri.triangles[t];
            const auto  cp = contact::closest_point_on_triangle(below, tri.position[v[0]], tri.position[v[1]], tri.position[v[2]]);
            if ((cp.point - below).norm() < 1e-12 && std::abs(tri.normal(t).z()) > 0.99)
              {
                for (int a = 0; a < 3; ++a)
                  surf.forces()[3 * v[a] + 2] -= cp.weights[a] * m * 9.81;
                break;
              }
          }
      }
    s.clear_load();
    s.apply_surface_forces();
    auto u = s.make_vector();
    s.solve_static(u);
    s.set_state(u, s.make_vector());
    reference = tip_deflection(s);
  }
  ASSERT_LT(reference, 0.0);
  floe::test::structure_report("static tip deflection (m), weight by hand", reference, reference);

  for (unsigned k : {1u, 10u})
    {
      Structure s(beam(0.3, 40, 250)); // heavy damping: settles in a few periods
      s.setup();
      contact::SurfaceCoupling c(s.surface("sides"), 0.1 * r);
      particles::ParticleStorage q = p;
      double sum = 0.0, load = 0.0;
      int    n   = 0;
      co_simulate(s, c, q, law, g, 1e-5, k, 0.3, [&](double t) {
        if (t > 0.25)
          {
            sum += tip_deflection(s);
            load += c.force().z();
            ++n;
          }
      });
      const double coupled = sum / n;
      floe::test::structure_report("coupled tip deflection, k = " + std::to_string(k), coupled, reference);
      EXPECT_NEAR(coupled / reference, 1.0, 0.02) << "k = " << k;
      EXPECT_NEAR(load / n / -weight, 1.0, 0.01) << "the surface carries the spheres' weight";
    }
}

TEST(Coupling, ImpactSameForSingleAndMultiRate)
{
  const double r = 0.02, rho = 7850.0, m = rho * 4.0 / 3.0 * pi * r * r * r;
  // Light contact damping, so that the peak force comes from the spring in
  // mid-impact, when the beam under the sphere has begun to move.
  const auto   law = wall_law(0.3, 0.1);
  struct Peak
  {
    double force = 0.0, deflection = 0.0;
  };
  const auto impact = [&](unsigned k) {
    Structure s(beam(0.02, 40, 250));
    s.setup();
    contact::SurfaceCoupling c(s.surface("sides"), 0.1 * r);
    particles::ParticleStorage p;
    p.add(Vec3(0.9, 0.05, 0.05 + r + 1e-4), r, m);
    p.velocity[0] = Vec3(0, 0, -1.0);
    p.update_inverse_masses();
    Peak pk;
    // dt = 2 us: omega dt = 0.02 for the sphere on the penalty spring, so
    // the 0.3 ms impact spans 15 structure steps even at k = 10
    co_simulate(s, c, p, law, Vec3::Zero(), 2e-6, k, 0.03, [&](double) {
      pk.force      = std::max(pk.force, -c.force().z());
      pk.deflection = std::max(pk.deflection, -tip_deflection(s));
    });
    return pk;
  };
  const Peak one = impact(1), ten = impact(10);
  floe::test::structure_report("impact: peak force k = 10 vs k = 1 (N)", ten.force, one.force);
  floe::test::structure_report("impact: peak tip deflection k = 10 vs k = 1 (m)", ten.deflection, one.deflection);
  ASSERT_GT(one.force, 0.0);
  ASSERT_GT(one.deflection, 0.0);
  EXPECT_NEAR(ten.force / one.force, 1.0, 0.02);
  EXPECT_NEAR(ten.deflection / one.deflection, 1.0, 0.02);
}

// The force on a frictionless sphere resting on the cone mesh at random
// points: normal to the face it touches within 0.5 degrees (the issue's
// bound; any second contact or a wrong feature would tilt it), and within
// the mesh's own faceting of the smooth 60-degree cone (reported).
TEST(Coupling, ForceNormalToTheMeshedCone)
{
  auto prm = structure::read_structure_case(std::string(FLOE_SOURCE_DIR) + "/cases/jz20-2-structure/case.prm",
                                            {{"Structure/Model", "rigid"}});
  prm.mesh_directory = (std::filesystem::temp_directory_path() /
                        ("floe-structure-test-" + std::to_string(::getpid())))
                         .string();
  Structure s(prm);
  s.setup();
  contact::SurfaceCoupling c(s.surface("cone"), 0.01);
  const auto &tri = c.triangles();
  const auto  law = wall_law(0.0);
  const double rp = 0.06;
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t tested = 0;
  double worst_face = 0.0, worst_smooth = 0.0;
  for (int trial = 0; trial < 400 && tested < 100; ++trial)
    {
      // a random point of a random cone triangle, and the sphere above it
      const std::size_t t = std::size_t(u(gen) * double(tri.n_triangles())) % tri.n_triangles();
      const auto &v = tri.triangles[t];
      double a = u(gen), b = u(gen);
      if (a + b > 1.0)
        a = 1.0 - a, b = 1.0 - b;
      const Vec3 point  = tri.position[v[0]] + a * (tri.position[v[1]] - tri.position[v[0]]) +
                         b * (tri.position[v[2]] - tri.position[v[0]]);
      const Vec3 n_face = tri.normal(t);
      Vec3 radial(point.x(), point.y(), 0.0);
      radial.normalize();
      const Vec3 n_cone = std::sin(pi / 3) * radial + std::cos(pi / 3) * Vec3::UnitZ();
      if (n_face.dot(n_cone) < 0.9)
        continue; // a triangle of the rim, not of the conical face
      particles::ParticleStorage p;
      p.add(point + 0.99 * rp * n_face, rp, 900.0 * 4.0 / 3.0 * pi * rp * rp * rp);
      p.update_inverse_masses();
      p.clear_forces();
      c.particle_substep(p, law, 0.0, 1e-6, nullptr);
      ASSERT_GT(p.force[0].norm(), 0.0);
      // the sphere touches t's face only if its centre projects inside t
      // (else the nearest feature is an edge or a neighbour's face)
      const auto cp = contact::closest_point_on_triangle(p.position[0], tri.position[v[0]],
                                                         tri.position[v[1]], tri.position[v[2]]);
      if (cp.feature != contact::Feature::face || c.contact().n_contacts() != 1)
        continue;
      const Vec3 f = p.force[0].normalized();
      worst_face   = std::max(worst_face, std::acos(std::min(1.0, f.dot(n_face))) * 180 / pi);
      worst_smooth = std::max(worst_smooth, std::acos(std::min(1.0, f.dot(n_cone))) * 180 / pi);
      ++tested;
    }
  floe::test::structure_report("cone: worst angle to the face normal (deg)", worst_face, 0.5);
  floe::test::structure_report("cone: worst angle to the smooth cone's normal (deg)", worst_smooth, 0.5);
  EXPECT_GE(tested, 50u);
  EXPECT_LT(worst_face, 0.5);
}

// Bad input: ice placed inside the structure is refused before the run with
// one message naming the case file and Specimen/Position (the stiff penalty
// would otherwise shoot it out).
TEST(Coupling, IceStartingInsideTheStructureIsRefused)
{
  const std::string file = std::string(FLOE_SOURCE_DIR) + "/cases/block-on-cantilever/case.prm";
  const auto dir = (std::filesystem::temp_directory_path() /
                    ("floe-coupling-refusal-" + std::to_string(::getpid())))
                     .string();
  // The block's lowest spheres 2 mm into the beam's top face (z = 0.05).
  auto c = floe::simulation::read_case(file, {{"Specimen/Position", "1.86, 0.02, 0.058"},
                                              {"Output/Directory", dir}});
  c.structure.mesh_directory = dir;
  std::ostringstream info;
  floe::simulation::Simulation sim(c, info);
  try
    {
      sim.setup();
      ADD_FAILURE() << "no InputError";
    }
  catch (const floe::simulation::InputError &e)
    {
      EXPECT_EQ(e.entry(), "Specimen/Position");
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("overlapping the structure's 'sides' surface"), std::string::npos)
        << e.what();
    }
  std::filesystem::remove_all(dir);
}

// The static compliance an elastic field run writes for its monitors
// (Simulation::write_structure_compliance, read by the field report's
// dynamic amplification): cases/block-on-cantilever with the drift along
// -z. A load along -z spread over the beam's four long faces by area is a
// uniform line load F/L, so the tip deflects F L^3/(8 E I) (Euler-Bernoulli;
// shear adds 0.07% at L/H = 40): 4.571e-6 m/N for the 2 x 0.1 x 0.05 m
// steel beam, within 2% (the 3D clamp and the mesh; the beam's modes are
// checked to 3% in structure_cantilever_test.cc). The vertical load (+z)
// deflects the tip the other way along the drift by as much.
TEST(Coupling, ElasticRunWritesTheMonitorsStaticCompliance)
{
  const floe::test::TempDir dir("compliance");
  const auto c = floe::test::quiet_case(FLOE_SOURCE_DIR "/cases/block-on-cantilever/case.prm",
                                      {{"Scene/Effects", "bonds, contact, gravity, structure, walls"},
                                       {"Loading/Pusher velocity", "0, 0, -0.1"},
                                       {"Time/End time", "1e-4"}},
                                      dir);
  std::ostringstream info;
  floe::simulation::Simulation sim(c, info);
  sim.setup();
  sim.run();
  const floe::analysis::SeriesFile s(dir.path() + "/series.h5");
  const double E = 210e9, L = 2.0, B = 0.1, H = 0.05, I = B * H * H * H / 12.0;
  const double expected = L * L * L / (8.0 * E * I);
  const double horizontal = s.result("tip_centre_compliance_horizontal", 0.0);
  const double vertical = s.result("tip_centre_compliance_vertical", 0.0);
  floe::test::structure_report("cantilever tip compliance along the drift (m/N)", horizontal, expected);
  EXPECT_NEAR(horizontal / expected, 1.0, 0.02);
  EXPECT_NEAR(vertical / expected, -1.0, 0.02);
}

// The load's interval mean keeps every impulse (Field reference/Load
// record = interval mean): cases/block-on-cantilever, the bonded ice block
// dropped 5 mm onto the beam, recorded every 10 ms, far coarser than its
// impacts. Gravity and the beam's surface are the only external forces on
// the block (its bonds and contacts are pairs), so by Newton's second and
// third laws the impulse of the ice on the beam over the run is
// J_z = -(P_z(T) - P_z(0) - M g_z T), from the block's momentum at the end
// (at rest at the start). The time integral of the recorded interval means,
// sum of F_mean (t_k - t_{k-1}), must give it to round-off (1e-9 of M g T):
// the record is the impulse divided by the interval, whatever the sampling
// phase. The sampled force's integral is reported beside it: with a
// 10 ms interval it catches the impacts only by chance.
TEST(Coupling, IntervalMeanIceLoadCarriesTheBlocksMomentum)
{
  const floe::test::TempDir dir("interval-mean");
  const auto c = floe::test::quiet_case(FLOE_SOURCE_DIR "/cases/block-on-cantilever/case.prm",
                                      {{"Time/End time", "0.08"},
                                       {"Output/Series interval", "0.01"}},
                                      dir);
  std::ostringstream info;
  floe::simulation::Simulation sim(c, info);
  sim.setup();
  sim.run();

  const auto &p = sim.particles();
  double M = 0.0, P_z = 0.0;
  for (std::size_t i = 0; i < sim.n_ice(); ++i)
    {
      M += p.mass(i);
      P_z += p.mass(i) * p.velocity[i].z();
    }
  const double T = sim.time(), g_z = -9.81;
  const double expected = -(P_z - M * g_z * T);

  const floe::analysis::SeriesFile s(dir.path() + "/series.h5");
  const auto &t = s.column("time");
  const auto &mean = s.column("sides_Fz_mean"), &sampled = s.column("sides_Fz");
  double J_mean = 0.0, J_sampled = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k)
    {
      J_mean += mean[k] * (t[k] - t[k - 1]);
      J_sampled += sampled[k] * (t[k] - t[k - 1]);
    }
  floe::test::structure_report("impulse on the beam from the interval means (N s)", J_mean, expected);
  floe::test::structure_report("impulse on the beam from the 10 ms samples (N s)", J_sampled, expected);
  ASSERT_LT(expected, -0.5 * M * 9.81 * T) << "the block did not land on the beam";
  EXPECT_NEAR(J_mean, expected, 1e-9 * M * 9.81 * T);
}
