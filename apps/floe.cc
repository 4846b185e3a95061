// The floe command: one entry point for every job (run, lab, info, ...).
#include "apps/structure_command.h"
#include "simulation/input_error.h"
#include "simulation/json.h"
#include "simulation/parameters.h"
#include "simulation/simulation.h"
#include "structure/parameters.h"

#include "apps/calibrate_command.h"
#include "apps/field_report.h"
#include "apps/study_command.h"
#include "calibration/case_calibration.h"
#include "calibration/lab_calibration.h"
#include "apps/iso_command.h"
#include "apps/replicas_command.h"

#include <deal.II/base/mpi.h>

#include <omp.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <set>

#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace floe::simulation;

namespace
{
  /// Does the case file have a subsection Scene (particles)?
  bool has_scene(const std::string &file)
  {
    std::ifstream in(file);
    std::string   line;
    while (std::getline(in, line))
      {
        const auto first = line.find_first_not_of(" \t");
        if (first != std::string::npos && line.compare(first, 16, "subsection Scene") == 0)
          return true;
      }
    return false;
  }

  const char *usage = R"(floe — bonded DEM-SPH sea ice against offshore structures

usage: floe <command> [options]

commands:
  run CASE.prm              run the case (its virtual lab test, or a free scene with
                            Scene/Test = none: water tank, floating ice) and report
  lab uniaxial CASE.prm     uniaxial compression test (paper §3.2): E_c, nu, sigma_c
  lab bending CASE.prm      three-point bending test (paper §3.3): E_b, sigma_b
  lab tension CASE.prm      direct tension test (in-plane, along or across the rows): E_t, sigma_t
  analyse CASE.prm          the ice-load analysis of a finished field run (maximum,
                            mean peak, period from peaks and spectrum, structure
                            response, measured and ISO 19906 beside); floe run
                            prints it at the end; writes ice_load_analysis.json
  study CASE.prm --diameters D1,D2,... | --vary "Section/Entry=v1,v2,..." [--seeds S1,S2,...] [--out DIR]
                            what accuracy costs in time: the field case once per
                            value (diameters recalibrated through subsection Ice),
                            one table of particles, steps, wall time, maximum load,
                            period and errors against the measurement
                            (DIR/study.md, study.csv; default DIR output/study);
                            entries that change together are joined by '&', values
                            that are lists separated by ';' (docs/validation.md);
                            --seeds runs every value once per packing seed
                            (random or grain lattices) and adds each value's
                            mean, deviation and change in standard errors
                            (DIR/study_means.csv); alone, it replicates the case
  replicas --group LABEL RUN_DIR|kN,kN,... [--group ...] [--quantity max|held|mean-peak]
           [--band LO,HI] [--out FILE.md]
                            statistics over replica runs (floe replicas --help):
                            each group's mean, deviation, interval and runs in a
                            band, Welch's t test between groups, one-way ANOVA
  info CASE.prm             effects, particle and bond counts, critical time step,
                            steps and an estimated wall time, without running
  calibrate --Ec PA --sigma-c PA --sigma-b PA --L M --D M [--mu MU] [--rho-sph RHO]
            [--method paper|floe-fit|floe] [--prm FILE]
                            particle micro-parameters (E, b_c, z, b_n, b_s, beta,
                            m_SPH) from the ice's compressive modulus and strengths:
                            paper    the paper's eqs 27-32 (size-corrected; --uncorrected
                                     for eqs 28-30; z from eq 27 unless --z Z)
                            floe-fit floe's own fitted formulas (docs/calibration.md),
                                     seconds
                            floe     iterate floe's virtual lab until E_c, sigma_c and
                                     sigma_b are within 5% (minutes; cached by inputs:
                                     --cache DIR, --no-cache; --tolerance, --beta,
                                     --max-iterations, --work DIR; --bending-section
                                     sheet: bend the sheet's own layers, L = h)
                            writes a .prm fragment a case can include (--prm FILE)
  measure --bc PA --z Z --bn PA --L M --D M [--bs PA] [--beta B] [--E PA] [--mu MU]
          [--no-bending]    floe's virtual lab (uniaxial, bending) on the calibration
                            specimens (section L) for given micro-parameters
  modes CASE.prm            natural frequencies and mode shapes of a structure case
                            (subsection Structure; docs/structure.md); info and run
                            on a structure case list its mesh, DoFs, frequencies
                            below 10 Hz and cost, or step it under its Run load
  iso crushing --h M --w M [--CR PA]
  iso cone --h M --sigma-f PA --E PA --w M [--wT M] [--alpha DEG] [--mu MU]
           [--method croasdale|ralston|both] [--v M/S]
                            ISO 19906 ice actions: global crushing on a vertical
                            structure; Croasdale and Ralston loads on a cone with
                            the breaking-length period (floe iso --help; docs/iso.md)
  --print-parameters        every parameter with its documentation and unit
  --help                    this text

options:
  --set Section/Entry=value override one parameter of the case (repeatable),
                            e.g. --set "Bonds/Normal strength=0.5e6"
  --threads N               OpenMP threads (overrides Scene/Threads)
  --restart                 floe run: continue from the case's last checkpoint
                            (subsection Checkpoint) and its output files; a
                            later Time/End time carries the run on past its end
  --json                    print the numbers as one JSON object on stdout
                            (human-readable text then goes to stderr)

Output goes to the case's Output/Directory: series.h5 (time series, bond
breaks, results), particles.pvd + particles_*.vtu (ParaView), curve.csv.
Plot it with: python3 tools/plot_lab.py <output directory>
)";

  struct Options
  {
    std::string command, sub, file;
    std::vector<std::pair<std::string, std::string>> overrides;
    bool json = false;
    bool restart = false; ///< floe run CASE --restart
    int  threads = -1;
    floe::apps::CalibrateOptions calibrate; ///< calibrate's and measure's options
    floe::apps::StudyOptions     study;     ///< study's options
  };

  Options parse(int argc, char **argv)
  {
    Options o;
    std::vector<std::string> positional;
    for (int k = 1; k < argc; ++k)
      {
        const std::string a = argv[k];
        if (a == "--json")
          o.json = true;
        else if (a == "--restart")
          o.restart = true;
        else if (a == "--set" || a == "--threads")
          {
            if (k + 1 >= argc)
              throw std::invalid_argument(a + " needs a value");
            const std::string v = argv[++k];
            if (a == "--threads")
              o.threads = std::stoi(v);
            else
              {
                const auto eq = v.find('=');
                if (eq == std::string::npos)
                  throw std::invalid_argument("--set expects Section/Entry=value, got '" + v + "'");
                o.overrides.emplace_back(v.substr(0, eq), v.substr(eq + 1));
              }
          }
        else if (a == "--seeds")
          {
            if (k + 1 >= argc)
              throw std::invalid_argument("--seeds needs a value");
            std::stringstream in(argv[++k]);
            for (std::string item; std::getline(in, item, ',');)
              {
                std::size_t used = 0;
                long        seed = 0;
                try
                  {
                    seed = std::stol(item, &used);
                  }
                catch (const std::exception &)
                  {
                    used = 0;
                  }
                if (used == 0 || item.find_first_not_of(' ', used) != std::string::npos || seed < 1)
                  throw std::invalid_argument("--seeds takes positive integers separated by ',' "
                                              "(--seeds 1,2,3), got '" + item + "'");
                if (std::find(o.study.seeds.begin(), o.study.seeds.end(), unsigned(seed)) !=
                    o.study.seeds.end())
                  throw std::invalid_argument("--seeds: seed " + item +
                                              " is given twice; each replica needs its own seed");
                o.study.seeds.push_back(unsigned(seed));
              }
          }
        else if (a == "--diameters" || a == "--vary" || a == "--out")
          {
            if (k + 1 >= argc)
              throw std::invalid_argument(a + " needs a value");
            std::string v = argv[++k];
            if (a == "--out")
              o.study.directory = v;
            else
              {
                if (a == "--vary")
                  {
                    const auto eq = v.find('=');
                    if (eq == std::string::npos)
                      throw std::invalid_argument("--vary expects Section/Entry=v1,v2,..., got '" + v + "'");
                    o.study.entry = v.substr(0, eq);
                    v = v.substr(eq + 1);
                  }
                else
                  o.study.entry = "Specimen/Particle diameter";
                // Values are separated by commas, or by ';' when a value
                // itself is a list (Specimen/Size=5.6, 6, 0.2; 5.6, 12, 0.2).
                const char sep = v.find(';') != std::string::npos ? ';' : ',';
                std::stringstream in(v);
                for (std::string item; std::getline(in, item, sep);)
                  if (item.find_first_not_of(' ') != std::string::npos)
                    o.study.values.push_back(item.substr(item.find_first_not_of(' ')));
              }
          }
        else if (floe::apps::calibrate_value_options().count(a))
          {
            if (k + 1 >= argc)
              throw std::invalid_argument(a + " needs a value");
            o.calibrate.values[a] = argv[++k];
          }
        else if (floe::apps::calibrate_flag_options().count(a))
          o.calibrate.flags.insert(a);
        else if (a.size() > 1 && a[0] == '-' && a != "--help" && a != "-h" &&
                 a != "--print-parameters")
          throw std::invalid_argument("unknown option '" + a + "' (floe --help)");
        else
          positional.push_back(a);
      }
    if (positional.empty())
      return o;
    o.command = positional[0];
    if (o.command == "lab")
      {
        if (positional.size() != 3)
          throw std::invalid_argument("usage: floe lab uniaxial|bending|tension CASE.prm");
        o.sub  = positional[1];
        o.file = positional[2];
      }
    else if (o.command == "calibrate" || o.command == "measure")
      {
        if (positional.size() != 1)
          throw std::invalid_argument("usage: floe " + o.command + " --name value ... (floe --help)");
      }
    else if (o.command == "run" || o.command == "info" || o.command == "modes" ||
             o.command == "analyse" || o.command == "study")
      {
        if (positional.size() != 2)
          throw std::invalid_argument("usage: floe " + o.command + " CASE.prm");
        o.file = positional[1];
      }
    return o;
  }

  JsonObject result_json(const LabResult &r, const Simulation &sim, double wall)
  {
    JsonObject j;
    if (r.test == LabTest::none)
      j.add("test", "none");
    else if (r.test == LabTest::uniaxial_compression)
      j.add("test", "uniaxial compression")
        .add("compressive_modulus_Pa", r.compressive_modulus)
        .add("poissons_ratio", r.poissons_ratio)
        .add("compressive_strength_Pa", r.compressive_strength);
    else if (r.test == LabTest::uniaxial_tension)
      j.add("test", "uniaxial tension")
        .add("tensile_modulus_Pa", r.tensile_modulus)
        .add("poissons_ratio", r.poissons_ratio)
        .add("tensile_strength_Pa", r.tensile_strength);
    else
      j.add("test", "three-point bending")
        .add("flexural_modulus_Pa", r.flexural_modulus)
        .add("flexural_strength_Pa", r.flexural_strength);
    j.add("peak_load_N", r.peak_load)
      .add("displacement_at_peak_m", r.displacement_at_peak)
      .add("strain_at_peak", r.strain_at_peak)
      .add("fit_r2", r.fit_r2)
      .add("particles", double(sim.report().n_particles))
      .add("bonds", double(sim.report().n_bonds))
      .add("broken_bonds", double(sim.bonds().n_bonds() - sim.bonds().n_intact()))
      .add("steps", double(sim.step_number()))
      .add("time_step_s", sim.report().time_step)
      .add("critical_time_step_s", sim.report().critical.critical)
      .add("wall_time_s", wall)
      .add("particle_steps_per_s",
           sim.report().n_particles * double(sim.step_number() - sim.step_at_restart()) / wall);
    if (const auto *water = sim.plate_added_mass())
      j.add("plate_added_mass_cells", double(water->n_system_cells()))
        .add("plate_added_mass_factors", double(water->n_factorizations()))
        .add("plate_added_mass_outside", double(water->n_outside()));
    if (sim.report().sph_time_step > 0)
      j.add("sph_ds_parts", double(sim.report().n_sph_ds))
        .add("sph_water_particles", double(sim.report().n_water))
        .add("sph_boundary_particles", double(sim.report().n_boundary))
        .add("sph_time_step_s", sim.report().sph_time_step);
    return j;
  }

  void print_result(std::ostream &o, const LabResult &r, double wall, const Simulation &sim)
  {
    o << std::setprecision(4);
    if (r.test == LabTest::none)
      o << "free scene: " << sim.time() << " s simulated\n";
    else if (r.test == LabTest::uniaxial_compression || r.test == LabTest::uniaxial_tension)
      {
        const bool pulled = r.test == LabTest::uniaxial_tension;
        o << (pulled ? "uniaxial tension result\n" : "uniaxial compression result\n")
          << (pulled ? "  tensile modulus E_t      = " : "  compressive modulus E_c  = ")
          << (pulled ? r.tensile_modulus : r.compressive_modulus) / 1e6
          << (pulled ? " MPa (as eq 11, fit r2 " : " MPa (eq 11, fit r2 ") << r.fit_r2 << ")\n"
          << "  Poisson's ratio          = " << r.poissons_ratio << "\n"
          << (pulled ? "  tensile strength         = " : "  compressive strength     = ")
          << (pulled ? r.tensile_strength : r.compressive_strength) / 1e6 << " MPa at strain "
          << r.strain_at_peak << "\n";
      }
    else
      o << "three-point bending result\n"
        << "  flexural modulus E_b     = " << r.flexural_modulus / 1e6 << " MPa (eq 19, fit r2 "
        << r.fit_r2 << ")\n"
        << "  flexural strength        = " << r.flexural_strength / 1e6 << " MPa at deflection "
        << r.displacement_at_peak * 1e3 << " mm\n";
    // After --restart the wall time covers the steps since the checkpoint only.
    const double stepped = double(sim.step_number() - sim.step_at_restart());
    o << " ";
    if (r.test != LabTest::none)
      o << " peak load " << r.peak_load / 1e3 << " kN;";
    o << " " << sim.step_number() << " steps";
    if (sim.restarted())
      o << " (" << stepped << " since the checkpoint)";
    o << " in " << wall << " s (" << sim.report().n_particles * stepped / wall / 1e6
      << " M particle-steps/s)\n";
    if (const auto *water = sim.plate_added_mass())
      {
        // What the added mass's solve did (docs/performance.md): its
        // factors are its costly part, and ice outside its grid carries no
        // added mass.
        o << "  plate added mass: " << water->n_system_cells() << " cells in the system at the end, "
          << water->n_factorizations() << " factors, " << water->n_rebuilds() << " rebuilds";
        if (water->n_outside() > 0)
          o << "; " << water->n_outside()
            << " particles outside its grid at the last step, without the added mass (the grid "
               "spans the sheet, its drift to Time/End time and 1 m plus a cell around it)";
        o << "\n";
      }
    if (sim.smallest_time_step() < sim.report().time_step)
      o << "  adaptive SPH step: down to " << sim.smallest_time_step() << " s ("
        << sim.report().time_step / sim.smallest_time_step() << " x below the start-up "
        << sim.report().time_step << " s)\n";
  }
} // namespace

int main(int argc, char **argv)
{
  try
    {
      if (argc > 1 && !std::strcmp(argv[1], "iso")) // parses its own options
        return floe::apps::iso_command(argc, argv);
      if (argc > 1 && !std::strcmp(argv[1], "replicas")) // parses its own options
        return floe::apps::replicas_command(argc, argv);
      const Options o = parse(argc, argv);
      for (int k = 1; k < argc; ++k)
        {
          if (!std::strcmp(argv[k], "--help") || !std::strcmp(argv[k], "-h"))
            {
              std::cout << usage;
              return 0;
            }
          if (!std::strcmp(argv[k], "--print-parameters"))
            {
              print_parameters(std::cout); // subsection Structure included
              return 0;
            }
        }
      if (o.command.empty() || o.command == "help")
        {
          std::cout << usage;
          return o.command.empty() ? 1 : 0;
        }
      if (o.command == "calibrate" || o.command == "measure")
        {
          floe::apps::CalibrateOptions c = o.calibrate;
          c.json    = o.json;
          c.threads = o.threads;
          return o.command == "calibrate" ? floe::apps::calibrate_command(c)
                                          : floe::apps::measure_command(c);
        }
      // A structure-only case (no subsection Scene) runs the structure's own
      // driver; a scene with particles and a structure runs the coupled loop.
      const bool structure_only = (o.command == "run" || o.command == "info") &&
                                  floe::apps::is_structure_case(o.file) && !has_scene(o.file);
      if (structure_only && o.restart)
        throw std::invalid_argument("--restart: a structure-only case (no subsection Scene) "
                                    "writes no checkpoints; run it without --restart");
      if (o.command == "modes" || structure_only)
        return floe::apps::run_structure_command({o.command, o.file, o.overrides, o.json}, argc,
                                                 argv);
      if (o.command == "study")
        {
          floe::apps::StudyOptions so = o.study;
          so.file = o.file;
          so.overrides = o.overrides;
          so.threads = o.threads;
          if (so.directory.empty())
            so.directory = "output/study";
          return floe::apps::study_command(so, argc, argv);
        }
      if (o.command != "run" && o.command != "lab" && o.command != "info" &&
          o.command != "analyse")
        throw std::invalid_argument("unknown command '" + o.command + "' (floe --help)");
      if (o.restart && o.command != "run")
        throw std::invalid_argument("--restart continues a run: floe run CASE.prm --restart");

      std::ostream &info = o.json ? std::cerr : std::cout;
      CaseParameters c = read_case(o.file, o.overrides);
      if (o.threads >= 0)
        c.threads = unsigned(o.threads);
      if (o.command == "analyse")
        {
          if (!floe::apps::is_field_run(c))
            throw InputError(o.file, "Scene/Effects",
                             "floe analyse reads a field run: Test = none with a structure");
          floe::apps::report_field_run(c, info);
          return 0;
        }
      // Subsection Ice: the particle parameters from the ice they stand for.
      floe::calibration::calibrate_case(c, info, floe::calibration::default_cache_directory());
      // The structure's Trilinos matrices need MPI (one rank).
      std::unique_ptr<dealii::Utilities::MPI::MPI_InitFinalize> mpi;
      if (c.has("structure"))
        mpi = std::make_unique<dealii::Utilities::MPI::MPI_InitFinalize>(argc, argv, 1);
      if (o.command == "lab")
        {
          const LabTest want = o.sub == "uniaxial" ? LabTest::uniaxial_compression
                               : o.sub == "bending" ? LabTest::three_point_bending
                               : o.sub == "tension" ? LabTest::uniaxial_tension
                                                    : throw std::invalid_argument(
                                                        "floe lab: the test is 'uniaxial', 'bending' or 'tension', not '" + o.sub + "'");
          if (c.test != want)
            throw InputError(o.file, "Scene/Test",
                             "this case describes a different test; run it with floe lab " +
                               std::string(c.test == LabTest::uniaxial_compression ? "uniaxial"
                                           : c.test == LabTest::uniaxial_tension   ? "tension"
                                                                                   : "bending") +
                               " or floe run");
        }

      Simulation sim(c, info);
      sim.setup();
      if (o.restart)
        sim.restore_checkpoint(); // refused before the run if it cannot be
      sim.print_report(info);
      if (o.command == "info")
        {
          const double per_step = sim.time_steps(20);
          const double estimate = per_step * sim.report().steps_bound;
          info << "  measured cost: " << per_step * 1e3 << " ms per step; estimated wall time <= "
               << estimate << " s\n";
          if (o.json)
            std::cout << JsonObject()
                           .add("effects", sim.report().effects)
                           .add("particles", double(sim.report().n_particles))
                           .add("bonds", double(sim.report().n_bonds))
                           .add("critical_time_step_s", sim.report().critical.critical)
                           .add("time_step_s", sim.report().time_step)
                           .add("steps_bound", double(sim.report().steps_bound))
                           .add("seconds_per_step", per_step)
                           .add("estimated_wall_time_s", estimate)
                           .str()
                      << std::endl;
          return 0;
        }
      const auto   t0   = std::chrono::steady_clock::now();
      const LabResult r = sim.run();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      print_result(info, r, wall, sim);
      if (floe::apps::is_field_run(c))
        floe::apps::report_field_run(c, info);
      if (o.json)
        std::cout << result_json(r, sim, wall).str() << std::endl;
      return 0;
    }
  catch (const InputError &e)
    {
      std::cerr << "floe: input error: " << e.what() << std::endl;
      return 2;
    }
  catch (const std::exception &e)
    {
      std::cerr << "floe: error: " << e.what() << std::endl;
      return 1;
    }
}
