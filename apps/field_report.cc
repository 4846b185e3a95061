#include "apps/field_report.h"

#include "analysis/series_file.h"
#include "iso/ice_actions.h"
#include "simulation/json.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace floe::apps
{
  namespace
  {
    std::vector<double> sum_columns(const analysis::SeriesFile &s,
                                    const std::vector<std::string> &groups, const std::string &suffix)
    {
      std::vector<double> total;
      for (const auto &g : groups)
        {
          const auto &v = s.column(g + suffix);
          if (total.empty())
            total.assign(v.size(), 0.0);
          for (std::size_t i = 0; i < v.size() && i < total.size(); ++i)
            total[i] += v[i];
        }
      return total;
    }

    /// How far the spectrum's period stands out, and whether it is an end of
    /// the band (then it is no period found: analysis/ice_load_analysis.h).
    void print_spectrum_peak(std::ostream &out, const analysis::LoadAnalysis &h)
    {
      out << "  " << std::left << std::setw(26) << "spectrum's peak ratio" << std::right;
      if (h.spectrum_peak_ratio > 0)
        out << std::setw(10) << std::setprecision(3) << h.spectrum_peak_ratio
            << std::setprecision(4) << "      over the next local peak";
      else
        out << "   the only local peak";
      if (h.spectrum_peak_at_band_edge)
        out << (h.period_from_spectrum * h.frequency.front() > 0.999
                  ? "; at the band's low end (two cycles in the record): a trend or a longer period, not a period found"
                  : "; at the band's high end");
      out << "\n";
    }

    /// The sheet's failure events and the period they give, beside the
    /// measured period.
    void print_failures(std::ostream &out, const FieldReport &r,
                        const simulation::CaseParameters &c)
    {
      if (!r.has_structure_front)
        {
          out << "  sheet failures: not counted (the run recorded no structure front)\n";
          return;
        }
      const auto &f = r.failures;
      out << "  sheet failures ahead of the structure (front " << r.structure_front
          << " m along the drift; >= " << c.field.failure_event_bonds << " bonds, gap "
          << c.field.failure_event_gap << " s";
      if (c.field.failure_reach > 0)
        out << ", within " << c.field.failure_reach << " m";
      out << "): " << f.events.size() << "\n";
      for (const auto &e : f.events)
        out << "    t = " << e.start << " s: " << e.bonds << " bonds, " << e.median_distance
            << " m ahead (" << e.nearest << " .. " << e.farthest << ")\n";
      if (f.events.size() >= 3)
        {
          out << "  " << std::left << std::setw(26) << "period from the failures" << std::right
              << std::setw(10) << f.period << " s   ";
          if (c.field.measured_period > 0)
            out << "measured " << std::setw(8) << c.field.measured_period << " s ("
                << relative_error(f.period, c.field.measured_period) << "); ";
          out << "mean " << f.mean_interval << " s, scatter " << 100 * f.scatter << "%\n";
        }
    }
  } // namespace

  std::string relative_error(double value, double reference)
  {
    if (reference <= 0)
      return "-";
    std::ostringstream s;
    s << std::showpos << std::fixed << std::setprecision(1) << 100.0 * (value / reference - 1.0)
      << "%";
    return s.str();
  }

  FieldReport report_field_run(const simulation::CaseParameters &c, std::ostream &out)
  {
    FieldReport r = analyse_field_run(c);
    print_field_report(out, r, c);
    write_field_report(r, c);
    return r;
  }

  FieldReport analyse_field_run(const simulation::CaseParameters &c)
  {
    FieldReport r;
    r.series_file = c.output_directory + "/series.h5";
    const analysis::SeriesFile s(r.series_file);
    const double v = std::hypot(c.pusher_velocity[0], c.pusher_velocity[1], c.pusher_velocity[2]);
    if (v > 0)
      for (int d = 0; d < 3; ++d)
        r.drift[d] = c.pusher_velocity[d] / v;

    const auto &groups = c.structure.contact_groups;
    const std::vector<double> &t = s.column("time");
    // Field reference/Load record: the sampled force or its interval mean.
    const std::string mean = c.field.load_record == "interval mean" ? "_mean" : "";
    if (!mean.empty())
      for (const auto &g : groups)
        if (!s.has(g + "_Fx_mean"))
          throw std::runtime_error(
            r.series_file + ": no column '" + g + "_Fx_mean' (the ice load's interval mean), " +
            "which Field reference/Load record = interval mean in " + c.file +
            " needs: the run was made by a floe that did not record it; rerun the case, or " +
            "set Load record = sample");
    const auto fx = sum_columns(s, groups, "_Fx" + mean), fy = sum_columns(s, groups, "_Fy" + mean),
               fz = sum_columns(s, groups, "_Fz" + mean);
    const auto mx = sum_columns(s, groups, "_Mx"), my = sum_columns(s, groups, "_My"),
               mz = sum_columns(s, groups, "_Mz");
    std::vector<double> along(t.size());
    for (std::size_t i = 0; i < t.size(); ++i)
      {
        along[i] = fx[i] * r.drift[0] + fy[i] * r.drift[1] + fz[i] * r.drift[2];
        r.max_downward = std::max(r.max_downward, -fz[i]);
        r.max_upward = std::max(r.max_upward, fz[i]);
        r.max_moment = std::max(r.max_moment, std::sqrt(mx[i] * mx[i] + my[i] * my[i] + mz[i] * mz[i]));
      }
    analysis::LoadAnalysisOptions o;
    o.start_time = c.field.analysis_start;
    o.smoothing_window = c.field.smoothing_window;
    o.hold_time = c.field.hold_time;
    r.horizontal = analysis::analyse_load(t, along, o);
    r.structure_front = s.result("structure_front", std::nan(""));
    r.has_structure_front = std::isfinite(r.structure_front);
    if (r.has_structure_front)
      {
        const auto &b = s.bond_breaks();
        std::vector<double> along_drift(b.time.size());
        for (std::size_t k = 0; k < b.time.size(); ++k)
          along_drift[k] = b.x[k] * r.drift[0] + b.y[k] * r.drift[1] + b.z[k] * r.drift[2];
        analysis::FailureEventOptions fo;
        fo.front = r.structure_front;
        fo.reach = c.field.failure_reach;
        fo.gap = c.field.failure_event_gap;
        fo.min_bonds = c.field.failure_event_bonds;
        r.failures = analysis::find_failure_events(b.time, along_drift, fo);
      }
    if (s.has("broken_tension"))
      {
        r.broken_tension = s.column("broken_tension").back();
        r.broken_shear = s.column("broken_shear").back();
      }
    for (const auto &name : s.names())
      if (name.size() > 3 && name.compare(name.size() - 3, 3, "_ux") == 0)
        {
          const std::string m = name.substr(0, name.size() - 3);
          if (!s.has(m + "_uy") || !s.has(m + "_uz"))
            continue;
          const auto &ux = s.column(m + "_ux"), &uy = s.column(m + "_uy"), &uz = s.column(m + "_uz");
          MonitorResponse mr;
          mr.name = m;
          std::vector<double> u(t.size());
          for (std::size_t i = 0; i < t.size(); ++i)
            {
              u[i] = ux[i] * r.drift[0] + uy[i] * r.drift[1] + uz[i] * r.drift[2];
              mr.max_displacement = std::max(mr.max_displacement, std::abs(u[i]));
            }
          for (std::size_t i = 1; i + 1 < t.size(); ++i)
            {
              const double h1 = t[i] - t[i - 1], h2 = t[i + 1] - t[i];
              if (h1 <= 0 || h2 <= 0)
                continue;
              const double a = 2.0 * (h1 * u[i + 1] - (h1 + h2) * u[i] + h2 * u[i - 1]) /
                               (h1 * h2 * (h1 + h2));
              mr.max_acceleration = std::max(mr.max_acceleration, std::abs(a));
            }
          // The load's own displacement, without the structure's inertia
          // (analysis/dynamic_amplification.h), over the analysed window.
          mr.compliance_horizontal = s.result(m + "_compliance_horizontal", std::nan(""));
          mr.compliance_vertical = s.result(m + "_compliance_vertical", std::nan(""));
          if (std::isfinite(mr.compliance_horizontal) && std::isfinite(mr.compliance_vertical))
            {
              std::vector<double> quasi_static(t.size());
              for (std::size_t i = 0; i < t.size(); ++i)
                quasi_static[i] = mr.compliance_horizontal * along[i] + mr.compliance_vertical * fz[i];
              try
                {
                  mr.amplification = analysis::dynamic_amplification(t, u, quasi_static, r.horizontal.start);
                  mr.has_amplification = true;
                }
              catch (const std::invalid_argument &)
                {
                  // no load in the window: nothing to compare
                }
            }
          r.monitors.push_back(mr);
        }

    if (c.field.iso != "none")
      {
        iso::IceSheet ice;
        ice.h       = c.ice_thickness;
        ice.sigma_f = c.ice_properties.flexural_strength;
        ice.E       = c.ice_properties.compressive_modulus;
        ice.rho_i   = c.dem_density + c.sph_density;
        ice.rho_w   = c.water.density;
        if (c.field.iso == "cone")
          {
            iso::Cone cone;
            cone.w     = c.field.waterline_diameter;
            cone.w_T   = c.field.top_diameter;
            cone.alpha = c.field.cone_angle;
            cone.mu    = c.wall_friction;
            const auto cr = iso::croasdale(ice, cone, iso::rubble_to_cone_top(cone)); // as `floe iso cone`
            const auto ra = iso::ralston(ice, cone, ice.h);
            r.iso_croasdale_H = cr.H;
            r.iso_croasdale_V = cr.V;
            r.iso_ralston_H = ra.H;
            r.iso_ralston_V = ra.V;
          }
        else
          {
            iso::CrushingInput in;
            in.h   = c.ice_thickness;
            in.w   = c.field.waterline_diameter;
            in.C_R = c.field.crushing_coefficient;
            r.iso_crushing = iso::global_crushing(in).F_G;
          }
        if (v > 0)
          {
            const auto p = iso::breaking_period(ice, v);
            r.iso_period_beam = p.T_beam;
            r.iso_period_K_low = p.T_K_low;
            r.iso_period_K_high = p.T_K_high;
          }
      }
    return r;
  }

  void print_field_report(std::ostream &out, const FieldReport &r,
                          const simulation::CaseParameters &c)
  {
    const auto &h = r.horizontal;
    const double P = c.field.measured_maximum_load, T = c.field.measured_period;
    out << std::setprecision(4) << "ice load on " << c.structure.contact_groups.size()
        << " contact group(s), along the drift, t = " << h.start << " .. " << h.end << " s ("
        << h.peaks.size() << " load peaks; "
        << (c.field.load_record == "interval mean" ? "mean over each" : "sampled every")
        << " series interval):\n";
    const auto row = [&](const std::string &what, double value, const std::string &unit,
                         double ref) {
      out << "  " << std::left << std::setw(26) << what << std::right << std::setw(10) << value
          << " " << std::left << std::setw(4) << unit;
      if (ref > 0)
        out << "  measured " << std::right << std::setw(8) << ref << " " << unit << " ("
            << relative_error(value, ref) << ")";
      out << std::right << "\n";
    };
    row("maximum", h.maximum / 1e3, "kN", P / 1e3);
    if (h.held_maximum > 0)
      {
        std::ostringstream what;
        what << "held for " << c.field.hold_time * 1e3 << " ms";
        row(what.str(), h.held_maximum / 1e3, "kN", P / 1e3);
      }
    if (!h.peaks.empty())
      row("mean of the peaks", h.mean_peak / 1e3, "kN", 0);
    row("time average", h.mean / 1e3, "kN", 0);
    if (h.periodic())
      {
        row("period from the peaks", h.period_from_peaks, "s", T);
        row("period from the spectrum", h.period_from_spectrum, "s", T);
        print_spectrum_peak(out, h);
        out << "  period scatter (std/mean) " << 100 * h.period_scatter << "%\n";
      }
    else
      {
        out << "  period: not periodic (" << h.peaks.size()
            << " load peak(s); a period needs at least 3)";
        if (T > 0)
          out << "; measured " << T << " s";
        out << "\n";
      }
    print_failures(out, r, c);
    out << "  vertical: down " << r.max_downward / 1e3 << " kN, up " << r.max_upward / 1e3
        << " kN; moment " << r.max_moment / 1e3 << " kN m\n";
    out << "  broken bonds: " << r.broken_tension << " tension, " << r.broken_shear << " shear\n";
    for (const auto &m : r.monitors)
      {
        out << "  structure at " << m.name << ": |u| <= " << m.max_displacement * 1e3
            << " mm, |a| <= " << m.max_acceleration << " m/s^2 (along the drift)\n";
        if (m.has_amplification)
          out << "    dynamic amplification " << m.amplification.ratio << " (std of u "
              << m.amplification.displacement_std * 1e3 << " mm against "
              << m.amplification.quasi_static_std * 1e3
              << " mm quasi-static; static compliance " << m.compliance_horizontal * 1e6
              << " mm/kN horizontal, " << m.compliance_vertical * 1e6 << " mm/kN vertical)\n";
        else if (c.structure.model == structure::Model::rigid)
          ; // a rigid structure does not move: nothing to amplify
        else if (!std::isfinite(m.compliance_horizontal))
          out << "    dynamic amplification: not computed (series.h5 holds no static compliance: "
                 "a run of an older floe)\n";
        else
          out << "    dynamic amplification: not computed (no varying load in the analysed "
                 "window)\n";
      }
    if (c.field.iso == "cone")
      out << "ISO 19906 (docs/iso.md): Croasdale H " << r.iso_croasdale_H / 1e3 << " kN, V "
          << r.iso_croasdale_V / 1e3 << " kN; Ralston H " << r.iso_ralston_H / 1e3 << " kN, V "
          << r.iso_ralston_V / 1e3 << " kN\n";
    if (c.field.iso == "vertical")
      out << "ISO 19906 (docs/iso.md): global crushing F_G = p_G h w " << r.iso_crushing / 1e3
          << " kN (C_R " << c.field.crushing_coefficient / 1e6 << " MPa)\n";
    if (r.iso_period_beam > 0)
      out << "  load period: beam break length " << r.iso_period_beam << " s; K h / v "
          << r.iso_period_K_low << " .. " << r.iso_period_K_high << " s (K = 4 .. 7)\n";
  }

  void write_field_report(const FieldReport &r, const simulation::CaseParameters &c)
  {
    const auto &h = r.horizontal;
    simulation::JsonObject peaks;
    for (std::size_t k = 0; k < h.peaks.size(); ++k)
      peaks.add(std::to_string(k), simulation::JsonObject()
                                     .add("time_s", h.peaks[k].time)
                                     .add("load_N", h.peaks[k].raw_value)
                                     .add("smoothed_N", h.peaks[k].value)
                                     .add("prominence_N", h.peaks[k].prominence));
    simulation::JsonObject failures;
    for (std::size_t k = 0; k < r.failures.events.size(); ++k)
      {
        const auto &e = r.failures.events[k];
        failures.add(std::to_string(k), simulation::JsonObject()
                                          .add("start_s", e.start)
                                          .add("end_s", e.end)
                                          .add("bonds", double(e.bonds))
                                          .add("median_distance_m", e.median_distance)
                                          .add("nearest_m", e.nearest)
                                          .add("farthest_m", e.farthest));
      }
    simulation::JsonObject monitors;
    for (const auto &m : r.monitors)
      monitors.add(m.name, simulation::JsonObject()
                             .add("max_displacement_m", m.max_displacement)
                             .add("max_acceleration_m_s2", m.max_acceleration)
                             .add("dynamic_amplification", m.has_amplification ? m.amplification.ratio : 0.0)
                             .add("compliance_horizontal_m_per_N",
                                  m.has_amplification ? m.compliance_horizontal : 0.0)
                             .add("compliance_vertical_m_per_N",
                                  m.has_amplification ? m.compliance_vertical : 0.0));
    simulation::JsonObject j;
    j.add("case", c.file)
      .add("drift", std::vector<std::string>{std::to_string(r.drift[0]), std::to_string(r.drift[1]),
                                             std::to_string(r.drift[2])})
      .add("series", r.series_file)
      .add("load_record", c.field.load_record)
      .add("start_s", h.start)
      .add("end_s", h.end)
      .add("max_load_N", h.maximum)
      .add("time_of_max_s", h.time_of_maximum)
      .add("smoothed_max_N", h.smoothed_maximum)
      .add("held_max_N", h.held_maximum)
      .add("time_of_held_max_s", h.time_of_held_maximum)
      .add("hold_time_s", c.field.hold_time)
      .add("mean_peak_N", h.mean_peak)
      .add("mean_load_N", h.mean)
      .add("period_peaks_s", h.period_from_peaks)
      .add("period_spectrum_s", h.period_from_spectrum)
      .add("spectrum_peak_ratio", h.spectrum_peak_ratio)
      .add_bool("spectrum_peak_at_band_edge", h.spectrum_peak_at_band_edge)
      .add("period_scatter", h.period_scatter)
      .add("smoothing_window_s", c.field.smoothing_window)
      .add("max_downward_N", r.max_downward)
      .add("max_upward_N", r.max_upward)
      .add("max_moment_Nm", r.max_moment)
      .add("broken_tension", r.broken_tension)
      .add("broken_shear", r.broken_shear)
      .add("measured_max_load_N", c.field.measured_maximum_load)
      .add("measured_period_s", c.field.measured_period)
      .add("iso", c.field.iso)
      .add("iso_croasdale_H_N", r.iso_croasdale_H)
      .add("iso_croasdale_V_N", r.iso_croasdale_V)
      .add("iso_ralston_H_N", r.iso_ralston_H)
      .add("iso_ralston_V_N", r.iso_ralston_V)
      .add("iso_crushing_N", r.iso_crushing)
      .add("iso_period_beam_s", r.iso_period_beam)
      .add("iso_period_K4_s", r.iso_period_K_low)
      .add("iso_period_K7_s", r.iso_period_K_high)
      .add("peaks", peaks)
      .add("structure_front_m", r.has_structure_front ? r.structure_front : 0.0)
      .add("failure_events", failures)
      .add("period_failures_s", r.failures.period)
      .add("failure_mean_interval_s", r.failures.mean_interval)
      .add("failure_scatter", r.failures.scatter)
      .add("monitors", monitors);
    std::ofstream(c.output_directory + "/ice_load_analysis.json") << j.str() << "\n";
    std::ofstream csv(c.output_directory + "/ice_load_spectrum.csv");
    csv << "frequency_Hz,amplitude_N\n" << std::setprecision(8);
    for (std::size_t k = 0; k < h.frequency.size(); ++k)
      csv << h.frequency[k] << ',' << h.amplitude[k] << '\n';
  }
} // namespace floe::apps
