// A case's particle parameters from the ice it stands for (subsection Ice,
// entry Calibration): the calibration chosen there, for the case's own
// particle diameter D and the sheet thickness h as L (paper §4: the size
// ratio L/D of Table 5), written into the case before it is built. One
// place, so that `floe run`, `floe study` and the tests calibrate alike.
#pragma once

#include "simulation/parameters.h"

#include <iosfwd>
#include <string>

namespace floe::calibration
{
  struct CaseCalibration
  {
    std::string method;                   ///< none|paper|floe-fit|floe
    particles::MicroParameters parameters; ///< what the case now uses
    bool from_cache = false;              ///< floe: read back, no lab run
    double wall_time = 0;                 ///< s spent calibrating
    /// floe: the lab's measurement of the accepted set, relative errors.
    double error_Ec = 0, error_sigma_c = 0, error_sigma_b = 0;
  };

  /// Replace Particles/Young's modulus and the Bonds entries of c by the
  /// calibration of c.ice_calibration (nothing for "none"). The lab
  /// calibration is cached in cache_directory ("" = no cache). Throws
  /// simulation::InputError naming the Ice entries when the targets are out
  /// of reach.
  CaseCalibration calibrate_case(simulation::CaseParameters &c, std::ostream &log,
                                 const std::string &cache_directory);
} // namespace floe::calibration
