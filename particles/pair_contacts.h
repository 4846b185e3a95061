// The one owner of particle-particle contacts. It holds the candidate pairs
// of the current neighbour list, which of them are still bonded, and each
// pair's tangential-spring history; the history survives neighbour-list
// rebuilds (merged by pair) and starts at zero when a bond breaks and the
// pair becomes an ordinary contact (cf. LAMMPS BPM handing broken bonds to
// granular contact).
#pragma once

#include "particles/bond_list.h"
#include "particles/des_contact_law.h"
#include "particles/neighbor_list.h"
#include "particles/particle_storage.h"
#include "particles/state_archive.h"

#include <cstdint>
#include <vector>

namespace floe::particles
{
  struct ContactEnergy
  {
    double elastic    = 0.0; ///< spring energy stored in contacts
    double dissipated = 0.0; ///< dashpot + friction work of the step
  };

  class PairContacts
  {
  public:
    /// Take the candidate pairs of a freshly built neighbour list; pairs that
    /// carry a bond are remembered so that they become contacts only once
    /// the bond has broken. Existing histories are carried over.
    void rebuild(const NeighborList &list, const BondList &bonds,
                 std::size_t n_particles);

    /// Evaluate the contact law on every touching, unbonded pair and add the
    /// forces and torques to the particles. Templated on the law so the
    /// inner loop is inlined.
    template <class Law>
    void compute(ParticleStorage &p, const BondList &bonds, const Law &law,
                 double dt, ContactEnergy *energy);

    /// Spring energy of the touching pairs whose two particles carry
    /// different labels, one of them non-zero: the contacts broken when the
    /// labelled pieces are moved apart (simulation/rubble_clearing.h). Each
    /// pair's 1/2 k_n delta^2 at the present positions plus its tangential
    /// spring's 1/2 k_t |xi|^2 (DesContactLaw::evaluate's elastic energy,
    /// whose spring force is -k_t xi after its Coulomb limit).
    template <class Law>
    double elastic_energy_between(const ParticleStorage &p, const Law &law,
                                  const std::vector<std::size_t> &label) const;

    std::size_t n_candidates() const { return neighbor_.size(); }
    /// Pairs in contact during the last compute().
    std::size_t n_touching() const { return n_touching_; }
    /// Tangential history of the pair (i, j) or nullptr if not a candidate.
    const Vec3 *history(std::uint32_t i, std::uint32_t j) const;

    /// Checkpoint: each pair's tangential spring and touching flag. restore
    /// first takes the pairs of the (restored) neighbour list, as a rebuild
    /// does, then the stored histories, which must match its pair count.
    void save(StateWriter &w, const std::string &prefix) const;
    void restore(const StateReader &r, const std::string &prefix, const NeighborList &list,
                 const BondList &bonds, std::size_t n_particles);

  private:
    std::vector<std::uint32_t> row_start_, neighbor_;
    std::vector<std::int32_t>  bond_of_pair_;
    std::vector<Vec3>          xi_;
    std::vector<Vec3>          force_j_, torque_i_, torque_j_;
    /// The dashpot share of force_j_ and of the two torques (ContactResult),
    /// in single precision: they only book the dashpots' work (a 1e-7
    /// relative error on a loss), and the step's memory traffic is what a
    /// contact-bound step pays for them (docs/performance.md).
    std::vector<Eigen::Vector3f> viscous_j_, viscous_torque_i_, viscous_torque_j_;
    /// 1 while the pair touches (its force entries are valid), else 0.
    std::vector<std::uint8_t>  active_;
    // Transposed incidence: pairs in which a particle is the second member.
    std::vector<std::uint32_t> as_second_start_, as_second_;
    // Scratch for the history merge (kept to avoid reallocation).
    std::vector<std::uint32_t> old_row_start_, old_neighbor_;
    std::vector<Vec3>          old_xi_;
    std::size_t                n_touching_ = 0;
  };

  template <class Law>
  void PairContacts::compute(ParticleStorage &p, const BondList &bonds,
                             const Law &law, double dt, ContactEnergy *energy)
  {
    const std::size_t n = p.n_particles();
    double      e_el = 0.0, e_diss = 0.0;
    std::size_t touching = 0;
#pragma omp parallel for schedule(static) reduction(+ : e_el, e_diss, touching)
    for (std::size_t i = 0; i < n; ++i)
      {
        const Vec3   xi_pos = p.position[i];
        const double ri     = p.radius[i];
        const double mi     = p.mass(i);
        for (std::uint32_t k = row_start_[i]; k < row_start_[i + 1]; ++k)
          {
            const std::int32_t b = bond_of_pair_[k];
            if (b >= 0 && bonds.intact(b))
              continue; // the bond acts; bonded pairs were never active
            const std::uint32_t j = neighbor_[k];
            const Vec3   d      = p.position[j] - xi_pos;
            const double dist2  = d.squaredNorm();
            const double rsum   = ri + p.radius[j];
            if (dist2 >= rsum * rsum)
              {
                // Most candidates (and every bonded pair) stay inactive:
                // touch their memory only when they have just separated.
                if (active_[k])
                  {
                    active_[k] = 0;
                    xi_[k].setZero();
                  }
                continue;
              }
            active_[k] = 1;
            ++touching;
            const double dist  = std::sqrt(dist2);
            // Coincident centres (issue "stability": never a crash) have no
            // direction to push along: push j up (+z) from i, so that the
            // pair separates the same way every run instead of turning NaN.
            const Vec3   nrm   = dist > 0.0 ? Vec3(d / dist) : Vec3(Vec3::UnitZ());
            const double delta = rsum - dist;
            // Contact point at the middle of the overlap.
            const double li = ri - 0.5 * delta, lj = p.radius[j] - 0.5 * delta;
            const Vec3 v_rel =
              (p.velocity[j] - lj * p.angular_velocity[j].cross(nrm)) -
              (p.velocity[i] + li * p.angular_velocity[i].cross(nrm));
            const double mj    = p.mass(j);
            const double m_eff = mi * mj / (mi + mj);
            const ContactResult r = law.evaluate(
              delta, nrm, v_rel, m_eff, effective_radius(ri, p.radius[j]), dt, xi_[k]);
            force_j_[k]  = r.force_on_j;
            // Force on i is -F_j at +li n; on j is F_j at -lj n.
            torque_i_[k] = -li * nrm.cross(r.force_on_j);
            torque_j_[k] = -lj * nrm.cross(r.force_on_j);
            viscous_j_[k]        = r.viscous_on_j.cast<float>();
            viscous_torque_i_[k] = (-li * nrm.cross(r.viscous_on_j)).cast<float>();
            viscous_torque_j_[k] = (-lj * nrm.cross(r.viscous_on_j)).cast<float>();
            e_el += r.elastic_energy;
            e_diss += r.dissipated;
          }
      }
    n_touching_ = touching;

#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        Vec3 f = Vec3::Zero(), t = Vec3::Zero();
        Eigen::Vector3f fv = Eigen::Vector3f::Zero(), tv = Eigen::Vector3f::Zero();
        for (std::uint32_t k = row_start_[i]; k < row_start_[i + 1]; ++k)
          if (active_[k])
            {
              f -= force_j_[k];
              t += torque_i_[k];
              fv -= viscous_j_[k];
              tv += viscous_torque_i_[k];
            }
        for (std::uint32_t s = as_second_start_[i]; s < as_second_start_[i + 1]; ++s)
          {
            const std::uint32_t k = as_second_[s];
            if (active_[k])
              {
                f += force_j_[k];
                t += torque_j_[k];
                fv += viscous_j_[k];
                tv += viscous_torque_j_[k];
              }
          }
        p.force[i] += f;
        p.torque[i] += t;
        p.viscous_force[i] += fv.cast<double>();
        p.viscous_torque[i] += tv.cast<double>();
      }
    if (energy)
      {
        energy->elastic    = e_el;
        energy->dissipated = e_diss;
      }
  }

  template <class Law>
  double PairContacts::elastic_energy_between(const ParticleStorage &p, const Law &law,
                                              const std::vector<std::size_t> &label) const
  {
    double e = 0.0;
    const std::size_t n = std::min(label.size(), row_start_.size() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = row_start_[i]; k < row_start_[i + 1]; ++k)
        {
          const std::uint32_t j = neighbor_[k];
          const std::size_t   lj = j < label.size() ? label[j] : 0;
          if (!active_[k] || label[i] == lj)
            continue;
          const double r_eff = effective_radius(p.radius[i], p.radius[j]);
          const double delta = std::max(0.0, p.radius[i] + p.radius[j] -
                                                 (p.position[j] - p.position[i]).norm());
          e += 0.5 * law.normal_stiffness(r_eff) * delta * delta +
               0.5 * law.tangential_stiffness(r_eff) * xi_[k].squaredNorm();
        }
    return e;
  }
} // namespace floe::particles
