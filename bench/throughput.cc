// Particle-engine throughput: particle-steps per second of floe's step loop
// on an HCP lattice of ~30,000 spheres (D = 20 mm, the lab-case material),
// (a) granular: contacts only, and (b) fully bonded: parallel bonds with
// normal, shear, twist and bending springs plus the contact pass.
//
// (a) The lattice is built at a spacing (1 - c) D, c = --compression
//     (default 1%), so every neighbour pair overlaps by c D and all 12
//     contacts per interior sphere are active at the start; every sphere
//     also gets a random velocity in [-v, v]^3 (--velocity, default 1 cm/s)
//     so that the tangential springs load. The block is free: it relaxes
//     from its faces inwards, so the touching-pair count is reported at
//     the start and the end of the run.
// (b) The lattice is at spacing D, every touching pair is bonded
//     (bond_touching_pairs, lab-case bond parameters) and the spheres get
//     the same random velocities; the contact pass still runs (its
//     candidates are all bonded and are skipped).
//
// The step loop is the one of simulation/simulation.cc without walls:
// rebuild check, clear_forces, bonds.compute (b), contacts.compute,
// advance_symplectic_euler. Each phase is timed separately.
//
// --write-lammps DIR writes the same lattices (positions and velocities) as
// LAMMPS/LIGGGHTS data files plus a LAMMPS include file with the matching
// parameters (bench/run_peers.sh uses them).
#include "particles/bond_list.h"
#include "particles/critical_time_step.h"
#include "particles/des_contact_law.h"
#include "particles/hcp_lattice.h"
#include "particles/integrator.h"
#include "particles/neighbor_list.h"
#include "particles/pair_contacts.h"
#include "particles/particle_storage.h"

#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace floe::particles;

namespace
{
  constexpr double pi = 3.14159265358979323846;

  struct Options
  {
    std::size_t      steps       = 1000;
    double           dt          = 1e-6;
    std::vector<int> threads     = {1, 2};
    std::string      which       = "all"; // granular | bonded | all
    bool             json        = false;
    double           compression = 0.01;
    double           velocity    = 0.01;
    double           skin        = 0.1; // fraction of D
    double           bond_damping = 0.0; // zeta of the bond dashpots (both)
    int              nx = 31, ny = 36, nz = 27; // lattice sites per axis
    unsigned         seed = 12345;
    std::string      lammps_dir;
  };

  // Lab-case material (cases/lab-uniaxial/case.prm).
  constexpr double diameter = 0.02;
  constexpr double density  = 900.0;

  DesContactParameters contact_parameters()
  {
    DesContactParameters c; // defaults are the case values (Table 1)
    c.youngs_modulus         = 1.2e9;
    c.poissons_ratio         = 0.3;
    c.normal_stiffness_coeff = 0.01;
    c.tangential_to_normal   = 0.29;
    c.normal_damping         = 0.7;
    c.tangential_damping     = 0.4;
    c.friction               = 0.3;
    return c;
  }

  BondParameters bond_parameters(double zeta)
  {
    BondParameters b;
    b.normal_damping_ratio = b.tangential_damping_ratio = zeta;
    b.bond_modulus       = 755e6;
    b.stiffness_ratio    = 0.3;
    b.normal_strength    = 0.94e6;
    b.shear_strength     = 0.94e6;
    b.radius_coefficient = 1.0;
    return b;
  }

  [[noreturn]] void usage(const std::string &msg)
  {
    std::cerr << "floe_bench_throughput: " << msg << "\n"
              << "usage: floe_bench_throughput [--steps N] [--dt S] [--threads 1,2]\n"
              << "         [--case granular|bonded|all] [--json] [--compression C]\n"
              << "         [--velocity V] [--skin FRACTION_OF_D] [--lattice NX,NY,NZ]\n"
              << "         [--seed S] [--write-lammps DIR] [--bond-damping ZETA]\n";
    std::exit(2);
  }

  std::vector<double> parse_list(const std::string &s)
  {
    std::vector<double> v;
    std::stringstream   in(s);
    std::string         item;
    while (std::getline(in, item, ','))
      v.push_back(std::stod(item));
    return v;
  }

  Options parse(int argc, char **argv)
  {
    Options o;
    for (int k = 1; k < argc; ++k)
      {
        const std::string a = argv[k];
        auto next = [&]() -> std::string {
          if (k + 1 >= argc)
            usage(a + " needs a value");
          return argv[++k];
        };
        try
          {
            if (a == "--steps")
              o.steps = std::stoul(next());
            else if (a == "--dt")
              o.dt = std::stod(next());
            else if (a == "--threads")
              {
                o.threads.clear();
                for (double t : parse_list(next()))
                  o.threads.push_back(int(t));
              }
            else if (a == "--case")
              o.which = next();
            else if (a == "--json")
              o.json = true;
            else if (a == "--compression")
              o.compression = std::stod(next());
            else if (a == "--velocity")
              o.velocity = std::stod(next());
            else if (a == "--bond-damping")
              o.bond_damping = std::stod(next());
            else if (a == "--skin")
              o.skin = std::stod(next());
            else if (a == "--lattice")
              {
                const auto v = parse_list(next());
                if (v.size() != 3)
                  usage("--lattice needs NX,NY,NZ");
                o.nx = int(v[0]), o.ny = int(v[1]), o.nz = int(v[2]);
              }
            else if (a == "--seed")
              o.seed = unsigned(std::stoul(next()));
            else if (a == "--write-lammps")
              o.lammps_dir = next();
            else if (a == "--help" || a == "-h")
              usage("throughput benchmark of the particle step loop");
            else
              usage("unknown argument " + a);
          }
        catch (const std::logic_error &)
          {
            usage("bad value for " + a);
          }
      }
    if (o.which != "granular" && o.which != "bonded" && o.which != "all")
      usage("--case must be granular, bonded or all");
    if (!(o.dt > 0) || o.steps == 0 || o.threads.empty())
      usage("--dt and --steps must be positive, --threads non-empty");
    if (!(o.compression >= 0 && o.compression < 0.2))
      usage("--compression must be in [0, 0.2)");
    return o;
  }

  /// HCP lattice at the given centre spacing with spheres of diameter D and
  /// random velocities (reproducible from the seed).
  void make_lattice(ParticleStorage &p, const Options &o, double spacing)
  {
    HcpBox box;
    box.diameter = spacing;
    box.lower    = Vec3::Zero();
    box.upper    = Vec3((o.nx - 1) * spacing, (o.ny - 1) * spacing * std::sqrt(3.0) / 2.0,
                     (o.nz - 1) * spacing * std::sqrt(2.0 / 3.0));
    // hcp_positions stacks along z with rows along x; the box above is in
    // those axes (stacking axis 2: a = x, b = y).
    const double r = 0.5 * diameter;
    const double m = density * 4.0 / 3.0 * pi * r * r * r;
    for (const Vec3 &x : hcp_positions(box))
      p.add(x, r, m);
    std::mt19937_64                        gen(o.seed);
    std::uniform_real_distribution<double> u(-o.velocity, o.velocity);
    for (std::size_t i = 0; i < p.n_particles(); ++i)
      p.velocity[i] = Vec3(u(gen), u(gen), u(gen));
  }

  struct Phases
  {
    double neighbour = 0, clear = 0, bonds = 0, contacts = 0, integrate = 0;
    double total() const { return neighbour + clear + bonds + contacts + integrate; }
  };

  struct Result
  {
    std::string name;
    int         threads;
    std::size_t particles, bonds, candidates, touching_start, touching_end,
      rebuilds, bonds_broken;
    double critical_dt, wall, cpu, setup, kinetic_end;
    Phases phase;
    double rate() const { return double(particles) * steps / wall; }
    std::size_t steps;
  };

  /// CPU time (user + system) of the whole process: with wall time it shows
  /// whether the threads were kept off the cores by other work.
  double process_cpu_seconds()
  {
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }

  using clock_type = std::chrono::steady_clock;
  inline double seconds_since(clock_type::time_point t0)
  {
    return std::chrono::duration<double>(clock_type::now() - t0).count();
  }

  Result run_case(const Options &o, bool bonded, int threads)
  {
    omp_set_num_threads(threads);
    const auto t_setup = clock_type::now();
    ParticleStorage p;
    make_lattice(p, o, bonded ? diameter : (1.0 - o.compression) * diameter);
    BondList bonds;
    if (bonded)
      bond_touching_pairs(p, bonds, bond_parameters(o.bond_damping), 0);
    bonds.finalize(p.n_particles());

    const DesContactLaw law(contact_parameters());
    TimeStepInputs      in;
    in.particle_law = &law;
    const TimeStepEstimate est = critical_time_step(p, bonds, in);
    if (o.dt > est.critical)
      {
        std::ostringstream m;
        m << "--dt " << o.dt << " s is above the critical step " << est.critical
          << " s of the " << (bonded ? "bonded" : "granular") << " lattice";
        throw std::runtime_error(m.str());
      }

    NeighborList list(o.skin * diameter);
    PairContacts contacts;
    list.build(p);
    contacts.rebuild(list, bonds, p.n_particles());

    Result res;
    res.name        = bonded ? "bonded" : "granular";
    res.threads     = threads;
    res.particles   = p.n_particles();
    res.bonds       = bonds.n_bonds();
    res.candidates  = contacts.n_candidates();
    res.critical_dt = est.critical;
    res.steps       = o.steps;
    res.setup       = seconds_since(t_setup);

    const Vec3   gravity = Vec3::Zero();
    double       max_step = 0.0, t = 0.0;
    const std::size_t builds0 = list.n_builds();
    Phases       ph;
    const double cpu0  = process_cpu_seconds();
    const auto   t_run = clock_type::now();
    for (std::size_t s = 0; s < o.steps; ++s)
      {
        auto t0 = clock_type::now();
        if (list.needs_rebuild(p, max_step))
          {
            list.build(p);
            contacts.rebuild(list, bonds, p.n_particles());
          }
        auto t1 = clock_type::now();
        p.clear_forces();
        auto t2 = clock_type::now();
        if (bonded)
          bonds.compute(p, o.dt, t, nullptr);
        auto t3 = clock_type::now();
        contacts.compute(p, bonds, law, o.dt, nullptr);
        if (s == 0)
          res.touching_start = contacts.n_touching();
        auto t4 = clock_type::now();
        max_step = advance_symplectic_euler(p, gravity, o.dt);
        auto t5 = clock_type::now();
        t += o.dt;
        using d = std::chrono::duration<double>;
        ph.neighbour += d(t1 - t0).count();
        ph.clear += d(t2 - t1).count();
        ph.bonds += d(t3 - t2).count();
        ph.contacts += d(t4 - t3).count();
        ph.integrate += d(t5 - t4).count();
      }
    res.wall         = seconds_since(t_run);
    res.cpu          = process_cpu_seconds() - cpu0;
    res.phase        = ph;
    res.touching_end = contacts.n_touching();
    res.rebuilds     = list.n_builds() - builds0;
    res.bonds_broken = bonds.n_bonds() - bonds.n_intact();
    res.kinetic_end  = p.kinetic_energy();
    return res;
  }

  void write_lammps(const Options &o)
  {
    const std::string dir = o.lammps_dir;
    const DesContactLaw law(contact_parameters());
    const double r     = 0.5 * diameter;
    const double m     = density * 4.0 / 3.0 * pi * r * r * r;
    const double m_eff = 0.5 * m;
    const double kn    = law.normal_stiffness(r);
    const double kt    = law.tangential_stiffness(r);
    const auto  &cp    = law.parameters();
    // floe: c = C 2 sqrt(m_eff k); LAMMPS/LIGGGHTS: c = m_eff gamma.
    const double gamma_n = cp.normal_damping * 2.0 * std::sqrt(kn / m_eff);
    const double gamma_t = cp.tangential_damping * 2.0 * std::sqrt(kt / m_eff);

    auto box_line = [](std::ofstream &f, const ParticleStorage &p) {
      Vec3 lo = p.position[0], hi = p.position[0];
      for (const Vec3 &x : p.position)
        lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
      const double margin = 10.0 * diameter; // free block relaxes outwards
      const char  *ax[3]  = {"x", "y", "z"};
      for (int d = 0; d < 3; ++d)
        f << std::setprecision(17) << lo[d] - margin << ' ' << hi[d] + margin << ' '
          << ax[d] << "lo " << ax[d] << "hi\n";
    };

    // (a) granular: atom_style sphere (LAMMPS) / granular (LIGGGHTS):
    // id type diameter density x y z ; Velocities: id vx vy vz wx wy wz.
    {
      ParticleStorage p;
      make_lattice(p, o, (1.0 - o.compression) * diameter);
      std::ofstream f(dir + "/granular.data");
      f << "floe bench: compressed HCP lattice, spacing " << (1.0 - o.compression)
        << " D, D = " << diameter << " m\n\n"
        << p.n_particles() << " atoms\n1 atom types\n\n";
      box_line(f, p);
      f << "\nAtoms\n\n" << std::setprecision(17);
      for (std::size_t i = 0; i < p.n_particles(); ++i)
        f << i + 1 << " 1 " << diameter << ' ' << density << ' ' << p.position[i][0] << ' '
          << p.position[i][1] << ' ' << p.position[i][2] << '\n';
      f << "\nVelocities\n\n";
      for (std::size_t i = 0; i < p.n_particles(); ++i)
        f << i + 1 << ' ' << p.velocity[i][0] << ' ' << p.velocity[i][1] << ' '
          << p.velocity[i][2] << " 0 0 0\n";
      if (!f)
        throw std::runtime_error("cannot write " + dir + "/granular.data");
    }
    // (b) bonded: atom_style bond: id mol type x y z ; Bonds: id type i j.
    double bond_kn = 0.0;
    {
      ParticleStorage p;
      make_lattice(p, o, diameter);
      BondList bonds;
      bond_touching_pairs(p, bonds, bond_parameters(o.bond_damping), 0);
      bond_kn = bonds.n_bonds() ? bonds.kn(0) : 0.0;
      std::ofstream f(dir + "/bonded.data");
      f << "floe bench: bonded HCP lattice, spacing D = " << diameter << " m\n\n"
        << p.n_particles() << " atoms\n" << bonds.n_bonds() << " bonds\n"
        << "1 atom types\n1 bond types\n\n";
      box_line(f, p);
      f << "\nMasses\n\n1 " << std::setprecision(17) << m << "\n\nAtoms\n\n";
      for (std::size_t i = 0; i < p.n_particles(); ++i)
        f << i + 1 << " 1 1 " << p.position[i][0] << ' ' << p.position[i][1] << ' '
          << p.position[i][2] << '\n';
      f << "\nVelocities\n\n";
      for (std::size_t i = 0; i < p.n_particles(); ++i)
        f << i + 1 << ' ' << p.velocity[i][0] << ' ' << p.velocity[i][1] << ' '
          << p.velocity[i][2] << '\n';
      f << "\nBonds\n\n";
      for (std::size_t b = 0; b < bonds.n_bonds(); ++b)
        f << b + 1 << " 1 " << bonds.first(b) + 1 << ' ' << bonds.second(b) + 1 << '\n';
      if (!f)
        throw std::runtime_error("cannot write " + dir + "/bonded.data");
    }
    std::ofstream f(dir + "/params.lmp");
    f << std::setprecision(10)
      << "# written by floe_bench_throughput --write-lammps (SI units)\n"
      << "variable kn      equal " << kn << "      # N/m, DES k_n = N_k E r/(3(1-2nu))\n"
      << "variable kt      equal " << kt << "      # N/m, (S_k/N_k) k_n\n"
      << "variable gamma_n equal " << gamma_n << " # 1/s, c_n = m_eff gamma_n = C_n 2 sqrt(m_eff k_n)\n"
      << "variable gamma_t equal " << gamma_t << " # 1/s\n"
      << "variable mu      equal " << cp.friction << '\n'
      << "variable diam    equal " << diameter << '\n'
      << "variable skin    equal " << o.skin * diameter << '\n'
      << "variable bond_K  equal " << 0.5 * bond_kn << " # harmonic E = K (r-r0)^2: K = p_n/2\n"
      << "variable bond_r0 equal " << diameter << '\n'
      << "variable dt      equal " << o.dt << '\n'
      << "variable steps   equal " << o.steps << '\n';
    if (!f)
      throw std::runtime_error("cannot write " + dir + "/params.lmp");
  }

  std::string json_result(const Result &r)
  {
    std::ostringstream s;
    s << std::setprecision(6);
    s << "{\"case\": \"" << r.name << "\", \"threads\": " << r.threads
      << ", \"particles\": " << r.particles << ", \"bonds\": " << r.bonds
      << ", \"steps\": " << r.steps << ", \"candidate_pairs\": " << r.candidates
      << ", \"touching_first_step\": " << r.touching_start
      << ", \"touching_last_step\": " << r.touching_end
      << ", \"neighbour_rebuilds\": " << r.rebuilds << ", \"bonds_broken\": " << r.bonds_broken
      << ", \"kinetic_energy_end_J\": " << r.kinetic_end
      << ", \"critical_dt_s\": " << r.critical_dt << ", \"setup_s\": " << r.setup
      << ", \"wall_s\": " << r.wall << ", \"cpu_s\": " << r.cpu << ", \"particle_steps_per_s\": " << r.rate()
      << ", \"ns_per_particle_step\": " << 1e9 * r.wall / (double(r.particles) * r.steps);
    if (r.bonds)
      s << ", \"ns_per_bond_step_in_bonds\": "
        << 1e9 * r.phase.bonds / (double(r.bonds) * r.steps);
    if (r.candidates)
      s << ", \"ns_per_candidate_step_in_contacts\": "
        << 1e9 * r.phase.contacts / (double(r.candidates) * r.steps);
    s << ", \"phase_s\": {\"neighbour\": " << r.phase.neighbour << ", \"clear\": "
      << r.phase.clear << ", \"bonds\": " << r.phase.bonds << ", \"contacts\": "
      << r.phase.contacts << ", \"integrate\": " << r.phase.integrate << "}}";
    return s.str();
  }
} // namespace

int main(int argc, char **argv)
{
  const Options o = parse(argc, argv);
  try
    {
      if (!o.lammps_dir.empty())
        {
          write_lammps(o);
          if (!o.json)
            std::cout << "wrote " << o.lammps_dir << "/{granular.data,bonded.data,params.lmp}\n";
          return 0;
        }
      std::vector<Result> results;
      for (int pass = 0; pass < 2; ++pass)
        {
          const bool bonded = pass == 1;
          if ((bonded && o.which == "granular") || (!bonded && o.which == "bonded"))
            continue;
          for (int t : o.threads)
            {
              results.push_back(run_case(o, bonded, t));
              const Result &r = results.back();
              if (!o.json)
                std::cout << std::setw(9) << r.name << "  threads " << r.threads << "  "
                          << r.particles << " particles, " << r.bonds << " bonds, "
                          << r.steps << " steps: " << std::setprecision(4) << r.wall
                          << " s, " << r.rate() / 1e6 << " M particle-steps/s  (touching "
                          << r.touching_start << " -> " << r.touching_end << ", rebuilds "
                          << r.rebuilds << ", cpu/wall " << r.cpu / r.wall
                          << ")\n      phases [s]: neighbour "
                          << r.phase.neighbour << "  clear " << r.phase.clear << "  bonds "
                          << r.phase.bonds << "  contacts " << r.phase.contacts
                          << "  integrate " << r.phase.integrate << std::endl;
            }
        }
      if (o.json)
        {
          std::cout << "{\"benchmark\": \"floe_bench_throughput\", \"dt_s\": " << o.dt
                    << ", \"steps\": " << o.steps << ", \"compression\": " << o.compression
                    << ", \"velocity_m_per_s\": " << o.velocity
                    << ", \"skin_m\": " << o.skin * diameter << ", \"results\": [";
          for (std::size_t k = 0; k < results.size(); ++k)
            std::cout << (k ? ",\n  " : "\n  ") << json_result(results[k]);
          std::cout << "]}\n";
        }
    }
  catch (const std::exception &e)
    {
      std::cerr << "floe_bench_throughput: " << e.what() << '\n';
      return 1;
    }
  return 0;
}
