#include "apps/study_command.h"

#include "apps/field_report.h"
#include "calibration/case_calibration.h"
#include "calibration/lab_calibration.h"
#include "simulation/input_error.h"
#include "simulation/simulation.h"

#include <deal.II/base/mpi.h>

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
  } // namespace

  int study_command(const StudyOptions &o, int argc, char **argv)
  {
    using namespace floe::simulation;
    if (o.values.empty())
      throw std::invalid_argument("floe study: give the values to run (--diameters D1,D2,... or "
                                  "--vary \"Section/Entry=v1,v2,...\")");
    dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1); // the structure's matrices
    std::filesystem::create_directories(o.directory);
    std::vector<StudyRow> rows;
    CaseParameters last;
    for (const std::string &value : o.values)
      {
        auto overrides = o.overrides;
        // Several entries change together when the entry and each value are
        // lists joined by '&' (the sheet's Size with its centred Position).
        const auto entries = split_and(o.entry), parts = split_and(value);
        if (entries.size() != parts.size())
          throw std::invalid_argument("floe study: '" + value + "' has " +
                                      std::to_string(parts.size()) + " part(s) for the " +
                                      std::to_string(entries.size()) + " entries '" + o.entry +
                                      "' (join both with '&')");
        for (std::size_t k = 0; k < entries.size(); ++k)
          overrides.emplace_back(entries[k], parts[k]);
        overrides.emplace_back("Output/Directory", o.directory + "/" + label(value));
        CaseParameters c = read_case(o.file, overrides);
        if (o.threads >= 0)
          c.threads = unsigned(o.threads);
        if (!is_field_run(c))
          throw InputError(o.file, "Scene/Effects",
                           "floe study runs a field case: Test = none with a structure");
        std::cout << "floe study: " << o.entry << " = " << value << " -> " << c.output_directory
                  << std::endl;
        StudyRow row;
        row.value = value;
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
      }

    const double P = last.field.measured_maximum_load, T = last.field.measured_period;
    std::ofstream csv(o.directory + "/study.csv");
    csv << "value,diameter_m,layers,particles,bonds,steps,time_step_s,wall_s,calibration_s,"
           "max_load_N,held_max_N,hold_time_s,mean_peak_N,period_peaks_s,period_spectrum_s,peaks,"
           "measured_max_load_N,measured_period_s\n"
        << std::setprecision(8);
    std::ostringstream md;
    md << "Study of `" << o.entry << "` on `" << o.file << "` (`floe study`); measured: "
       << P / 1e3 << " kN, " << T << " s.\n\n"
       << "| " << o.entry << " | D (mm) | layers | particles | steps | wall (s) | max load (kN) | "
          "error | held " << last.field.hold_time * 1e3 << " ms (kN) | mean peak (kN) | "
          "period, peaks (s) | period, spectrum (s) | error (peaks) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto &r : rows)
      {
        const auto &h = r.report.horizontal;
        csv << '"' << r.value << '"' << ',' << r.diameter << ',' << r.layers << ',' << r.particles << ','
            << r.bonds << ',' << r.steps << ',' << r.time_step << ',' << r.wall << ','
            << r.calibration_wall << ',' << h.maximum << ',' << h.held_maximum << ','
            << r.hold_time << ',' << h.mean_peak << ','
            << h.period_from_peaks << ',' << h.period_from_spectrum << ',' << h.peaks.size()
            << ',' << P << ',' << T << '\n';
        md << std::setprecision(4) << "| " << r.value << " | " << r.diameter * 1e3 << " | "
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
    std::ofstream(o.directory + "/study.md") << md.str();
    std::cout << "\n" << md.str() << "\nwritten: " << o.directory << "/study.csv, "
              << o.directory << "/study.md (plot: python3 tools/plot_study.py " << o.directory
              << ")\n";
    return 0;
  }
} // namespace floe::apps
