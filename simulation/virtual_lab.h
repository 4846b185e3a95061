// The virtual lab of paper §3: a bonded HCP specimen between rigid walls.
//  - uniaxial compression (§3.2): lower plate fixed, upper plate moving
//    down; sigma = F / a^2, eps = dl / l, E_c from the linear part (eq 11);
//  - three-point bending (§3.3): two support rollers, one indenter at
//    mid-span; E_b = l^3 F / (4 a^4 da) (eq 19), sigma_b = 3 F L / (2 b h^2);
//  - uniaxial tension (not in the paper): two grips at the specimen's ends
//    along Loading/Tension axis, one held, one pulled at Speed; sigma_t =
//    F / A, E_t from the linear part as eq 11 does. The paper calibrates in
//    compression and bending only, but a wedge (a cone's front) splits a
//    sheet by in-plane tension, which neither test loads: this one measures
//    the lattice's tensile strength in the sheet's plane, along its rows or
//    across them.
//
// The grips are particles::VelocityBand's: each prescribes the mean velocity
// of its nodes (zero, or Speed along the axis) and leaves their relative
// motion free, so it pulls every node with the same force per unit mass: a
// uniform traction over its depth, with the mean displacement controlled.
// A clamp that fixed every node's velocity would stop the ends from
// narrowing, and the stress it concentrates at the grip would break the
// specimen there first.
#pragma once

#include "contact/walls.h"
#include "particles/bond_list.h"
#include "particles/particle_storage.h"
#include "particles/velocity_band.h"
#include "simulation/parameters.h"

#include <array>
#include <string>
#include <vector>

namespace floe::simulation
{
  /// What the lab test knows about its specimen once it is built.
  struct LabGeometry
  {
    std::size_t loading_wall = 0; ///< the moving plate / indenter
    double      length0 = 0.0;    ///< uniaxial: initial plate gap l; tension: grip centroids' distance (m)
    double      area    = 0.0;    ///< uniaxial: loaded section a^2 (m^2)
    particles::Vec3 axis = particles::Vec3::UnitZ(); ///< uniaxial: the loading axis
    /// Tension: the fixed grip [0] and the moving grip [1].
    std::array<particles::VelocityBand, 2> grips;
    double      width = 0.0, height = 0.0, span = 0.0; ///< bending: b, h, L
    std::vector<std::uint32_t> mid_section; ///< particles for lateral strain
    double      lateral0 = 0.0;   ///< initial mean lateral distance (m)
  };

  /// Build the specimen (particles and bonds) and the walls for the test.
  LabGeometry build_lab(const CaseParameters &c, particles::ParticleStorage &p,
                        particles::BondList &bonds, contact::Walls &walls);

  /// Load (N) on and displacement (m) of the loading wall, both positive
  /// in the loading sense.
  double lab_load(const LabGeometry &g, const contact::Walls &walls);
  double lab_displacement(const LabGeometry &g, const contact::Walls &walls);
  /// Tension: prescribe the grips' mean velocities for this step (after
  /// every force, before the integration).
  void constrain_grips(const CaseParameters &c, LabGeometry &g, particles::ParticleStorage &p,
                       double dt);
  /// Uniaxial: lateral strain of the middle third (mean distance from the axis).
  double lab_lateral_strain(const LabGeometry &g, const particles::ParticleStorage &p);

  struct LabResult
  {
    LabTest     test;
    // uniaxial
    double compressive_modulus  = 0.0; ///< E_c (Pa), eq 11
    double poissons_ratio       = 0.0;
    double compressive_strength = 0.0; ///< sigma_c (Pa), peak stress
    // bending
    double flexural_modulus     = 0.0; ///< E_b (Pa), eq 19
    double flexural_strength    = 0.0; ///< sigma_b (Pa)
    // tension
    double tensile_modulus      = 0.0; ///< E_t (Pa), as eq 11
    double tensile_strength     = 0.0; ///< sigma_t (Pa), peak stress
    // all
    double peak_load            = 0.0; ///< N
    double displacement_at_peak = 0.0; ///< m
    double strain_at_peak       = 0.0;
    double fit_r2               = 0.0;
    std::size_t fit_points      = 0;
  };

  /// Analyse a load-displacement record (and lateral strains, uniaxial).
  LabResult analyse_lab(const CaseParameters &c, const LabGeometry &g,
                        const std::vector<double> &displacement,
                        const std::vector<double> &load,
                        const std::vector<double> &lateral_strain);
} // namespace floe::simulation
