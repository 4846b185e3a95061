// floe iso: the ISO 19906 formulas of iso/ice_actions.h on the command line.
// Every input is printed with its unit (defaults marked), then each term.
#include "apps/iso_command.h"
#include "apps/option_number.h"

#include "iso/ice_actions.h"
#include "simulation/json.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace floe::apps
{
  const char *iso_usage =
    R"(floe iso — ISO 19906 ice actions (docs/iso.md: formulas, sources, what is unverified)

  floe iso crushing --h M --w M [--CR PA] [--h1 M] [--edition 2010|2019] [--json]
      global crushing load on a vertical structure, F_G = p_G h w with
      p_G = C_R (h/h1)^n (w/h)^m (+ f_AR in the 2019 edition); C_R default 2.8e6
      (Arctic; 2.4e6 sub-Arctic, 1.8e6 temperate), 2010 form by default (the
      paper's 988.2 kN for h = 0.18, w = 1.2)
  floe iso cone --h M --sigma-f PA --E PA --w M [--wT M] [--alpha DEG] [--mu MU]
                [--method croasdale|ralston|both] [--v M/S] [--json]
      level ice on an upward-breaking cone: horizontal and vertical loads of the
      Croasdale (ISO) and Ralston methods, breaking length and load period.
      ice:      --nu (0.3) --rho-i KG/M3 (900) --rho-w KG/M3 (1025) --g (9.81)
      cone:     --wT top diameter (0) --alpha from horizontal (60) --mu (0.1)
      Croasdale: --hR rubble/ride-up height (default: up to the cone top,
                 (w - wT)/2 tan(alpha), needs --wT) --porosity (0.3) --theta DEG
                 rubble slope (40) --phi DEG rubble friction (45) --mu-i ice-ice
                 friction (0.1) --cohesion PA (0) --no-rubble (ride-up sheet only)
                 --2d (breaking width w instead of w + pi^2 L_c/4)
      Ralston:  --hr ride-up ice thickness (default h) --yield tresca|johansen
  Units are SI (m, Pa, kg/m^3, m/s), angles in degrees.
)";

  namespace
  {
    using floe::simulation::JsonObject;
    namespace fi = floe::iso;

    struct Args
    {
      std::string                        what;
      std::map<std::string, std::string> values;
      std::set<std::string>              flags;
      bool                               json = false;
    };

    const std::set<std::string> value_options = {
      "--h", "--w", "--CR", "--h1", "--edition", "--sigma-f", "--E", "--nu", "--rho-i", "--rho-w",
      "--g", "--wT", "--alpha", "--mu", "--method", "--v", "--hR", "--porosity", "--theta", "--phi",
      "--mu-i", "--cohesion", "--hr", "--yield"};
    const std::set<std::string> flag_options = {"--no-rubble", "--2d"};

    Args parse(int argc, char **argv)
    {
      Args a;
      for (int k = 2; k < argc; ++k)
        {
          const std::string s = argv[k];
          if (s == "--json")
            a.json = true;
          else if (value_options.count(s))
            {
              if (k + 1 >= argc)
                throw std::invalid_argument(s + " needs a value");
              a.values[s] = argv[++k];
            }
          else if (flag_options.count(s))
            a.flags.insert(s);
          else if (!s.empty() && s[0] == '-')
            throw std::invalid_argument("floe iso: unknown option '" + s + "' (floe iso --help)");
          else if (a.what.empty())
            a.what = s;
          else
            throw std::invalid_argument("floe iso: unexpected argument '" + s + "' (floe iso --help)");
        }
      return a;
    }

    /// A number option; `given` says whether it came from the command line.
    double number(const Args &a, const std::string &name, bool required, double fallback,
                  bool *given = nullptr)
    {
      const auto it = a.values.find(name);
      if (given)
        *given = it != a.values.end();
      if (it == a.values.end())
        {
          if (required)
            throw std::invalid_argument("floe iso " + a.what + " needs " + name + " (floe iso --help)");
          return fallback;
        }
      return parse_option_number(name, it->second);
    }

    std::string choice(const Args &a, const std::string &name, const std::set<std::string> &allowed,
                       const std::string &fallback)
    {
      const auto it = a.values.find(name);
      if (it == a.values.end())
        return fallback;
      if (!allowed.count(it->second))
        {
          std::string list;
          for (const auto &s : allowed)
            list += (list.empty() ? "" : "|") + s;
          throw std::invalid_argument(name + " is one of " + list + ", got '" + it->second + "'");
        }
      return it->second;
    }

    /// One input line: name = value unit   meaning [(default)]
    struct Printer
    {
      std::ostream &o;
      void in(const std::string &name, double v, const std::string &unit, const std::string &meaning,
              bool given = true)
      {
        std::ostringstream val;
        val << std::setprecision(6) << v << (unit.empty() ? "" : " " + unit);
        o << "  " << std::left << std::setw(9) << name << "= " << std::setw(14) << val.str() << meaning
          << (given ? "" : " (default)") << "\n";
      }
      void term(const std::string &name, double v, const std::string &unit, const std::string &meaning)
      {
        in(name, v, unit, meaning);
      }
    };

    int crushing(const Args &a)
    {
      std::ostream &out = a.json ? std::cerr : std::cout;
      fi::CrushingInput in;
      bool              gC = false, gh1 = false;
      in.h  = number(a, "--h", true, 0);
      in.w  = number(a, "--w", true, 0);
      in.C_R = number(a, "--CR", false, fi::C_R_arctic, &gC);
      in.h1 = number(a, "--h1", false, 1.0, &gh1);
      const std::string ed = choice(a, "--edition", {"2010", "2019"}, "2010");
      in.edition = ed == "2019" ? fi::CrushingEdition::iso2019 : fi::CrushingEdition::iso2010;
      const fi::CrushingResult r = fi::global_crushing(in);
      fi::CrushingInput other = in;
      other.edition = ed == "2019" ? fi::CrushingEdition::iso2010 : fi::CrushingEdition::iso2019;
      const fi::CrushingResult r2 = fi::global_crushing(other);

      Printer p{out};
      out << "ISO 19906 global crushing on a vertical structure (A.8.2.4.3; " << ed << " form)\n"
          << "inputs\n";
      p.in("h", in.h, "m", "ice thickness");
      p.in("w", in.w, "m", "structure width");
      p.in("C_R", in.C_R / 1e6, "MPa", "ice strength coefficient", gC);
      p.in("h1", in.h1, "m", "reference thickness", gh1);
      out << "terms\n";
      p.term("n", r.n, "", in.h < 1 ? "-0.50 + h/5 (h < 1 m)" : "-0.30 (h >= 1 m)");
      p.term("m", r.m, "", "width exponent");
      p.term("(h/h1)^n", r.thickness_factor, "", "thickness factor");
      p.term("(w/h)^m", r.width_factor, "", "width factor");
      p.term("f_AR", r.f_AR, "", ed == "2019" ? "exp(-w/3h) sqrt(1 + 5h/w)" : "none in the 2010 form");
      p.term("p_G", r.p_G / 1e6, "MPa", "global pressure");
      p.term("F_G", r.F_G / 1e3, "kN", "global load p_G h w");
      out << "  (" << (ed == "2019" ? "2010" : "2019") << " form: F_G = " << std::setprecision(5)
          << r2.F_G / 1e3 << " kN)\n";
      if (a.json)
        std::cout << JsonObject()
                       .add("method", "ISO 19906 global crushing")
                       .add("edition", ed)
                       .add("inputs", JsonObject().add("h_m", in.h).add("w_m", in.w).add("C_R_Pa", in.C_R).add("h1_m", in.h1))
                       .add("n", r.n)
                       .add("m", r.m)
                       .add("thickness_factor", r.thickness_factor)
                       .add("width_factor", r.width_factor)
                       .add("f_AR", r.f_AR)
                       .add("p_G_Pa", r.p_G)
                       .add("F_G_N", r.F_G)
                       .add("F_G_other_edition_N", r2.F_G)
                       .str()
                  << std::endl;
      return 0;
    }

    int cone(const Args &a)
    {
      std::ostream &out = a.json ? std::cerr : std::cout;
      Printer       p{out};
      std::map<std::string, bool> given;
      auto num = [&](const std::string &name, bool required, double fallback) {
        bool g        = false;
        const double v = number(a, name, required, fallback, &g);
        given[name]   = g;
        return v;
      };

      fi::IceSheet ice;
      ice.h       = num("--h", true, 0);
      ice.sigma_f = num("--sigma-f", true, 0);
      ice.E       = num("--E", true, 0);
      ice.nu      = num("--nu", false, ice.nu);
      ice.rho_i   = num("--rho-i", false, ice.rho_i);
      ice.rho_w   = num("--rho-w", false, ice.rho_w);
      ice.g       = num("--g", false, ice.g);
      fi::Cone c;
      c.w     = num("--w", true, 0);
      c.w_T   = num("--wT", false, 0.0);
      c.alpha = num("--alpha", false, c.alpha);
      c.mu    = num("--mu", false, c.mu);
      fi::validate(ice); // bounds first, before any default that depends on them
      fi::validate(c);
      const std::string method = choice(a, "--method", {"croasdale", "ralston", "both"}, "both");
      const bool        do_c = method != "ralston", do_r = method != "croasdale";
      const double      v    = num("--v", false, 0.0);

      fi::CroasdaleRubble rb = fi::rubble_to_cone_top(c);
      if (do_c)
        {
          rb.h_R      = num("--hR", !(c.w_T > 0), rb.h_R);
          rb.porosity = num("--porosity", false, rb.porosity);
          rb.theta    = num("--theta", false, rb.theta);
          rb.phi      = num("--phi", false, rb.phi);
          rb.mu_i     = num("--mu-i", false, rb.mu_i);
          rb.cohesion = num("--cohesion", false, rb.cohesion);
          rb.rubble   = !a.flags.count("--no-rubble");
          rb.three_d  = !a.flags.count("--2d");
        }
      const double h_r = do_r ? num("--hr", false, ice.h) : 0.0;
      const std::string yield = choice(a, "--yield", {"tresca", "johansen"}, "tresca");

      // Everything is computed (and checked) before anything is printed.
      const fi::RalstonYield ry = yield == "johansen" ? fi::RalstonYield::johansen : fi::RalstonYield::tresca;
      const fi::CroasdaleResult rc = do_c ? fi::croasdale(ice, c, rb) : fi::CroasdaleResult{};
      const fi::RalstonResult   rr = do_r ? fi::ralston(ice, c, h_r, ry) : fi::RalstonResult{};
      const fi::BreakingPeriod  bp = v > 0 ? fi::breaking_period(ice, v) : fi::BreakingPeriod{};
      if (given["--v"] && !(v > 0))
        fi::breaking_period(ice, v); // throws: the speed must be > 0

      out << "ISO 19906 level ice on an upward-breaking cone (A.8.2.4.4)\n" << "inputs\n";
      p.in("h", ice.h, "m", "ice thickness");
      p.in("sigma_f", ice.sigma_f / 1e6, "MPa", "flexural strength");
      p.in("E", ice.E / 1e9, "GPa", "ice elastic modulus");
      p.in("nu", ice.nu, "", "ice Poisson's ratio", given["--nu"]);
      p.in("rho_i", ice.rho_i, "kg/m^3", "ice density", given["--rho-i"]);
      p.in("rho_w", ice.rho_w, "kg/m^3", "water density", given["--rho-w"]);
      p.in("g", ice.g, "m/s^2", "gravity", given["--g"]);
      p.in("w", c.w, "m", "cone waterline diameter");
      p.in("w_T", c.w_T, "m", "cone top diameter", given["--wT"]);
      p.in("alpha", c.alpha, "deg", "cone angle from horizontal", given["--alpha"]);
      p.in("mu", c.mu, "", "ice-cone friction", given["--mu"]);
      if (v > 0)
        p.in("v", v, "m/s", "ice speed");

      JsonObject j;
      j.add("method", method);
      j.add("inputs", JsonObject()
                        .add("h_m", ice.h).add("sigma_f_Pa", ice.sigma_f).add("E_Pa", ice.E)
                        .add("nu", ice.nu).add("rho_i_kg_m3", ice.rho_i).add("rho_w_kg_m3", ice.rho_w)
                        .add("g_m_s2", ice.g).add("w_m", c.w).add("w_T_m", c.w_T)
                        .add("alpha_deg", c.alpha).add("mu", c.mu).add("v_m_s", v));

      if (do_c)
        {
          const fi::CroasdaleResult &r = rc;
          out << "Croasdale (ISO 19906 A.8.2.4.4.3; Croasdale and Cammaert 1994)\n";
          p.in("h_R", rb.h_R, "m", given["--hR"] ? "rubble/ride-up height" : "rubble/ride-up height: to the cone top", true);
          if (rb.rubble)
            {
              p.in("e", rb.porosity, "", "rubble porosity", given["--porosity"]);
              p.in("theta", rb.theta, "deg", "rubble slope angle", given["--theta"]);
              p.in("phi", rb.phi, "deg", "rubble friction angle", given["--phi"]);
              p.in("mu_i", rb.mu_i, "", "ice-ice friction", given["--mu-i"]);
              p.in("c", rb.cohesion / 1e3, "kPa", "rubble cohesion", given["--cohesion"]);
            }
          else
            out << "  no rubble pile (--no-rubble): H_P = H_L = 0, H_R is the ride-up sheet only\n";
          p.term("L_c", r.L_c, "m", "characteristic length (E h^3/(12 rho_w g (1-nu^2)))^1/4");
          p.term("xi", r.xi, "", "(sin a + mu cos a)/(cos a - mu sin a)");
          p.term("l_c", r.l_c, "m", rb.three_d ? "crack length w + pi^2 L_c/4 (3D)" : "crack length w (2D)");
          p.term("H_B", r.H_B / 1e3, "kN", "breaking 0.68 xi sigma_f (rho_w g h^5/E)^1/4 l_c");
          p.term("H_P", r.H_P / 1e3, "kN", "pushing the sheet through the rubble");
          p.term("H_R", r.H_R / 1e3, "kN", "pushing the ride-up ice up the slope");
          p.term("H_L", r.H_L / 1e3, "kN", "lifting the rubble on the sheet");
          p.term("H_T", r.H_T / 1e3, "kN", "turning the blocks at the top");
          p.term("factor", r.amplification, "", "1/(1 - H_B/(sigma_f l_c h))");
          p.term("H", r.H / 1e3, "kN", "horizontal global load");
          p.term("V_B", r.V_B / 1e3, "kN", "vertical breaking load H_B/xi");
          p.term("V_R", r.V_R / 1e3, "kN", "ride-up sheet weight rho_i g h h_R w/sin a");
          p.term("V", r.V / 1e3, "kN", "vertical global load V_B + V_R (floe; docs/iso.md)");
          j.add("croasdale", JsonObject()
                               .add("h_R_m", rb.h_R).add("porosity", rb.porosity).add("theta_deg", rb.theta)
                               .add("phi_deg", rb.phi).add("mu_i", rb.mu_i).add("cohesion_Pa", rb.cohesion)
                               .add("rubble", rb.rubble ? "yes" : "no").add("three_d", rb.three_d ? "yes" : "no")
                               .add("L_c_m", r.L_c).add("xi", r.xi).add("l_c_m", r.l_c)
                               .add("H_B_N", r.H_B).add("H_P_N", r.H_P).add("H_R_N", r.H_R)
                               .add("H_L_N", r.H_L).add("H_T_N", r.H_T).add("amplification", r.amplification)
                               .add("H_N", r.H).add("V_B_N", r.V_B).add("V_R_N", r.V_R).add("V_N", r.V));
        }
      if (do_r)
        {
          const fi::RalstonResult &r = rr;
          out << "Ralston (plastic limit; ISO 19906 A.8.2.4.4.2, IEC 61400-3 Annex E)\n";
          p.in("h_r", h_r, "m", "ride-up ice thickness", given["--hr"]);
          p.term("Y", r.Y, "", yield + " yield criterion");
          p.term("G", r.G, "", "rho_w g w^2/(4 sigma_f h)");
          p.term("x", r.x, "", "1 + (3G + Y/2)^-1/2");
          p.term("E(k)", r.k_E, "", "complete elliptic integral, k = sin a");
          p.term("K(k)", r.k_K, "", "complete elliptic integral, k = sin a");
          p.term("g", r.g_R, "", "(sin a + a/cos a)/(2 mu a cos a + pi/2 sin^2 a)");
          p.term("f", r.f, "", "sin a + mu K cos a");
          p.term("A1", r.A1, "", "(1 + Y x ln x)/(3(x-1))");
          p.term("A2", r.A2, "", "(x-1)(x+2)/12");
          p.term("A3", r.A3, "", "(tan a + mu(E - f g cos a))/(4 sin a)");
          p.term("A4", r.A4, "", "tan a/(1 - mu g)");
          p.term("B1", r.B1, "", "1/A4 (floe, unverified)");
          p.term("B2", r.B2, "", "pi/(8 cos a) - A3 (floe, unverified)");
          p.term("V_plate", r.V_plate / 1e3, "kN", "A1 sigma_f h^2 + A2 rho_w g h w^2");
          p.term("H_break", r.H_break / 1e3, "kN", "A4 V_plate");
          p.term("H_rideup", r.H_rideup / 1e3, "kN", "A4 A3 rho_i g h_r (w^2 - w_T^2)");
          p.term("H", r.H / 1e3, "kN", "horizontal global load");
          p.term("V", r.V / 1e3, "kN", "vertical global load B1 H + B2 rho_i g h_r (w^2 - w_T^2)");
          j.add("ralston", JsonObject()
                             .add("h_r_m", h_r).add("yield", yield).add("Y", r.Y).add("G", r.G).add("x", r.x)
                             .add("E_k", r.k_E).add("K_k", r.k_K).add("g", r.g_R).add("f", r.f)
                             .add("A1", r.A1).add("A2", r.A2).add("A3", r.A3).add("A4", r.A4)
                             .add("B1", r.B1).add("B2", r.B2).add("V_plate_N", r.V_plate)
                             .add("H_break_N", r.H_break).add("H_rideup_N", r.H_rideup)
                             .add("H_N", r.H).add("V_N", r.V));
        }
      if (v > 0)
        {
          const fi::BreakingPeriod &b = bp;
          out << "load period (bending failures; docs/iso.md)\n";
          p.term("L_c", b.L_c, "m", "characteristic length");
          p.term("L_b", b.L_b, "m", "2D beam break length pi sqrt(2)/4 L_c");
          p.term("T_beam", b.T_beam, "s", "L_b / v");
          p.term("f_beam", 1 / b.T_beam, "Hz", "v / L_b");
          p.term("T_K", b.T_K_low, "s", "K h / v with K = 4 (IEC 61400-3 range 4-7)");
          p.term("T_K", b.T_K_high, "s", "K h / v with K = 7");
          j.add("period", JsonObject()
                            .add("L_c_m", b.L_c).add("L_b_m", b.L_b).add("T_beam_s", b.T_beam)
                            .add("K_low", b.K_low).add("K_high", b.K_high)
                            .add("T_K_low_s", b.T_K_low).add("T_K_high_s", b.T_K_high));
        }
      else
        out << "(give --v ICE_SPEED for the breaking length and the load period)\n";
      if (a.json)
        std::cout << j.str() << std::endl;
      return 0;
    }
  } // namespace

  int iso_command(int argc, char **argv)
  {
    try
      {
        for (int k = 2; k < argc; ++k)
          if (std::string(argv[k]) == "--help" || std::string(argv[k]) == "-h")
            {
              std::cout << iso_usage;
              return 0;
            }
        const Args a = parse(argc, argv);
        if (a.what == "crushing")
          return crushing(a);
        if (a.what == "cone")
          return cone(a);
        std::cerr << iso_usage;
        throw std::invalid_argument(a.what.empty() ? "floe iso needs crushing or cone"
                                                   : "floe iso: unknown calculation '" + a.what +
                                                       "' (crushing or cone)");
      }
    catch (const std::invalid_argument &e)
      {
        std::cerr << "floe: input error: " << e.what() << std::endl;
        return 2;
      }
  }
} // namespace floe::apps
