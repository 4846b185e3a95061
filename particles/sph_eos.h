// Equations of state of the weakly compressible SPH (paper §3.2: LS-DYNA
// *MAT_NULL with *EOS_GRUNEISEN). With the Gruneisen coefficients S_i and
// gamma_0 at zero, LS-DYNA's Gruneisen EOS is linear: p = rho0 c^2 mu,
// mu = rho/rho0 - 1. Tait (Monaghan 1994, Batchelor) is the usual WCSPH
// option: p = B((rho/rho0)^gamma - 1), B = rho0 c^2 / gamma. Both give
// dp/drho = c^2 at rho0. The cut-off p >= -P_C (LS-DYNA's PC of *MAT_NULL)
// is applied on top of either.
//
// A "small registered model": each EOS is a struct with pressure() and its
// inverse density(); sph_eos_names() lists them for the parameter file.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace floe::particles
{
  struct LinearGruneisenEos
  {
    static constexpr const char *name = "gruneisen";
    /// p = rho0 c^2 (rho/rho0 - 1)
    static inline double pressure(double rho, double rho0, double c, double /*gamma*/)
    {
      return rho0 * c * c * (rho / rho0 - 1.0);
    }
    /// rho(p), the inverse (hydrostatic initialisation).
    static inline double density(double p, double rho0, double c, double /*gamma*/)
    {
      return rho0 * (1.0 + p / (rho0 * c * c));
    }
    /// Internal energy per unit mass, e = int_rho0^rho p/rho'^2 drho'
    /// = c^2 (ln(rho/rho0) + rho0/rho - 1) (zero at rest, >= 0), written in
    /// x = rho/rho0 - 1 with log1p so that the O(x^2) result near rest keeps
    /// its digits.
    static inline double internal_energy(double rho, double rho0, double c, double /*gamma*/)
    {
      const double x = (rho - rho0) / rho0;
      return c * c * (std::log1p(x) - x / (1.0 + x));
    }
  };

  struct TaitEos
  {
    static constexpr const char *name = "tait";
    static inline double pressure(double rho, double rho0, double c, double gamma)
    {
      return rho0 * c * c / gamma * (std::pow(rho / rho0, gamma) - 1.0);
    }
    static inline double density(double p, double rho0, double c, double gamma)
    {
      return rho0 * std::pow(1.0 + gamma * p / (rho0 * c * c), 1.0 / gamma);
    }
    /// e = int_rho0^rho p/rho'^2 drho' = B [((rho/rho0)^(gamma-1) - 1) /
    /// ((gamma - 1) rho0) + 1/rho - 1/rho0], B = rho0 c^2/gamma.
    /// (in x = rho/rho0 - 1 with expm1 and log1p, to keep the O(x^2) digits)
    static inline double internal_energy(double rho, double rho0, double c, double gamma)
    {
      const double B = rho0 * c * c / gamma, x = (rho - rho0) / rho0;
      return B / rho0 *
             (std::expm1((gamma - 1.0) * std::log1p(x)) / (gamma - 1.0) - x / (1.0 + x));
    }
  };

  enum class SphEosType
  {
    gruneisen,
    tait
  };

  /// The registered EOS names, in the order of SphEosType.
  inline const std::vector<std::string> &sph_eos_names()
  {
    static const std::vector<std::string> n = {LinearGruneisenEos::name, TaitEos::name};
    return n;
  }

  /// The parameters an EOS needs, and the cut-off.
  struct SphEosParameters
  {
    SphEosType type        = SphEosType::gruneisen;
    double     sound_speed = 1650.0; ///< c (m/s); paper: 1.65e6 mm/s
    double     gamma       = 7.0;    ///< Tait exponent
    double     cutoff      = 2000.0; ///< P_C (Pa): p >= -P_C; paper 2 kPa (JZ20-2)

    /// Pressure with the cut-off applied.
    double pressure(double rho, double rho0) const
    {
      const double p = type == SphEosType::tait
                         ? TaitEos::pressure(rho, rho0, sound_speed, gamma)
                         : LinearGruneisenEos::pressure(rho, rho0, sound_speed, gamma);
      return std::max(p, -cutoff);
    }
    /// Internal energy per unit mass at density rho, int_rho0^rho p/rho'^2
    /// drho' of the pressure with its cut-off: below the density rho_c at
    /// which p = -P_C, the pressure stays -P_C and adds P_C (1/rho - 1/rho_c).
    double internal_energy(double rho, double rho0) const
    {
      auto e = [&](double r) {
        return type == SphEosType::tait
                 ? TaitEos::internal_energy(r, rho0, sound_speed, gamma)
                 : LinearGruneisenEos::internal_energy(r, rho0, sound_speed, gamma);
      };
      const double rho_c = cutoff < pressure_scale(rho0) ? density(-cutoff, rho0) : 0.0;
      if (rho >= rho_c)
        return e(rho);
      return e(rho_c) + cutoff * (1.0 / rho - 1.0 / rho_c);
    }
    /// The EOS's pressure at zero density (its largest tension), -rho0 c^2
    /// (Gruneisen) or -B (Tait): a cut-off above it is never reached.
    double pressure_scale(double rho0) const
    {
      return type == SphEosType::tait ? rho0 * sound_speed * sound_speed / gamma
                                      : rho0 * sound_speed * sound_speed;
    }
    /// Density at pressure p (p >= -P_C).
    double density(double p, double rho0) const
    {
      return type == SphEosType::tait ? TaitEos::density(p, rho0, sound_speed, gamma)
                                      : LinearGruneisenEos::density(p, rho0, sound_speed, gamma);
    }
  };
} // namespace floe::particles
