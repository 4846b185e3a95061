#include "apps/study_command.h"

#include "analysis/replica_statistics.h"
#include "apps/field_report.h"
#include "calibration/case_calibration.h"
#include "calibration/lab_calibration.h"
#include "simulation/input_error.h"
#include "simulation/simulation.h"

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace floe::apps
{
  namespace
  {
    struct StudyRow
    {
      std::string value;
      unsigned seed = 0; ///< the packing's seed of a replica; 0 without --seeds
      double diameter = 0;
      unsigned layers = 0;
      std::size_t particles = 0, bonds = 0, steps = 0;
      double time_step = 0, wall = 0, calibration_wall = 0;
      double hold_time = 0; ///< the run's Field reference/Hold time (s)
      FieldReport report;
    };

    std::vector<std::string> split_and(const std::string &s)
    {
      std::vector<std::string> out;
      std::stringstream in(s);
      for (std::string item; std::getline(in, item, '&');)
        {
          const auto a = item.find_first_not_of(' '), b = item.find_last_not_of(' ');
          out.push_back(a == std::string::npos ? std::string() : item.substr(a, b - a + 1));
        }
      return out;
    }

    std::string label(const std::string &value)
    {
      std::string s;
      for (char ch : value)
        s += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-') ? ch : '_';
      return s;
    }

    /// The entry that seeds the sheet's packing, for replicas of a value.
    std::string seed_entry(const simulation::CaseParameters &c, const std::string &file)
    {
      if (c.lattice == "random")
        return "Specimen/Packing seed";
      if (c.lattice == "hcp grains")
        return "Specimen/Grain seed";
      throw simulation::InputError(
        file, "Specimen/Lattice",
        "floe study --seeds replicates the sheet's packing, but Lattice = " + c.lattice +
          " has no seed, so every replica would repeat the same run; use Specimen/Lattice = "
          "random or hcp grains, or leave --seeds out");
    }

    /// Each value's replicas: their maxima and held maxima as samples, and
    /// the change of the means from the value before (docs/validation.md,
    /// "The width of the random sheet with the water's inertia").
    void write_means(const std::vector<StudyRow> &rows, const std::string &entry,
                     const std::string &directory, double measured, std::ostringstream &md)
    {
      std::vector<std::string> values;
      for (const auto &r : rows)
        if (std::find(values.begin(), values.end(), r.value) == values.end())
          values.push_back(r.value);
      std::ofstream csv(directory + "/study_means.csv");
      csv << "value,runs,max_mean_N,max_sd_N,max_se_N,max_change,max_change_se,held_mean_N,"
             "held_sd_N,held_se_N,held_change,held_change_se\n"
          << std::setprecision(8);
      md << "\nMeans over the seeds (sd: the runs' standard deviation; change: of the mean, "
            "against the value above; in se: that change in its standard errors, which for n "
            "runs a value follows about Student's t with 2(n - 1) degrees of freedom, so beyond "
            "2.78 it is a change at 95% for three runs, beyond 2.31 for five):\n\n"
         << "| " << (entry.empty() ? "case" : entry) << " | runs | max, mean (kN) | sd (kN) | "
            "error | change | in se | held, mean (kN) | sd (kN) | change | in se |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|\n";
      analysis::SampleStatistics last_max, last_held;
      std::vector<std::vector<double>> all_maxima;
      for (std::size_t k = 0; k < values.size(); ++k)
        {
          std::vector<double> maxima, held;
          for (const auto &r : rows)
            if (r.value == values[k])
              {
                maxima.push_back(r.report.horizontal.maximum);
                held.push_back(r.report.horizontal.held_maximum);
              }
          const auto m = analysis::statistics_of(maxima), h = analysis::statistics_of(held);
          analysis::MeanChange dm, dh;
          if (k > 0)
            {
              dm = analysis::change_between(last_max, m);
              dh = analysis::change_between(last_held, h);
            }
          csv << '"' << values[k] << '"' << ',' << m.n << ',' << m.mean << ','
              << m.standard_deviation << ',' << m.standard_error << ',' << dm.relative << ','
              << dm.relative_standard_error << ',' << h.mean << ',' << h.standard_deviation << ','
              << h.standard_error << ',' << dh.relative << ',' << dh.relative_standard_error
              << '\n';
          auto change = [&](const analysis::MeanChange &d) {
            std::ostringstream t;
            if (k == 0)
              t << "- | -";
            else
              t << std::showpos << std::fixed << std::setprecision(1) << 100 * d.relative
                << "% | " << std::setprecision(2) << d.in_standard_errors;
            return t.str();
          };
          md << std::setprecision(4) << "| " << (values[k].empty() ? "as given" : values[k])
             << " | " << m.n << " | " << m.mean / 1e3 << " | " << m.standard_deviation / 1e3
             << " | " << relative_error(m.mean, measured) << " | " << change(dm) << " | "
             << h.mean / 1e3 << " | " << h.standard_deviation / 1e3 << " | " << change(dh)
             << " |\n";
          last_max  = m;
          last_held = h;
          all_maxima.push_back(maxima);
        }
      // The tests a registered criterion over the values needs (floe
      // replicas prints the same for runs of several studies).
      std::ostringstream tests;
      for (std::size_t k = 1; k < all_maxima.size(); ++k)
        {
          const auto a = analysis::statistics_of(all_maxima[k - 1]),
                     b = analysis::statistics_of(all_maxima[k]);
          if (a.n < 2 || b.n < 2 || !(a.standard_error + b.standard_error > 0))
            continue;
          const auto w = analysis::welch_test(a, b);
          tests << "\n- maximum, " << (values[k - 1].empty() ? "as given" : values[k - 1])
                << " -> " << values[k] << ": Welch's t = " << std::fixed << std::setprecision(2)
                << w.t << " on " << std::setprecision(1) << w.degrees_of_freedom
                << " degrees of freedom, two-sided p = " << std::setprecision(3) << w.p_two_sided;
        }
      if (all_maxima.size() >= 2)
        try
          {
            const auto a = analysis::one_way_anova(all_maxima);
            tests << "\n- maximum, one-way analysis of variance over the " << all_maxima.size()
                  << " values: F = " << std::fixed << std::setprecision(3) << a.f << " on ("
                  << a.df_between << ", " << a.df_within << ") degrees of freedom, p = " << a.p;
          }
        catch (const std::invalid_argument &)
          {
            // a value with one run and no spread yet: nothing to test
          }
      if (!tests.str().empty())
        md << "\nTests of the maxima between values:\n" << tests.str() << "\n";
    }

    /// The study's tables over the runs done so far: study.csv, study.md and,
    /// with replicas, study_means.csv. Written after every run, so a long
    /// study that is stopped keeps the rows of the runs it finished; the
    /// markdown says how many of the planned runs it holds. Returns study.md.
    std::string write_tables(const std::vector<StudyRow> &rows, std::size_t planned,
                             const StudyOptions &o, const std::string &entry,
                             const simulation::CaseParameters &last)
    {
      const double P = last.field.measured_maximum_load, T = last.field.measured_period;
      std::ofstream csv(o.directory + "/study.csv");
      csv << "value,diameter_m,layers,particles,bonds,steps,time_step_s,wall_s,calibration_s,"
             "max_load_N,held_max_N,hold_time_s,mean_peak_N,period_peaks_s,period_spectrum_s,peaks,"
             "measured_max_load_N,measured_period_s,seed\n"
          << std::setprecision(8);
      const bool         replicas = !o.seeds.empty();
      const std::string  column   = entry.empty() ? std::string("case") : entry;
      std::ostringstream md;
      md << "Study of `" << column << "` on `" << o.file << "` (`floe study`"
         << (replicas ? ", replicas over the packing's seed" : "") << "); measured: " << P / 1e3
         << " kN, " << T << " s.\n\n"
         << "| " << column << (replicas ? " | seed" : "") << " | D (mm) | layers | particles | steps | wall (s) | max load (kN) | "
            "error | held " << last.field.hold_time * 1e3 << " ms (kN) | mean peak (kN) | "
            "period, peaks (s) | period, spectrum (s) | error (peaks) |\n"
         << (replicas ? "|---" : "") << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const auto &r : rows)
        {
          const auto &h = r.report.horizontal;
          csv << '"' << r.value << '"' << ',' << r.diameter << ',' << r.layers << ',' << r.particles << ','
              << r.bonds << ',' << r.steps << ',' << r.time_step << ',' << r.wall << ','
              << r.calibration_wall << ',' << h.maximum << ',' << h.held_maximum << ','
              << r.hold_time << ',' << h.mean_peak << ','
              << h.period_from_peaks << ',' << h.period_from_spectrum << ',' << h.peaks.size()
              << ',' << P << ',' << T << ',' << r.seed << '\n';
          md << std::setprecision(4) << "| " << (r.value.empty() ? "as given" : r.value);
          if (replicas)
            md << " | " << r.seed;
          md << " | " << r.diameter * 1e3 << " | "
             << r.layers << " | " << r.particles << " | " << r.steps << " | " << std::fixed
             << std::setprecision(0) << r.wall << std::defaultfloat << std::setprecision(4) << " | "
             << h.maximum / 1e3 << " | " << relative_error(h.maximum, P) << " | "
             << h.held_maximum / 1e3 << " | " << h.mean_peak / 1e3 << " | ";
          // As the run's summary: no period from fewer than three peaks.
          if (h.periodic())
            md << h.period_from_peaks << " | " << h.period_from_spectrum << " | "
               << relative_error(h.period_from_peaks, T) << " |\n";
          else
            md << "not periodic (" << h.peaks.size() << " peaks) | - | - |\n";
        }
      if (replicas)
        write_means(rows, entry, o.directory, P, md);
      if (rows.size() < planned)
        md << "\nThis table holds " << rows.size() << " of the study's " << planned
           << " planned runs: the study is still running, or it stopped before the others.\n";
      std::ofstream(o.directory + "/study.md") << md.str();
      return md.str();
    }
  } // namespace

  int study_command(const StudyOptions &o, int argc, char **argv)
  {
    using namespace floe::simulation;
    // With seeds and no values the case itself is replicated: one value,
    // no entry changed.
    const std::vector<std::string> values =
      o.values.empty() && !o.seeds.empty() ? std::vector<std::string>{""} : o.values;
    if (values.empty())
      throw std::invalid_argument("floe study: give the values to run (--diameters D1,D2,... or "
                                  "--vary \"Section/Entry=v1,v2,...\", or --seeds S1,S2,...)");
    const std::string entry = o.values.empty() ? std::string() : o.entry;
    dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1); // the structure's matrices
    std::filesystem::create_directories(o.directory);
    std::vector<StudyRow> rows;
    CaseParameters last;
    // Every value is read, and its seed entry found, before the first run,
    // so a bad value stops the study before it has run (or overwritten)
    // anything.
    struct PlannedValue
    {
      std::string value, name, seeded;
      std::vector<std::pair<std::string, std::string>> overrides;
    };
    std::vector<PlannedValue> plan;
    for (const std::string &value : values)
      {
        PlannedValue p;
        p.value     = value;
        p.overrides = o.overrides;
        // Several entries change together when the entry and each value are
        // lists joined by '&' (the sheet's Size with its centred Position).
        const auto entries = split_and(entry), parts = split_and(value);
        if (entries.size() != parts.size())
          throw std::invalid_argument("floe study: '" + value + "' has " +
                                      std::to_string(parts.size()) + " part(s) for the " +
                                      std::to_string(entries.size()) + " entries '" + entry +
                                      "' (join both with '&')");
        for (std::size_t k = 0; k < entries.size(); ++k)
          p.overrides.emplace_back(entries[k], parts[k]);
        p.name = value.empty() ? std::string("case") : label(value);
        const CaseParameters probe = read_case(o.file, p.overrides);
        if (!is_field_run(probe))
          throw InputError(o.file, "Scene/Effects",
                           "floe study runs a field case: Test = none with a structure");
        if (!o.seeds.empty())
          p.seeded = seed_entry(probe, o.file);
        plan.push_back(p);
      }
    const std::vector<unsigned> seeds = o.seeds.empty() ? std::vector<unsigned>{0} : o.seeds;
    const std::size_t planned = plan.size() * seeds.size();
    std::string md; // study.md as the last run left it
    for (const PlannedValue &p : plan)
      {
        const std::string &value = p.value, &seeded = p.seeded;
        for (const unsigned seed : seeds)
          {
            auto overrides = p.overrides;
            std::string directory = o.directory + "/" + p.name;
            if (!seeded.empty())
              {
                overrides.emplace_back(seeded, std::to_string(seed));
                directory += "-seed" + std::to_string(seed);
              }
            overrides.emplace_back("Output/Directory", directory);
            CaseParameters c = read_case(o.file, overrides);
            if (o.threads >= 0)
              c.threads = unsigned(o.threads);
            std::cout << "floe study: " << (entry.empty() ? "the case" : entry)
                      << (value.empty() ? "" : " = " + value)
                      << (seeded.empty() ? "" : ", " + seeded + " = " + std::to_string(seed))
                      << " -> " << c.output_directory << std::endl;
            StudyRow row;
            row.value = value;
            row.seed  = seed;
            const auto t0 = std::chrono::steady_clock::now();
            calibration::calibrate_case(c, std::cout, calibration::default_cache_directory());
            row.calibration_wall =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            Simulation sim(c, std::cout);
            sim.setup();
            sim.print_report(std::cout);
            const auto t1 = std::chrono::steady_clock::now();
            sim.run();
            row.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
            row.diameter = c.diameter;
            row.layers = c.sheet_layers;
            row.particles = sim.report().n_particles;
            row.bonds = sim.report().n_bonds;
            row.steps = sim.step_number();
            row.time_step = sim.report().time_step;
            row.report = report_field_run(c, std::cout);
            row.hold_time = c.field.hold_time;
            rows.push_back(row);
            last = c;
            md = write_tables(rows, planned, o, entry, last);
          }
      }

    const bool replicas = !o.seeds.empty();
    std::cout << "\n" << md << "\nwritten: " << o.directory << "/study.csv, "
              << (replicas ? o.directory + "/study_means.csv, " : std::string())
              << o.directory << "/study.md (plot: python3 tools/plot_study.py " << o.directory
              << ")\n";
    return 0;
  }
} // namespace floe::apps
