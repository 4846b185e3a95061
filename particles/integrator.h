// Symplectic (semi-implicit) Euler of paper eqs 5-8: the velocities are
// advanced with the current accelerations, then the positions with the new
// velocities. Second order in energy behaviour, first order in time, and
// the cheapest stable scheme for stiff bonded lattices.
#pragma once

#include "particles/particle_storage.h"

namespace floe::particles
{
  /// Advance every particle by dt. The gravity acceleration g acts on the
  /// whole DS mass (m_DEM + m_SPH). Returns the largest displacement of the
  /// step (used by the neighbour list skin check). viscous_dissipated, if
  /// given, receives the new-velocity half of the dashpots' work of the
  /// step, -dt/2 sum (F_v.v_new + T_v.omega_new), which every energy ledger
  /// adds to the contacts' own `dissipated` (ContactResult).
  double advance_symplectic_euler(ParticleStorage &p, const Vec3 &gravity,
                                  double dt, double *viscous_dissipated = nullptr);
} // namespace floe::particles
