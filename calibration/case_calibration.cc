#include "calibration/case_calibration.h"

#include "calibration/fitted_formulas.h"
#include "calibration/lab_calibration.h"
#include "simulation/input_error.h"

#include <iomanip>
#include <ostream>
#include <stdexcept>

namespace floe::calibration
{
  CaseCalibration calibrate_case(simulation::CaseParameters &c, std::ostream &log,
                                 const std::string &cache_directory)
  {
    CaseCalibration r;
    r.method = c.ice_calibration;
    if (r.method == "none")
      return r;
    particles::CalibrationInputs in;
    in.ice         = c.ice_properties;
    in.section     = c.ice_thickness;
    in.diameter    = c.diameter;
    in.sph_density = c.sph_density;
    try
      {
        if (r.method == "paper")
          r.parameters = particles::paper_calibration(in);
        else if (r.method == "floe-fit")
          r.parameters =
            fitted_calibration(in, floe_fit_coefficients().moment_contribution).parameters;
        else
          {
            LabCalibrationSettings s;
            s.cache_directory = cache_directory;
            s.moment_contribution = c.ice_moment_contribution;
            if (c.ice_bending_section == "sheet")
              s.specimens.bending_section = BendingSection::sheet;
            const LabCalibrationResult lab = calibrate_by_lab(in, s, log);
            if (!lab.converged)
              throw std::invalid_argument(
                "floe's lab did not reach the targets within 5% (see the iterations above)");
            r.parameters = lab.parameters;
            r.from_cache = lab.from_cache;
            r.wall_time  = lab.wall_time;
            const CalibrationIteration &v = lab.verification();
            r.error_Ec      = v.error_Ec;
            r.error_sigma_c = v.error_sigma_c;
            r.error_sigma_b = v.error_sigma_b;
          }
      }
    catch (const std::invalid_argument &e)
      {
        throw simulation::InputError(c.file, "Ice/Calibration",
                                     std::string(e.what()) +
                                       "; change the Ice strengths, Ice/Thickness or "
                                       "Specimen/Particle diameter");
      }
    const particles::MicroParameters &m = r.parameters;
    c.particle_contact.youngs_modulus = m.youngs_modulus;
    c.bond.bond_modulus               = m.bond_modulus;
    c.bond.stiffness_ratio            = m.stiffness_ratio;
    c.bond.normal_strength            = m.normal_strength;
    c.bond.shear_strength             = m.shear_strength;
    c.bond.moment_contribution        = m.moment_contribution;
    log << std::setprecision(4) << "  ice calibration (" << r.method << ", L = h = "
        << c.ice_thickness << " m, D = " << c.diameter << " m"
        << (r.method == "floe" && c.ice_bending_section == "sheet" ? ", the sheet's bending section"
                                                                   : "")
        << (r.from_cache ? ", cached" : "") << "): E " << m.youngs_modulus / 1e6 << " MPa, b_c "
        << m.bond_modulus / 1e6 << " MPa, z " << m.stiffness_ratio << ", b_n "
        << m.normal_strength / 1e6 << " MPa, b_s " << m.shear_strength / 1e6 << " MPa, beta "
        << m.moment_contribution << "\n";
    return r;
  }
} // namespace floe::calibration
