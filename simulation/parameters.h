// Every input of a floe case, declared once with its documentation and unit
// (deal.II ParameterHandler, ASPECT style). SI units throughout.
#pragma once

#include "structure/parameters.h"

#include "particles/bond_list.h"
#include "particles/calibration_formulas.h"
#include "contact/walls.h"
#include "particles/des_contact_law.h"
#include "particles/hydrostatic_water.h"
#include "particles/sph.h"
#include "simulation/rubble_clearing.h"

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
    three_point_bending,
    uniaxial_tension, ///< direct tension between two grips (simulation/virtual_lab.h)
    none ///< a free scene (water tank, floating ice): runs to Time/End time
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
    bool   ice = true;                        ///< Test = none: build the ice block
    std::array<double, 3> position{{0, 0, 0}}; ///< Test = none: its lower corner (m)
    /// Test = none: the block leaves out the spheres reaching into the
    /// vertical cylinder of radius [2] about (x, y) = ([0], [1]); radius 0: none.
    std::array<double, 3> cut_out{{0, 0, 0}};
    /// Test = none: the block's front is cut to a cusp whose apex lies at
    /// (x, y) = ([0], [1]), pointing along +x, with the interior angle [2]
    /// (degrees); angle 0: none.
    std::array<double, 3> cusp{{0, 0, 0}};
    /// Test = none: with a cusp, the distance across the drift between the
    /// apexes of a row of equal cusps (a zigzag front); 0: one cusp.
    double cusp_spacing = 0.0;

    // Particles
    double dem_density = 900.0;
    double sph_density = 0.0;
    particles::DesContactParameters particle_contact;

    // Bonds
    particles::BondParameters bond;

    // Walls (ice-structure contact, eq 9)
    double wall_stiffness_factor = 152.38;
    double wall_friction         = 0.014;
    double water_wall_stiffness  = 5.0; ///< f_w of contact::WaterWallLaw

    // Loading
    double loading_speed     = 0.01;
    std::array<double, 3> pusher_velocity{{0, 0, 0}}; ///< Test = none: sheet driver (m/s)
    double pusher_ramp_time = 0.0; ///< s to reach pusher_velocity
    std::string driver      = "pusher"; ///< Test = none: pusher | band
    double band_depth       = 0.0;      ///< driver band: depth from the far edge (m)
    std::string band_edges  = "far";    ///< driver band: far | far and sides
    /// Test = none: the diagnostic that takes small broken pieces near the
    /// structure out of the run (simulation/rubble_clearing.h).
    RubbleClearingParameters clearing;
    bool   float_ice = false;      ///< start the block at its floating equilibrium
    std::string row_direction = "x"; ///< Test = none: HCP rows along x | y
    std::string lattice = "hcp";     ///< hcp | hcp grains (Test = none) | random
    double      packing_fraction = 0.55; ///< random: solid fraction
    unsigned    packing_seed = 1;        ///< random: seed of the centres
    double      bond_gap = 0.1;          ///< random: bonded gap / D
    double      grain_size = 0.0;    ///< hcp grains: seed spacing (m); 0: 13 D
    unsigned    grain_seed = 1;
    double max_displacement  = 0.01;
    double stop_fraction     = 0.5;
    double span              = 1.0;
    double roller_radius     = 0.02;
    double indenter_radius   = 0.02;
    int    tension_axis      = 0;   ///< uniaxial tension: pulled along x (0), y (1), z (2)
    double grip_depth        = 3.0; ///< uniaxial tension: grip depth / particle diameter

    // SPH (effects "sph" and "sph water"; paper §3.2)
    particles::SphParameters sph;       ///< smoothing length set by the scene
    double sph_smoothing_factor = 1.2;  ///< h / particle spacing

    // Water (effects "hydrostatic water" and "sph water")
    particles::HydrostaticWaterParameters water;
    double water_spacing = 0.0;          ///< SPH water dx (m); 0: the particle diameter
    /// Hydrostatic water: the deep water's inertia under the sheet
    /// (particles/plate_added_mass.h) on cells of this size (0: 4 D).
    bool   plate_added_mass = false;
    double added_mass_cell  = 0.0;
    /// Plate added mass: nodes deeper than this below the level carry less
    /// of it, none below twice this (m; 0: no limit).
    double added_mass_depth = 0.0;
    /// Plate added mass: the grid's room beyond the sheet's plan on every
    /// side, besides one cell and the drift over the run (m).
    double added_mass_margin = 1.0;
    /// Plate added mass: "dense" or "fft" (particles::AddedMassSolver).
    std::string added_mass_solver = "dense";
    std::array<double, 3> water_lower{{0, 0, 0}}, water_upper{{0, 0, 0}};
    std::array<double, 3> tank_lower{{0, 0, 0}}, tank_upper{{0, 0, 0}};
    int tank_layers = 3;

    // Time
    double time_step = 0.0;
    double end_time  = 1.0; ///< Test = none: simulated time (s)
    double safety_factor = 0.8;
    bool   adaptive_sph_step = false; ///< halve dt while the SPH CFL step is below it
    double skin_fraction = 0.1;

    // Output
    std::string output_directory = "output";
    double series_interval   = 2e-4;
    double snapshot_interval = 0.0;
    bool   progress          = true;

    // Checkpoint (docs/reliability.md, "Checkpoint and restart")
    double      checkpoint_interval = 0.0; ///< simulated s between checkpoints; 0: none
    std::string checkpoint_file;           ///< path (Output/Directory joined)
    /// Fingerprint of every parameter that shapes the run (parameter_hash):
    /// a checkpoint is only taken up by the case that wrote it, to this or
    /// a later End time.
    std::string parameter_hash;
    /// The same with Time/End time in it, as floe wrote checkpoints until
    /// 2026-12-21: those are taken up by their own End time only.
    std::string parameter_hash_with_end_time;

    bool has(const std::string &effect) const { return effects.count(effect) > 0; }
    // Structure (effect "structure"): the deal.II model of subsection
    // Structure, coupled to the particles through its contact groups.
    structure::StructureParameters structure;
    unsigned int          coupling_substeps = 1; ///< k particle steps per structure step
    std::array<double, 3> moment_point{{0, 0, 0}}; ///< ice-load moments about it (m)
    bool                  ice_load_csv = false;    ///< also write ice_load.csv

    // Ice: the sea ice the sheet stands for (calibration targets, ISO inputs)
    double ice_thickness = 0.0;      ///< h (m); 0: Specimen/Size as given
    unsigned int sheet_layers = 0;   ///< HCP layers of the sheet (Ice/Thickness > 0)
    particles::IceProperties ice_properties;
    std::string ice_calibration = "none"; ///< none|paper|floe-fit|floe
    double ice_moment_contribution = 0.0; ///< beta of Calibration = floe
    std::string ice_bending_section = "lab"; ///< Calibration = floe: lab | sheet

    // Field reference: what a field run is compared with (paper §5, ISO 19906)
    struct FieldReference
    {
      double measured_maximum_load = 0, measured_period = 0; ///< N, s; 0: none
      std::string iso = "none";                              ///< none|cone|vertical
      double waterline_diameter = 0, top_diameter = 0, cone_angle = 60; ///< m, m, deg
      double crushing_coefficient = 2.8e6;                   ///< C_R (Pa)
      double analysis_start = -1, smoothing_window = 0.1;    ///< s
      double hold_time = 0.05; ///< s, the held maximum's window (Hold time)
      std::string load_record = "sample";                    ///< sample|interval mean
      /// The sheet's failure events ahead of the structure (analysis/failure_events.h).
      std::size_t failure_event_bonds = 20;
      double      failure_event_gap = 0.1, failure_reach = 0; ///< s, m (0: any distance)
    } field;

    bool is_lab() const { return test != LabTest::none; }
    /// Any SPH: the DS parts ("sph") or SPH water.
    bool has_sph() const { return has("sph") || has("sph water"); }
    /// DES law between particles (f_s = 1, friction mu_b).
    particles::DesContactLaw particle_law() const;
    /// Penalty law at walls and structures (f_s k_n, friction mu).
    particles::DesContactLaw wall_law() const;
    /// The analytic walls' law on SPH water (Walls/Water stiffness factor,
    /// the water spacing, gravity).
    contact::WaterWallLaw water_wall_law() const;
    /// SPH mass of a DS particle, m_SPH = rho_SPH pi D^3 / 6.
    double sph_mass() const;
  };

  /// Declare every parameter (with documentation and unit) in prm.
  void declare_parameters(dealii::ParameterHandler &prm);

  /// Read a .prm file, apply "Section/Entry=value" overrides, check every
  /// value and return the case. Throws InputError naming file and entry.
  CaseParameters read_case(const std::string &file,
                           const std::vector<std::pair<std::string, std::string>> &overrides = {});

  /// Hex fingerprint of the values in prm (after the file and overrides),
  /// the checkpoint settings, Scene/Threads, Output/Progress and Time/End
  /// time left out (set to fixed values in prm). Two cases with the same
  /// fingerprint build the same scene and step it the same way, one of them
  /// perhaps for longer.
  std::string parameter_hash(dealii::ParameterHandler &prm);
  /// The same with Time/End time kept: the fingerprint of the checkpoints
  /// floe wrote until 2026-12-21.
  std::string parameter_hash_with_end_time(dealii::ParameterHandler &prm);

  /// Write every parameter with its documentation (floe --print-parameters).
  void print_parameters(std::ostream &out);

  /// Effects a scene may list, with one line of documentation each.
  const std::vector<std::pair<std::string, std::string>> &known_effects();
} // namespace floe::simulation
