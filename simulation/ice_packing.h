// The sphere centres of an ice block or lab specimen, and the gap up to
// which its touching pairs are bonded, for the case's Specimen/Lattice:
// one HCP lattice, HCP grains, or a random packing. One place, so that the
// field's sheet and the lab's specimens that calibrate it are built alike.
#pragma once

#include "particles/hcp_lattice.h"
#include "simulation/parameters.h"

#include <vector>

namespace floe::simulation
{
  /// Centres filling the box (box.diameter, stacking and row axes set by
  /// the caller), by Specimen/Lattice.
  std::vector<particles::Vec3> ice_centres(const CaseParameters &c, const particles::HcpBox &box);
  /// bond_touching_pairs' tolerance (gap / D) for the lattice: touching
  /// only for HCP, the grains' boundary gaps (0.15), Bond gap for random.
  double ice_bond_tolerance(const CaseParameters &c);
} // namespace floe::simulation
