// Hexagonal-close-packed lattice of equal spheres filling a box, and the
// bonds between every touching pair (paper §3.2: "hexagonal close packing").
#pragma once

#include "particles/bond_list.h"
#include "particles/particle_storage.h"

#include <array>

namespace floe::particles
{
  struct HcpBox
  {
    Vec3   lower = Vec3::Zero();   ///< box corner (m)
    Vec3   upper = Vec3::Ones();   ///< opposite corner (m)
    double diameter = 0.02;        ///< sphere diameter D (m)
    int    stacking_axis = 2;      ///< axis normal to the close-packed layers
    /// Axis of the close-packed rows within a layer; -1: the axis after
    /// stacking_axis (x for layers normal to z). The lattice breaks most
    /// easily along its rows, so this is a choice of the weak directions.
    int    row_axis = -1;
  };

  /// Sphere centres of an ABAB... HCP lattice whose centres lie inside the
  /// box (spheres on the faces overhang by r, as in the paper's specimens:
  /// 0.2 x 0.2 x 0.5 m at D = 20 mm gives 3,906 spheres).
  std::vector<Vec3> hcp_positions(const HcpBox &box);

  /// A sheet of HCP grains (Specimen/Lattice = hcp grains): the box's plan
  /// (layers normal to z) is cut into the Voronoi cells of seeds on a
  /// jittered square grid of spacing `grain_size`, and each cell is filled
  /// with the HCP lattice (the same layer heights) turned about z by its own
  /// random angle in [0, 60 deg) and shifted by a random offset. Where two
  /// grains meet, of any two centres closer than `min_distance` x D the later
  /// is dropped. Why: a single lattice breaks along its close-packed rows,
  /// whichever way they lie (docs/validation.md, "The lattice's rows"); in
  /// grains a crack must turn at every grain boundary, as the in-plane
  /// isotropy of level ice asks. Bond the result with a tolerance that
  /// reaches across the boundaries' gaps (bond_touching_pairs). The same
  /// seed gives the same sheet.
  struct HcpGrains
  {
    double       grain_size   = 1.0;  ///< seed spacing g (m)
    unsigned     seed         = 1;    ///< of the angles, offsets and jitter
    double       min_distance = 0.98; ///< closest centres across a boundary / D
  };
  std::vector<Vec3> hcp_grain_positions(const HcpBox &box, const HcpGrains &grains);

  /// Add the lattice to p (DEM density rho, SPH mass per sphere m_sph).
  /// Returns the index of the first new particle.
  std::size_t add_hcp_particles(ParticleStorage &p, const HcpBox &box,
                                double dem_density, double sph_mass,
                                int material = 0);
  /// Add the given centres as spheres of diameter D (the same masses).
  std::size_t add_spheres(ParticleStorage &p, const std::vector<Vec3> &centres, double diameter,
                          double dem_density, double sph_mass, int material = 0);

  /// Bond every pair of particles in [first, p.n_particles()) whose
  /// surfaces touch (gap below tolerance * D). Returns the number added.
  std::size_t bond_touching_pairs(const ParticleStorage &p, BondList &bonds,
                                  const BondParameters &par, std::size_t first,
                                  double tolerance = 1e-6);

  /// A level-ice sheet of thickness h in HCP layers of diameter D (layers
  /// normal to z): n layers span (n - 1) D sqrt(2/3) + D from the lowest
  /// sphere's bottom to the highest one's top.
  struct SheetLayers
  {
    unsigned n = 0;          ///< the nearest whole number of layers
    double   centres = 0.0;  ///< height of the box that holds their centres (m)
    double   misfit  = 0.0;  ///< |(n - 1) D sqrt(2/3) + D - h| (m)
  };
  SheetLayers sheet_layers(double thickness, double diameter);
} // namespace floe::particles
