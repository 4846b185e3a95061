// A prescribed-velocity band: the far edge of a level-ice sheet (issue
// "Field cases", Loading/Driver = band).
//
// Level ice is effectively infinite on the scale of its characteristic
// length: far from the structure it moves with the drift whatever happens
// at the structure. A band of the sheet's far edge that is given the drift
// velocity in the horizontal plane stands for that far field. Unlike a
// plane pusher it also holds the edge laterally, so a radial crack from the
// structure cannot open the sheet all the way to its far edge.
//
// What is prescribed is the mean horizontal velocity of each strip of the
// band (strips two diameters wide across the drift, so each holds every
// layer), not every node's: within a strip the nodes keep their relative
// motion, so the edge can turn about the lateral axis (the top layer moving
// back while the bottom one moves forward) and bend, and it floats freely.
// A band that fixed every node's horizontal velocity would clamp the edge
// in bending and break bonds along it when the sheet bends. The force the
// band needs is recorded as its reaction, and its work enters the energy
// ledger like a wall's.
//
// The band may also hold the sheet's two lateral edges (Loading/Band edges
// = far and sides), in strips two diameters long along the drift: level ice
// is as unbounded across the drift as along it, and a sheet with free
// lateral edges lets a radial crack from the structure open it into two
// halves that move apart, which the ice beside them would not allow.
#pragma once

#include "particles/particle_storage.h"
#include "particles/state_archive.h"

#include <string>
#include <vector>

namespace floe::particles
{
  class VelocityBand
  {
  public:
    /// The band: particles [first, last) whose coordinate along `drift`
    /// is within `depth` of the smallest one (the sheet's far edge), in
    /// strips `strip_width` wide across the drift; with `sides`, also those
    /// within `depth` of the smallest and the largest coordinate across the
    /// drift (the lateral edges), in strips `strip_width` long along it.
    /// `vertical` is the free direction (along gravity; its norm is ignored).
    void select(const ParticleStorage &p, std::size_t first, std::size_t last,
                const Vec3 &drift, const Vec3 &vertical, double depth, double strip_width,
                bool sides = false);

    std::size_t n_particles() const { return index_.size(); }
    std::size_t n_strips() const { return strip_start_.empty() ? 0 : strip_start_.size() - 1; }
    const std::vector<std::size_t> &indices() const { return index_; }

    /// Add to every band node the force m_i (a_s - F_s/M_s), horizontal,
    /// that gives its strip s (mass M_s, horizontal force F_s) the mean
    /// horizontal velocity of `velocity` at the end of this step
    /// (symplectic Euler, eq 6) and leaves the nodes' relative motion, their
    /// vertical force and torque as they were. Accumulates the driver's
    /// force on the ice and its work (sum over nodes of F_i.v_i dt, eq 8).
    void constrain(ParticleStorage &p, const Vec3 &velocity, double dt);

    /// Force of the driver on the ice in the last step (N).
    const Vec3 &reaction() const { return reaction_; }
    /// Work done on the ice by the driver since the start (J).
    double work() const { return work_; }
    /// Distance the band has been driven since the start (m).
    const Vec3 &displacement() const { return displacement_; }

    void save(StateWriter &w, const std::string &group) const;
    /// Throws StateError if the stored band is not this scene's band.
    void restore(const StateReader &r, const std::string &group);

  private:
    std::vector<std::size_t> index_;       ///< band nodes, strip by strip
    std::vector<std::size_t> strip_start_; ///< strip s: index_[strip_start_[s] .. [s+1])
    Vec3   vertical_     = Vec3::UnitZ();
    Vec3   reaction_     = Vec3::Zero();
    Vec3   displacement_ = Vec3::Zero();
    double work_         = 0.0;
  };
} // namespace floe::particles
