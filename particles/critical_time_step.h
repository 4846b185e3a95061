// Critical time step of the explicit particle integrator.
//
// For a linear spring of stiffness k between masses the symplectic Euler
// scheme is stable for dt < 2/omega, omega = sqrt(k/m): the familiar
// sqrt(m/k) estimate. A bonded lattice has many springs per sphere and
// rotational degrees of freedom, so floe bounds the highest natural
// frequency of the whole linearised system instead of one spring: the
// block Gershgorin theorem on the mass-scaled stiffness matrix
// M^-1/2 K M^-1/2 (3x3 blocks: translation and rotation of every sphere)
// gives omega_max^2 <= Lambda. Dashpots (contacts, walls) lower the limit to
// dt < (2/Lambda)(sqrt(Lambda + Gamma^2/4) - Gamma/2), Gamma a Gershgorin
// bound on the mass-scaled damping. For the bonds floe also finds the exact
// top eigenvalue by Lanczos iteration; `critical` uses it (the true limit
// of the linearised lattice, with the contacts and walls bounded on top by
// Weyl's inequality), `critical_bound` uses Gershgorin throughout (a
// rigorous, about 2.5x smaller, value). floe uses "safety factor" x
// `critical` by default and refuses any step above `critical`.
#pragma once

#include "particles/bond_list.h"
#include "particles/des_contact_law.h"
#include "particles/particle_storage.h"

#include <string>

namespace floe::particles
{
  struct TimeStepEstimate
  {
    double critical     = 0.0; ///< stability limit (s), Lanczos for the bonds
    double critical_bound = 0.0; ///< rigorous Gershgorin lower bound (s)
    double omega_max    = 0.0; ///< bound on the highest frequency (rad/s)
    double damping_rate = 0.0; ///< Gamma (1/s)
    double single_spring = 0.0; ///< sqrt(m_min / k_max), for reference
    std::string limited_by;    ///< "bonds", "contacts" or "walls"
  };

  struct TimeStepInputs
  {
    const DesContactLaw *particle_law = nullptr; ///< null: no contacts
    const DesContactLaw *wall_law     = nullptr; ///< null: no walls
    int  simultaneous_walls = 2;  ///< walls one sphere may touch at once
    int  max_contacts       = 12; ///< contacts one sphere may have at once
    unsigned int lanczos_iterations = 300;
  };

  TimeStepEstimate critical_time_step(const ParticleStorage &p,
                                      const BondList        &bonds,
                                      const TimeStepInputs  &in);
} // namespace floe::particles
