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

  /// Add the lattice to p (DEM density rho, SPH mass per sphere m_sph).
  /// Returns the index of the first new particle.
  std::size_t add_hcp_particles(ParticleStorage &p, const HcpBox &box,
                                double dem_density, double sph_mass,
                                int material = 0);

  /// Bond every pair of particles in [first, p.n_particles()) whose
  /// surfaces touch (gap below tolerance * D). Returns the number added.
  std::size_t bond_touching_pairs(const ParticleStorage &p, BondList &bonds,
                                  const BondParameters &par, std::size_t first,
                                  double tolerance = 1e-6);
} // namespace floe::particles
