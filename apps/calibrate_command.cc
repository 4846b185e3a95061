#include "apps/calibrate_command.h"
#include "apps/option_number.h"

#include "calibration/fitted_formulas.h"
#include "calibration/lab_calibration.h"
#include "calibration/lab_measurement.h"
#include "particles/calibration_formulas.h"
#include "simulation/input_error.h"
#include "simulation/json.h"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <stdexcept>

namespace floe::apps
{
  namespace fp = floe::particles;
  namespace fc = floe::calibration;
  using floe::simulation::JsonObject;

  namespace
  {
    double number(const CalibrateOptions &o, const std::string &name, bool required,
                  double fallback = 0.0, const std::string &command = "calibrate")
    {
      const auto it = o.values.find(name);
      if (it == o.values.end())
        {
          if (required)
            throw std::invalid_argument("floe " + command + " needs " + name + " (floe --help)");
          return fallback;
        }
      return parse_option_number(name, it->second);
    }

    fc::LabSpecimens specimens(const CalibrateOptions &o)
    {
      fc::LabSpecimens s = fc::default_specimens();
      if (o.values.count("--uniaxial-case"))
        s.uniaxial_case = o.values.at("--uniaxial-case");
      if (o.values.count("--bending-case"))
        s.bending_case = o.values.at("--bending-case");
      for (const std::string &f : {s.uniaxial_case, s.bending_case})
        if (!std::ifstream(f))
          throw std::invalid_argument("cannot read the lab template case " + f +
                                      " (run from floe's folder or give --uniaxial-case/--bending-case)");
      s.uniaxial_speed = number(o, "--uniaxial-speed", false, s.uniaxial_speed);
      s.bending_speed  = number(o, "--bending-speed", false, s.bending_speed);
      if (o.values.count("--bending-section"))
        {
          const std::string &v = o.values.at("--bending-section");
          if (v != "lab" && v != "sheet")
            throw std::invalid_argument("--bending-section is 'lab' or 'sheet', not '" + v + "'");
          s.bending_section = v == "sheet" ? fc::BendingSection::sheet : fc::BendingSection::lab;
        }
      if (o.values.count("--work"))
        s.work_directory = o.values.at("--work");
      if (o.threads >= 0)
        s.threads = unsigned(o.threads);
      return s;
    }

    void print_parameters(std::ostream &info, const fp::MicroParameters &m)
    {
      info << std::setprecision(5) << "  z = p_s/p_n        = " << m.stiffness_ratio << "\n"
           << "  E                  = " << m.youngs_modulus / 1e6 << " MPa\n"
           << "  b_c                = " << m.bond_modulus / 1e6 << " MPa\n"
           << "  b_n                = " << m.normal_strength / 1e6 << " MPa\n"
           << "  b_s                = " << m.shear_strength / 1e6 << " MPa\n"
           << "  beta               = " << m.moment_contribution << " (Bonds/Moment contribution)\n"
           << "  m_SPH              = " << m.sph_mass << " kg\n";
    }

    void write_fragment(const CalibrateOptions &o, std::ostream &info, const fp::MicroParameters &m,
                        const fp::CalibrationInputs &in, const std::string &method)
    {
      const std::string fragment = fp::to_prm_fragment(m, in, method);
      if (!o.values.count("--prm"))
        {
          info << "\n" << fragment;
          return;
        }
      const std::string file = o.values.at("--prm");
      const std::string tmp  = file + ".tmp";
      {
        std::ofstream out(tmp);
        if (!out)
          throw std::invalid_argument("cannot write " + file);
        out << fragment;
      }
      std::rename(tmp.c_str(), file.c_str());
      info << "  written to " << file << " (include it from a case with: include " << file << ")\n";
    }

    JsonObject parameters_json(const fp::MicroParameters &m)
    {
      return JsonObject()
        .add("stiffness_ratio", m.stiffness_ratio)
        .add("youngs_modulus_Pa", m.youngs_modulus)
        .add("bond_modulus_Pa", m.bond_modulus)
        .add("normal_strength_Pa", m.normal_strength)
        .add("shear_strength_Pa", m.shear_strength)
        .add("moment_contribution", m.moment_contribution)
        .add("sph_mass_kg", m.sph_mass)
        .add("size_factor", m.size_factor);
    }

    JsonObject measurement_json(const fc::LabMeasurement &r)
    {
      return JsonObject()
        .add("compressive_modulus_Pa", r.compressive_modulus)
        .add("poissons_ratio", r.poissons_ratio)
        .add("compressive_strength_Pa", r.compressive_strength)
        .add("flexural_modulus_Pa", r.flexural_modulus)
        .add("flexural_strength_Pa", r.flexural_strength)
        .add("uniaxial_particles", double(r.uniaxial_particles))
        .add("bending_particles", double(r.bending_particles))
        .add("uniaxial_steps", double(r.uniaxial_steps))
        .add("bending_steps", double(r.bending_steps))
        .add("uniaxial_wall_time_s", r.uniaxial_wall_time)
        .add("bending_wall_time_s", r.bending_wall_time);
    }

    fp::CalibrationInputs inputs(const CalibrateOptions &o, bool need_sigma_c, bool need_L)
    {
      fp::CalibrationInputs in;
      in.ice.compressive_modulus  = number(o, "--Ec", true);
      in.ice.compressive_strength = number(o, "--sigma-c", need_sigma_c, 0.0);
      in.ice.flexural_strength    = number(o, "--sigma-b", true);
      in.section                  = number(o, "--L", need_L, 0.0);
      in.diameter                 = number(o, "--D", true);
      in.friction                 = number(o, "--mu", false, 0.014);
      in.sph_density              = number(o, "--rho-sph", false, 100.0);
      return in;
    }

    int paper(const CalibrateOptions &o)
    {
      fp::CalibrationInputs in = inputs(o, !o.values.count("--z"), !o.flags.count("--uncorrected"));
      if (o.values.count("--z"))
        in.stiffness_ratio = number(o, "--z", true);
      in.size_corrected = !o.flags.count("--uncorrected");
      const fp::MicroParameters m = fp::paper_calibration(in);
      std::ostream &info = o.json ? std::cerr : std::cout;
      info << "floe calibrate --method paper ("
           << (in.size_corrected ? "size-corrected eqs 27, 30-32" : "eqs 27-30") << "; z "
           << (in.stiffness_ratio ? "given" : "from eq 27") << ")\n";
      print_parameters(info, m);
      if (in.size_corrected)
        info << "  size factor s      = " << m.size_factor << " (L/D = " << in.section / in.diameter
             << ")\n";
      write_fragment(o, info, m, in, "paper");
      if (o.json)
        std::cout << parameters_json(m)
                       .add("method", "paper")
                       .add("size_corrected", in.size_corrected ? "yes" : "no")
                       .str()
                  << std::endl;
      return 0;
    }

    int floe_fit(const CalibrateOptions &o)
    {
      fp::CalibrationInputs in = inputs(o, true, true);
      if (o.values.count("--z"))
        in.stiffness_ratio = number(o, "--z", true);
      const double beta = fc::floe_fit_coefficients().moment_contribution;
      const fc::FittedCalibration f = fc::fitted_calibration(in, beta);
      std::ostream &info = o.json ? std::cerr : std::cout;
      info << "floe calibrate --method floe-fit (floe's fitted formulas, docs/calibration.md; "
              "L/D = "
           << in.section / in.diameter << ")\n";
      print_parameters(info, f.parameters);
      write_fragment(o, info, f.parameters, in, "floe-fit");
      if (o.json)
        std::cout << parameters_json(f.parameters).add("method", "floe-fit").str() << std::endl;
      return 0;
    }

    int floe_lab(const CalibrateOptions &o)
    {
      fp::CalibrationInputs in = inputs(o, true, true);
      if (o.values.count("--z"))
        in.stiffness_ratio = number(o, "--z", true);
      fc::LabCalibrationSettings s;
      s.specimens           = specimens(o);
      s.tolerance           = number(o, "--tolerance", false, s.tolerance);
      s.max_iterations      = unsigned(number(o, "--max-iterations", false, s.max_iterations));
      s.moment_contribution = number(o, "--beta", false, s.moment_contribution);
      if (!(s.moment_contribution >= 0.0 && s.moment_contribution <= 1.0))
        throw std::invalid_argument("--beta must lie between 0 and 1");
      if (!(s.tolerance > 0.0 && s.tolerance <= s.acceptance))
        throw std::invalid_argument("--tolerance must lie in (0, 0.05], the issue's acceptance");
      s.cache_directory = o.flags.count("--no-cache")        ? std::string()
                          : o.values.count("--cache")        ? o.values.at("--cache")
                                                             : fc::default_cache_directory();
      std::ostream &info = o.json ? std::cerr : std::cout;
      const fc::LabCalibrationResult r = fc::calibrate_by_lab(in, s, info);
      const fc::CalibrationIteration &v = r.verification();
      info << std::setprecision(4) << "verification run (the accepted set, measured): E_c "
           << v.measured.compressive_modulus / 1e6 << " MPa (" << 100 * v.error_Ec
           << "%), sigma_c " << v.measured.compressive_strength / 1e6 << " MPa ("
           << 100 * v.error_sigma_c << "%), sigma_b " << v.measured.flexural_strength / 1e6
           << " MPa (" << 100 * v.error_sigma_b << "%), E_b " << v.measured.flexural_modulus / 1e6
           << " MPa, nu " << v.measured.poissons_ratio << "\n"
           << (r.converged ? "converged" : "NOT converged") << " within "
           << 100 * s.acceptance << "% after " << r.history.size() << " lab measurement(s)"
           << (r.from_cache ? " (cached)" : "") << "; " << r.wall_time << " s\n";
      print_parameters(info, r.parameters);
      write_fragment(o, info, r.parameters, in, "floe");
      if (o.json)
        std::cout << parameters_json(r.parameters)
                       .add("method", "floe")
                       .add("converged", r.converged ? "yes" : "no")
                       .add("from_cache", r.from_cache ? "yes" : "no")
                       .add("lab_measurements", double(r.history.size()))
                       .add("wall_time_s", r.wall_time)
                       .add("error_Ec", v.error_Ec)
                       .add("error_sigma_c", v.error_sigma_c)
                       .add("error_sigma_b", v.error_sigma_b)
                       .add("verification", measurement_json(v.measured))
                       .str()
                  << std::endl;
      return r.converged ? 0 : 3;
    }
  } // namespace

  const std::set<std::string> &calibrate_value_options()
  {
    static const std::set<std::string> s = {
      "--Ec", "--sigma-c", "--sigma-b", "--L", "--D", "--mu", "--rho-sph", "--z", "--method",
      "--prm", "--E", "--bc", "--bn", "--bs", "--beta", "--tolerance", "--max-iterations", "--cache",
      "--work", "--uniaxial-case", "--bending-case", "--uniaxial-speed", "--bending-speed",
      "--bending-section"};
    return s;
  }

  const std::set<std::string> &calibrate_flag_options()
  {
    static const std::set<std::string> s = {"--uncorrected", "--no-cache", "--no-bending"};
    return s;
  }

  int calibrate_command(const CalibrateOptions &o)
  {
    const std::string method = o.values.count("--method") ? o.values.at("--method") : "paper";
    try
      {
        if (method == "paper")
          return paper(o);
        if (method == "floe-fit")
          return floe_fit(o);
        if (method == "floe")
          return floe_lab(o);
      }
    catch (const std::invalid_argument &e)
      {
        std::cerr << "floe calibrate: " << e.what() << std::endl;
        return 2;
      }
    catch (const floe::simulation::InputError &e)
      {
        std::cerr << "floe calibrate: input error: " << e.what() << std::endl;
        return 2;
      }
    std::cerr << "floe calibrate: unknown method '" << method
              << "' (available: paper, floe-fit, floe)" << std::endl;
    return 2;
  }

  int measure_command(const CalibrateOptions &o)
  {
    try
      {
        fp::CalibrationInputs in;
        in.section     = number(o, "--L", true, 0.0, "measure");
        in.diameter    = number(o, "--D", true, 0.0, "measure");
        in.friction    = number(o, "--mu", false, 0.014, "measure");
        in.sph_density = number(o, "--rho-sph", false, 100.0, "measure");
        if (!(in.section > in.diameter && in.diameter > 0.0))
          throw std::invalid_argument("--L and --D must be positive with L/D > 1");
        fp::MicroParameters m;
        m.bond_modulus        = number(o, "--bc", true, 0.0, "measure");
        m.stiffness_ratio     = number(o, "--z", true, 0.0, "measure");
        m.normal_strength     = number(o, "--bn", true, 0.0, "measure");
        m.shear_strength      = number(o, "--bs", false, (6.0 * m.stiffness_ratio - 0.3) * m.normal_strength, "measure");
        m.moment_contribution = number(o, "--beta", false, fc::floe_fit_coefficients().moment_contribution, "measure");
        m.youngs_modulus      = number(o, "--E", false, 1.2e9, "measure");
        const fc::LabSpecimens s = specimens(o);
        std::ostream &info = o.json ? std::cerr : std::cout;
        info << "floe measure: uniaxial" << (o.flags.count("--no-bending") ? "" : " and bending")
             << " lab tests, L = " << in.section << " m, D = " << in.diameter << " m\n";
        const fc::LabMeasurement r = fc::measure(m, in, s, "measure", !o.flags.count("--no-bending"));
        info << std::setprecision(4) << "  E_c = " << r.compressive_modulus / 1e6
             << " MPa, nu = " << r.poissons_ratio << ", sigma_c = " << r.compressive_strength / 1e6
             << " MPa (" << r.uniaxial_particles << " particles, " << r.uniaxial_wall_time << " s)\n";
        if (!o.flags.count("--no-bending"))
          info << "  E_b = " << r.flexural_modulus / 1e6 << " MPa, sigma_b = "
               << r.flexural_strength / 1e6 << " MPa (" << r.bending_particles << " particles, "
               << r.bending_wall_time << " s)\n";
        if (o.json)
          std::cout << measurement_json(r).add("parameters", parameters_json(m)).str() << std::endl;
        return 0;
      }
    catch (const std::invalid_argument &e)
      {
        std::cerr << "floe measure: " << e.what() << std::endl;
        return 2;
      }
  }
} // namespace floe::apps
