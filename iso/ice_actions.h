// ISO 19906 ice actions: the closed-form loads that floe prints beside every
// simulated ice load (DESIGN.md "Field cases"; docs/iso.md has the sources,
// the derivations and what is not verified).
//
// SI units throughout (m, Pa, kg/m^3, N, s); angles in degrees at the
// interface. Every function checks its inputs and throws
// std::invalid_argument naming the quantity, its bound and the value.
//
// Clause numbers: ISO 19906 was not available to floe's authors. The
// numbers below are those that published summaries attribute to the
// standard; they are marked "(unverified clause)" where no source at hand
// quoted them. The formulas themselves are cross-checked as each comment
// says (tests/unit/iso_test.cc).
#pragma once

namespace floe::iso
{
  /// Standard gravity used unless a caller sets another (m/s^2).
  constexpr double standard_gravity = 9.81;

  // ------------------------------------------------------------------
  // Global crushing on a vertical structure
  // ------------------------------------------------------------------

  /// Edition of ISO 19906 whose global-pressure formula is used.
  enum class CrushingEdition
  {
    /// ISO 19906:2010 A.8.2.4.3 (eq A.8-21 in that edition; unverified
    /// clause): p_G = C_R (h/h1)^n (w/h)^m. This is the form that gives the
    /// paper's 988.2 kN for JZ9-3 (989.3 kN, 0.11 % above it).
    iso2010,
    /// ISO 19906:2019 A.8.2.4.3.2 (unverified clause): the 2010 form plus
    /// the low-aspect-ratio term f_AR = exp(-w/(3h)) sqrt(1 + 5h/w),
    /// p_G = C_R [(h/h1)^n (w/h)^m + f_AR]. Quoted from memory of the 2019
    /// edition: verify against the standard before design use.
    iso2019
  };

  /// Commonly quoted reference strengths C_R (Pa) for ISO 19906's global
  /// crushing pressure: Arctic (Beaufort Sea) 2.8 MPa, the value the paper
  /// uses; sub-Arctic (e.g. Sakhalin) 2.4 MPa; temperate (e.g. Baltic)
  /// 1.8 MPa. Quoted as in published summaries of ISO 19906 (unverified
  /// against the standard's own table).
  constexpr double C_R_arctic     = 2.8e6;
  constexpr double C_R_sub_arctic = 2.4e6;
  constexpr double C_R_temperate  = 1.8e6;

  struct CrushingInput
  {
    double h   = 0;           ///< ice thickness (m), > 0
    double w   = 0;           ///< structure width at the waterline (m), > 0
    double C_R = C_R_arctic;  ///< ice strength coefficient (Pa), > 0
    double h1  = 1.0;         ///< reference thickness (m), 1 m in ISO 19906
    CrushingEdition edition = CrushingEdition::iso2010;
  };

  struct CrushingResult
  {
    double n = 0;               ///< thickness exponent: -0.50 + h/5 (h < 1 m), -0.30 (h >= 1 m)
    double m = -0.16;           ///< width exponent
    double thickness_factor = 0;///< (h/h1)^n
    double width_factor = 0;    ///< (w/h)^m
    double f_AR = 0;            ///< aspect-ratio term (0 for the 2010 edition)
    double p_G = 0;             ///< global pressure (Pa)
    double F_G = 0;             ///< global load p_G h w (N)
  };

  /// Global ice crushing load F_G = p_G h w on a vertical structure
  /// (ISO 19906 A.8.2.4.3, unverified clause; see CrushingEdition).
  CrushingResult global_crushing(const CrushingInput &in);

  // ------------------------------------------------------------------
  // Level ice against an upward-breaking cone
  // ------------------------------------------------------------------

  struct IceSheet
  {
    double h       = 0;      ///< thickness (m), > 0
    double sigma_f = 0;      ///< flexural strength (Pa), > 0
    double E       = 0;      ///< elastic modulus (Pa), > 0
    double nu      = 0.3;    ///< Poisson's ratio, [0, 0.5)
    double rho_i   = 900;    ///< ice density (kg/m^3), > 0
    double rho_w   = 1025;   ///< water density (kg/m^3), > rho_i
    double g       = standard_gravity;
  };

  struct Cone
  {
    double w     = 0;   ///< waterline diameter (m), > 0
    double w_T   = 0;   ///< top (neck) diameter (m), [0, w)
    double alpha = 60;  ///< slope from horizontal (degrees), (0, 90)
    double mu    = 0.1; ///< ice-structure friction coefficient, >= 0
  };

  /// Throw std::invalid_argument naming the first input out of its bound.
  void validate(const IceSheet &ice);
  void validate(const Cone &cone);

  /// Characteristic length of a floating elastic plate (m):
  /// L_c = (E h^3 / (12 rho_w g (1 - nu^2)))^(1/4).
  double characteristic_length(const IceSheet &ice);

  /// Croasdale's ride-up and rubble parameters (ISO 19906 A.8.2.4.4.3,
  /// unverified clause; Croasdale and Cammaert 1994).
  struct CroasdaleRubble
  {
    double h_R      = 0;    ///< rubble / ride-up height above the waterline (m), >= 0
    double porosity = 0.3;  ///< rubble porosity e, [0, 1)
    double theta    = 40;   ///< rubble slope angle (degrees), (0, alpha]
    double phi      = 45;   ///< rubble internal friction angle (degrees), [0, 90)
    double mu_i     = 0.1;  ///< ice-ice friction coefficient, >= 0
    double cohesion = 0;    ///< rubble cohesion (Pa), >= 0
    bool   rubble   = true; ///< false: no rubble pile, only the ride-up sheet (H_P = H_L = 0)
    bool   three_d  = true; ///< true: breaking width w + pi^2 L_c/4 (3D); false: w (2D)
  };

  struct CroasdaleResult
  {
    double L_c = 0;   ///< characteristic length (m)
    double xi  = 0;   ///< (sin a + mu cos a)/(cos a - mu sin a)
    double l_c = 0;   ///< circumferential crack length w + pi^2 L_c/4 (m) (w in 2D)
    double H_B = 0;   ///< breaking term (N)
    double H_P = 0;   ///< pushing the sheet through the rubble (N)
    double H_R = 0;   ///< pushing the ride-up ice up the slope through the rubble (N)
    double H_L = 0;   ///< lifting the rubble on the sheet before it breaks (N)
    double H_T = 0;   ///< turning the ice blocks at the top of the slope (N)
    double amplification = 1; ///< 1/(1 - H_B/(sigma_f l_c h))
    double H = 0;     ///< horizontal global load (N)
    double V_B = 0;   ///< vertical breaking load H_B/xi (N)
    double V_R = 0;   ///< weight of the ride-up sheet on the slope (N)
    double V = 0;     ///< vertical global load V_B + V_R (N); see docs/iso.md
  };

  /// Croasdale's load on a sloping structure as given in ISO 19906
  /// (A.8.2.4.4.3, unverified clause; Croasdale and Cammaert 1994):
  ///   H = (H_B + H_P + H_R + H_L + H_T) / (1 - H_B/(sigma_f l_c h)).
  /// The cone's waterline diameter w is the structure width.
  CroasdaleResult croasdale(const IceSheet &ice, const Cone &cone, const CroasdaleRubble &rubble);

  /// Croasdale's default rubble for a cone: ride-up and rubble up to the
  /// cone's top, h_R = (w - w_T)/2 tan(alpha) (needs w_T > 0), the rubble
  /// slope no steeper than the cone.
  CroasdaleRubble rubble_to_cone_top(const Cone &cone);

  /// Ralston's yield criterion constant Y (Ralston 1977).
  enum class RalstonYield
  {
    tresca,   ///< Y = 2.711
    johansen  ///< Y = 3.422 (quoted from memory; unverified)
  };

  struct RalstonResult
  {
    double G = 0;      ///< rho_w g w^2 / (4 sigma_f h)
    double Y = 0;      ///< yield-criterion constant
    double x = 0;      ///< 1 + (3G + Y/2)^(-1/2)
    double k_E = 0;    ///< complete elliptic integral of the 2nd kind, modulus sin(alpha)
    double k_K = 0;    ///< complete elliptic integral of the 1st kind, modulus sin(alpha)
    double f = 0;      ///< sin a + mu K cos a
    double g_R = 0;    ///< (sin a + a/cos a)/(2 mu a cos a + pi/2 sin^2 a)
    double A1 = 0, A2 = 0, A3 = 0, A4 = 0, B1 = 0, B2 = 0;
    double V_plate = 0;   ///< vertical collapse load of the plate A1 sigma_f h^2 + A2 rho_w g h w^2 (N)
    double H_break = 0;   ///< A4 V_plate (N)
    double H_rideup = 0;  ///< A4 A3 rho_i g h_r (w^2 - w_T^2) (N)
    double H = 0;         ///< horizontal global load (N)
    double V = 0;         ///< vertical global load B1 H + B2 rho_i g h_r (w^2 - w_T^2) (N)
  };

  /// Ralston's plastic-limit load on an upward-breaking cone (Ralston 1977,
  /// 1980; ISO 19906 A.8.2.4.4.2, unverified clause; IEC 61400-3 Annex E):
  ///   H = A4 [A1 sigma_f h^2 + A2 rho_w g h w^2 + A3 rho_i g h_r (w^2 - w_T^2)],
  ///   V = B1 H + B2 rho_i g h_r (w^2 - w_T^2).
  /// A1..A4 as in IEC 61400-3 (cross-checked with IceFloe's
  /// implementation); B1, B2 derived by floe from vertical equilibrium
  /// (docs/iso.md), not verified against ISO's figure.
  /// @param h_r ride-up ice thickness (m), >= 0 (commonly h)
  RalstonResult ralston(const IceSheet &ice, const Cone &cone, double h_r,
                        RalstonYield yield = RalstonYield::tresca);

  /// Period of the bending failures of level ice on a cone (docs/iso.md).
  struct BreakingPeriod
  {
    double L_c = 0;        ///< characteristic length (m)
    double L_b = 0;        ///< 2D beam break length pi sqrt(2)/4 L_c (m): distance to the peak moment
    double T_beam = 0;     ///< L_b / v (s)
    double K_low = 4, K_high = 7;  ///< IEC 61400-3 break length K h, K in [4, 7]
    double T_K_low = 0;    ///< K_low h / v (s)
    double T_K_high = 0;   ///< K_high h / v (s)
  };

  /// Ice-load period estimates at ice speed v (m/s, > 0).
  BreakingPeriod breaking_period(const IceSheet &ice, double v);
} // namespace floe::iso
