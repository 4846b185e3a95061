#include "calibration/calibration_cache.h"
#include "simulation/fnv1a.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#ifndef FLOE_VERSION
#  define FLOE_VERSION "unknown"
#endif

namespace floe::calibration
{
  namespace
  {
    std::string file_contents(const std::string &file)
    {
      std::ifstream in(file);
      std::ostringstream s;
      s << in.rdbuf();
      return s.str();
    }

    /// A stable file name from a text (simulation/fnv1a.h: this cache's own basis).
    std::string fnv1a(const std::string &text)
    {
      return fnv1a_hex(text, fnv1a_calibration_cache_basis);
    }
  } // namespace

  std::string cache_key(const particles::CalibrationInputs &in, const LabCalibrationSettings &s)
  {
    std::ostringstream k;
    k << std::setprecision(17) << "floe " << FLOE_VERSION << "; Ec " << in.ice.compressive_modulus
      << "; sigma_c " << in.ice.compressive_strength << "; sigma_b " << in.ice.flexural_strength
      << "; L " << in.section << "; D " << in.diameter << "; mu " << in.friction << "; rho_sph "
      << in.sph_density << "; beta " << s.moment_contribution << "; tolerance " << s.tolerance
      << "; acceptance " << s.acceptance << "; iterations " << s.max_iterations << "; speeds "
      << s.specimens.uniaxial_speed << " " << s.specimens.bending_speed << "; threads "
      << s.specimens.threads << "; uniaxial case " << fnv1a(file_contents(s.specimens.uniaxial_case))
      << "; bending case " << fnv1a(file_contents(s.specimens.bending_case));
    // Only the sheet's section and a given z are named, so that the other
    // keys (and the caches already written with them) stay as they were.
    if (s.specimens.bending_section == BendingSection::sheet)
      k << "; bending section sheet";
    // A given z (--z) is an input too; unset, the fitted formulas choose it.
    if (in.stiffness_ratio)
      k << "; z " << *in.stiffness_ratio;
    return k.str();
  }

  std::string cache_file(const std::string &directory, const std::string &key)
  {
    return directory + "/calibrate-" + fnv1a(key) + ".txt";
  }

  std::optional<LabCalibrationResult> read_cached(const std::string &directory,
                                                  const std::string &key)
  {
    std::ifstream in(cache_file(directory, key));
    if (!in)
      return std::nullopt;
    std::map<std::string, std::string> v;
    std::string line;
    while (std::getline(in, line))
      {
        const auto eq = line.find(" = ");
        if (eq != std::string::npos)
          v[line.substr(0, eq)] = line.substr(eq + 3);
      }
    if (v["key"] != key)
      return std::nullopt; // a hash collision or an older format: recompute
    try
      {
        const auto d = [&](const char *name) { return std::stod(v.at(name)); };
        LabCalibrationResult r;
        CalibrationIteration it;
        it.trial.youngs_modulus          = d("youngs_modulus");
        it.trial.bond_modulus            = d("bond_modulus");
        it.trial.stiffness_ratio         = d("stiffness_ratio");
        it.trial.normal_strength         = d("normal_strength");
        it.trial.shear_strength          = d("shear_strength");
        it.trial.sph_mass                = d("sph_mass");
        it.trial.moment_contribution     = d("moment_contribution");
        it.measured.compressive_modulus  = d("measured_Ec");
        it.measured.poissons_ratio       = d("measured_nu");
        it.measured.compressive_strength = d("measured_sigma_c");
        it.measured.flexural_modulus     = d("measured_Eb");
        it.measured.flexural_strength    = d("measured_sigma_b");
        it.error_Ec                      = d("error_Ec");
        it.error_sigma_c                 = d("error_sigma_c");
        it.error_sigma_b                 = d("error_sigma_b");
        r.parameters = it.trial;
        r.history    = {it};
        r.converged  = v.at("converged") == "yes";
        return r;
      }
    catch (const std::exception &)
      {
        return std::nullopt; // unreadable: recompute rather than fail
      }
  }

  void write_cached(const std::string &directory, const std::string &key,
                    const LabCalibrationResult &r)
  {
    std::filesystem::create_directories(directory);
    const std::string file = cache_file(directory, key);
    const std::string tmp  = file + ".tmp";
    {
      const CalibrationIteration &it = r.verification();
      std::ofstream out(tmp);
      out << std::setprecision(17) << "key = " << key << "\n"
          << "youngs_modulus = " << it.trial.youngs_modulus << "\n"
          << "bond_modulus = " << it.trial.bond_modulus << "\n"
          << "stiffness_ratio = " << it.trial.stiffness_ratio << "\n"
          << "normal_strength = " << it.trial.normal_strength << "\n"
          << "shear_strength = " << it.trial.shear_strength << "\n"
          << "sph_mass = " << it.trial.sph_mass << "\n"
          << "moment_contribution = " << it.trial.moment_contribution << "\n"
          << "measured_Ec = " << it.measured.compressive_modulus << "\n"
          << "measured_nu = " << it.measured.poissons_ratio << "\n"
          << "measured_sigma_c = " << it.measured.compressive_strength << "\n"
          << "measured_Eb = " << it.measured.flexural_modulus << "\n"
          << "measured_sigma_b = " << it.measured.flexural_strength << "\n"
          << "error_Ec = " << it.error_Ec << "\n"
          << "error_sigma_c = " << it.error_sigma_c << "\n"
          << "error_sigma_b = " << it.error_sigma_b << "\n"
          << "iterations = " << r.history.size() << "\n"
          << "converged = " << (r.converged ? "yes" : "no") << "\n";
    }
    std::filesystem::rename(tmp, file);
  }
} // namespace floe::calibration
