// ISO 19906 ice actions; sources and derivations in docs/iso.md.
#include "iso/ice_actions.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace floe::iso
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;

    double radians(double degrees) { return degrees * pi / 180.0; }

    std::string str(double v)
    {
      std::ostringstream s;
      s.precision(6);
      s << v;
      return s.str();
    }

    // One message shape for every bound: "<what> must be <bound>, got <v>".
    void require(bool ok, const std::string &what, const std::string &bound, double v)
    {
      if (!ok)
        throw std::invalid_argument(what + " must be " + bound + ", got " + str(v));
    }

  } // namespace

  void validate(const IceSheet &ice)
    {
      require(std::isfinite(ice.h) && ice.h > 0, "ice thickness h (m)", "> 0", ice.h);
      require(std::isfinite(ice.sigma_f) && ice.sigma_f > 0, "flexural strength sigma_f (Pa)", "> 0",
              ice.sigma_f);
      require(std::isfinite(ice.E) && ice.E > 0, "ice elastic modulus E (Pa)", "> 0", ice.E);
      require(ice.nu >= 0 && ice.nu < 0.5, "ice Poisson's ratio nu", "in [0, 0.5)", ice.nu);
      require(std::isfinite(ice.rho_i) && ice.rho_i > 0, "ice density rho_i (kg/m^3)", "> 0", ice.rho_i);
      require(std::isfinite(ice.rho_w) && ice.rho_w > ice.rho_i,
              "water density rho_w (kg/m^3)", "> the ice density " + str(ice.rho_i), ice.rho_w);
      require(std::isfinite(ice.g) && ice.g > 0, "gravity g (m/s^2)", "> 0", ice.g);
    }

  void validate(const Cone &c)
    {
      require(std::isfinite(c.w) && c.w > 0, "cone waterline diameter w (m)", "> 0", c.w);
      require(c.w_T >= 0 && c.w_T < c.w, "cone top diameter w_T (m)",
              "in [0, w) with w = " + str(c.w), c.w_T);
      require(c.alpha > 0 && c.alpha < 90, "cone angle alpha (degrees from horizontal)",
              "in (0, 90)", c.alpha);
      require(std::isfinite(c.mu) && c.mu >= 0, "ice-structure friction mu", ">= 0", c.mu);
      const double a = radians(c.alpha);
      // Beyond this the ice cannot slide up the slope (xi -> infinity).
      require(std::cos(a) - c.mu * std::sin(a) > 0, "ice-structure friction mu",
              "< cot(alpha) = " + str(1.0 / std::tan(a)) + " (else the ice locks on the slope)", c.mu);
  }

  CrushingResult global_crushing(const CrushingInput &in)
  {
    require(std::isfinite(in.h) && in.h > 0, "ice thickness h (m)", "> 0", in.h);
    require(std::isfinite(in.w) && in.w > 0, "structure width w (m)", "> 0", in.w);
    require(std::isfinite(in.C_R) && in.C_R > 0, "ice strength coefficient C_R (Pa)", "> 0", in.C_R);
    require(std::isfinite(in.h1) && in.h1 > 0, "reference thickness h1 (m)", "> 0", in.h1);

    CrushingResult r;
    // ISO 19906: n = -0.50 + h/5 for h < 1.0 m, n = -0.30 for h >= 1.0 m
    // (h in metres: the two branches meet at h = 1 m); m = -0.16.
    r.n                = in.h < 1.0 ? -0.50 + in.h / 5.0 : -0.30;
    r.m                = -0.16;
    r.thickness_factor = std::pow(in.h / in.h1, r.n);
    r.width_factor     = std::pow(in.w / in.h, r.m);
    // 2019 edition's low-aspect-ratio term (unverified, see the header).
    r.f_AR = in.edition == CrushingEdition::iso2019
               ? std::exp(-in.w / (3.0 * in.h)) * std::sqrt(1.0 + 5.0 * in.h / in.w)
               : 0.0;
    r.p_G = in.C_R * (r.thickness_factor * r.width_factor + r.f_AR);
    r.F_G = r.p_G * in.h * in.w;
    return r;
  }

  double characteristic_length(const IceSheet &ice)
  {
    validate(ice);
    return std::pow(ice.E * ice.h * ice.h * ice.h /
                      (12.0 * ice.rho_w * ice.g * (1.0 - ice.nu * ice.nu)),
                    0.25);
  }

  CroasdaleRubble rubble_to_cone_top(const Cone &cone)
  {
    CroasdaleRubble rb;
    rb.h_R   = 0.5 * (cone.w - cone.w_T) * std::tan(cone.alpha * M_PI / 180.0);
    rb.theta = std::min(rb.theta, cone.alpha);
    return rb;
  }

  CroasdaleResult croasdale(const IceSheet &ice, const Cone &cone, const CroasdaleRubble &rb)
  {
    validate(ice);
    validate(cone);
    require(std::isfinite(rb.h_R) && rb.h_R >= 0, "rubble/ride-up height h_R (m)", ">= 0", rb.h_R);
    require(rb.porosity >= 0 && rb.porosity < 1, "rubble porosity e", "in [0, 1)", rb.porosity);
    require(rb.theta > 0 && rb.theta <= cone.alpha, "rubble slope angle theta (degrees)",
            "in (0, alpha] with alpha = " + str(cone.alpha), rb.theta);
    require(rb.phi >= 0 && rb.phi < 90, "rubble friction angle phi (degrees)", "in [0, 90)", rb.phi);
    require(std::isfinite(rb.mu_i) && rb.mu_i >= 0, "ice-ice friction mu_i", ">= 0", rb.mu_i);
    require(std::isfinite(rb.cohesion) && rb.cohesion >= 0, "rubble cohesion c (Pa)", ">= 0",
            rb.cohesion);

    const double a = radians(cone.alpha), th = radians(rb.theta), ph = radians(rb.phi);
    const double sa = std::sin(a), ca = std::cos(a), ta = std::tan(a), tt = std::tan(th);
    const double mu = cone.mu, mi = rb.mu_i, w = cone.w, h = ice.h, hR = rb.h_R;
    const double rho_g = ice.rho_i * ice.g;
    const double solid = 1.0 - rb.porosity;
    const double shape = 1.0 - tt / ta;               // (1 - tan theta / tan alpha)
    const double wedge = 1.0 / tt - 1.0 / ta;         // cot theta - cot alpha
    const double pile  = rb.rubble ? 1.0 : 0.0;       // rubble pile terms on/off

    CroasdaleResult r;
    r.L_c = characteristic_length(ice);
    r.xi  = (sa + mu * ca) / (ca - mu * sa);
    // 3D: the circumferential crack is longer than the structure by
    // pi^2 L_c / 4 (Croasdale and Cammaert 1994).
    r.l_c = w + (rb.three_d ? pi * pi * r.L_c / 4.0 : 0.0);
    // 2D breaking load of a semi-infinite beam on an elastic foundation,
    // 0.68 sigma_f (rho_w g h^5 / E)^(1/4) per unit crack length, times xi.
    r.H_B = 0.68 * r.xi * ice.sigma_f * std::pow(ice.rho_w * ice.g * std::pow(h, 5) / ice.E, 0.25) * r.l_c;
    r.H_P = pile * w * hR * hR * mi * rho_g * solid * shape * shape / (2.0 * tt);
    const double P = pile * 0.5 * mi * (mi + mu) * rho_g * solid * hR * hR * sa * wedge * shape +
                     pile * 0.5 * (mi + mu) * rho_g * solid * hR * hR * ca / ta * shape +
                     hR * h * rho_g * (sa + mu * ca) / sa;
    r.H_R = w * P / (ca - mu * sa);
    r.H_L = pile * r.xi * w * hR * shape *
            (0.5 * hR * rho_g * solid * (wedge + std::tan(ph) * shape) + rb.cohesion);
    require(sa - mu * ca > 0, "ice-structure friction mu",
            "< tan(alpha) = " + str(ta) + " for the block-turning term H_T", mu);
    r.H_T = 1.5 * w * h * h * rho_g * ca / (sa - mu * ca);
    const double reduction = 1.0 - r.H_B / (ice.sigma_f * r.l_c * h);
    require(reduction > 0, "the breaking load ratio H_B/(sigma_f l_c h)", "< 1", 1.0 - reduction);
    r.amplification = 1.0 / reduction;
    r.H = (r.H_B + r.H_P + r.H_R + r.H_L + r.H_T) * r.amplification;
    // Vertical (floe, docs/iso.md): H_B = xi x (vertical edge load), and
    // the slope carries the weight of the ride-up sheet (length h_R/sin a).
    r.V_B = r.H_B / r.xi;
    r.V_R = rho_g * h * hR / sa * w;
    r.V   = r.V_B + r.V_R;
    return r;
  }

  RalstonResult ralston(const IceSheet &ice, const Cone &cone, double h_r, RalstonYield yield)
  {
    validate(ice);
    validate(cone);
    require(std::isfinite(h_r) && h_r >= 0, "ride-up ice thickness h_r (m)", ">= 0", h_r);

    const double a = radians(cone.alpha);
    const double sa = std::sin(a), ca = std::cos(a), ta = std::tan(a);
    const double mu = cone.mu, w = cone.w, h = ice.h;

    RalstonResult r;
    r.Y = yield == RalstonYield::tresca ? 2.711 : 3.422;
    // Ralston's G uses the water density (the foundation is buoyancy);
    // IceFloe's IEC module uses the ice density here (docs/iso.md).
    r.G = ice.rho_w * ice.g * w * w / (4.0 * ice.sigma_f * h);
    r.x = 1.0 + 1.0 / std::sqrt(3.0 * r.G + 0.5 * r.Y);
    // Complete elliptic integrals with modulus k = sin(alpha), as in IceFloe's
    // IEC module (which uses the Abramowitz-Stegun 17.3.34/36 fits).
    r.k_K = std::comp_ellint_1(sa);
    r.k_E = std::comp_ellint_2(sa);
    r.g_R = (sa + a / ca) / (2.0 * mu * a * ca + 0.5 * pi * sa * sa);
    r.f   = sa + mu * r.k_K * ca;
    require(1.0 - r.g_R * mu > 0, "ice-structure friction mu",
            "< 1/g = " + str(1.0 / r.g_R) + " for Ralston's method at this cone angle", mu);

    r.A1 = (1.0 + r.Y * r.x * std::log(r.x)) / (3.0 * (r.x - 1.0));
    r.A2 = (r.x - 1.0) * (r.x + 2.0) / 12.0;
    r.A3 = (ta + mu * (r.k_E - r.f * r.g_R * ca)) / (4.0 * sa);
    r.A4 = ta / (1.0 - r.g_R * mu);
    // B1, B2 from vertical equilibrium (floe's derivation, docs/iso.md): the
    // cone carries the plate's vertical collapse load and the weight of the
    // ride-up ice on the front half of the cone, pi (w^2 - w_T^2) h_r / (8 cos a).
    r.B1 = 1.0 / r.A4;
    r.B2 = pi / (8.0 * ca) - r.A3;

    const double ride = ice.rho_i * ice.g * h_r * (w * w - cone.w_T * cone.w_T);
    r.V_plate  = r.A1 * ice.sigma_f * h * h + r.A2 * ice.rho_w * ice.g * h * w * w;
    r.H_break  = r.A4 * r.V_plate;
    r.H_rideup = r.A4 * r.A3 * ride;
    r.H        = r.H_break + r.H_rideup;
    r.V        = r.B1 * r.H + r.B2 * ride;
    return r;
  }

  BreakingPeriod breaking_period(const IceSheet &ice, double v)
  {
    require(std::isfinite(v) && v > 0, "ice speed v (m/s)", "> 0", v);
    BreakingPeriod p;
    p.L_c = characteristic_length(ice);
    // Semi-infinite beam on an elastic foundation loaded at its end: the
    // moment peaks at beta x = pi/4 with beta = 1/(sqrt(2) L_c).
    p.L_b      = pi * std::sqrt(2.0) / 4.0 * p.L_c;
    p.T_beam   = p.L_b / v;
    p.T_K_low  = p.K_low * ice.h / v;
    p.T_K_high = p.K_high * ice.h / v;
    return p;
  }
} // namespace floe::iso
