#include "simulation/ice_packing.h"

#include "particles/random_packing.h"
#include "simulation/input_error.h"

#include <stdexcept>

namespace floe::simulation
{
  std::vector<particles::Vec3> ice_centres(const CaseParameters &c, const particles::HcpBox &box)
  {
    if (c.lattice == "hcp grains")
      {
        particles::HcpGrains g;
        g.grain_size = c.grain_size > 0 ? c.grain_size : 13.0 * c.diameter;
        g.seed       = c.grain_seed;
        return particles::hcp_grain_positions(box, g);
      }
    if (c.lattice == "random")
      {
        particles::RandomPacking r;
        r.solid_fraction = c.packing_fraction;
        r.seed           = c.packing_seed;
        r.bond_gap       = c.bond_gap; // no sphere without a bond
        try
          {
            return particles::random_packing_positions(box, r);
          }
        catch (const std::runtime_error &e)
          {
            // A fraction the box cannot hold: name the case and the entry.
            throw InputError(c.file, "Specimen/Packing fraction", e.what());
          }
      }
    return particles::hcp_positions(box);
  }

  double ice_bond_tolerance(const CaseParameters &c)
  {
    // Grains: across the boundaries' gaps too (up to 1.15 D; a lattice's
    // second neighbours are at 1.41 D).
    if (c.lattice == "hcp grains")
      return 0.15;
    if (c.lattice == "random")
      return c.bond_gap;
    return 1e-6;
  }
} // namespace floe::simulation
