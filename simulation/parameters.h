// Every input of a floe case, declared once with its documentation and unit
// (deal.II ParameterHandler, ASPECT style). SI units throughout.
#pragma once

#include "particles/bond_list.h"
#include "particles/des_contact_law.h"

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace floe::simulation
{
  enum class LabTest
  {
    uniaxial_compression,
    three_point_bending
  };

  struct CaseParameters
  {
    std::string file; ///< where these came from (for messages)

    // Scene
    std::set<std::string> effects;
    LabTest               test = LabTest::uniaxial_compression;
    unsigned int          threads = 0;

    // Specimen
    std::array<double, 3> size{{0.2, 0.2, 0.5}};
    double diameter = 0.02;

    // Particles
    double dem_density = 900.0;
    double sph_density = 0.0;
    particles::DesContactParameters particle_contact;

    // Bonds
    particles::BondParameters bond;

    // Walls (ice-structure contact, eq 9)
    double wall_stiffness_factor = 152.38;
    double wall_friction         = 0.014;

    // Loading
    double loading_speed     = 0.01;
    double max_displacement  = 0.01;
    double stop_fraction     = 0.5;
    double span              = 1.0;
    double roller_radius     = 0.02;
    double indenter_radius   = 0.02;

    // Time
    double time_step = 0.0;
    double safety_factor = 0.8;
    double skin_fraction = 0.1;

    // Output
    std::string output_directory = "output";
    double series_interval   = 2e-4;
    double snapshot_interval = 0.0;
    bool   progress          = true;

    bool has(const std::string &effect) const { return effects.count(effect) > 0; }
    /// DES law between particles (f_s = 1, friction mu_b).
    particles::DesContactLaw particle_law() const;
    /// Penalty law at walls and structures (f_s k_n, friction mu).
    particles::DesContactLaw wall_law() const;
    /// SPH mass of a DS particle, m_SPH = rho_SPH pi D^3 / 6.
    double sph_mass() const;
  };

  /// Declare every parameter (with documentation and unit) in prm.
  void declare_parameters(dealii::ParameterHandler &prm);

  /// Read a .prm file, apply "Section/Entry=value" overrides, check every
  /// value and return the case. Throws InputError naming file and entry.
  CaseParameters read_case(const std::string &file,
                           const std::vector<std::pair<std::string, std::string>> &overrides = {});

  /// Write every parameter with its documentation (floe --print-parameters).
  void print_parameters(std::ostream &out);

  /// Effects a scene may list, with one line of documentation each.
  const std::vector<std::pair<std::string, std::string>> &known_effects();
} // namespace floe::simulation
