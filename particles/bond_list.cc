#include "particles/bond_list.h"

#include <algorithm>
#include <cmath>

namespace floe::particles
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;

    /// Keep a vector in the plane normal to n with its length: the rigid
    /// rotation of the bond frame between two steps (Potyondy-Cundall).
    inline void rotate_into_plane(Vec3 &v, const Vec3 &n)
    {
      const double vn = v.dot(n);
      if (vn == 0.0)
        return;
      const double len2 = v.squaredNorm();
      v -= vn * n;
      const double new2 = v.squaredNorm();
      if (new2 > 0.0)
        v *= std::sqrt(len2 / new2);
    }
  } // namespace

  std::uint32_t BondList::add(const ParticleStorage &p, std::uint32_t i,
                              std::uint32_t j, const BondParameters &par)
  {
    if (i > j)
      std::swap(i, j);
    const double ri = p.radius[i], rj = p.radius[j];
    const double R  = par.radius_coefficient * std::min(ri, rj);
    const double A  = pi * R * R;
    const double I  = pi * R * R * R * R / 4.0;
    const double J  = 2.0 * I;
    // eq 15: p_n = b_c A / L with L = r_i + r_j  (= (pi r/2) p_r^2 b_c)
    const double kn = par.bond_modulus * A / (ri + rj);
    const double ks = par.stiffness_ratio * kn; // eq 16
    i_.push_back(i);
    j_.push_back(j);
    intact_.push_back(1);
    kn_.push_back(kn);
    ks_.push_back(ks);
    kb_.push_back(kn / A * I);
    kt_.push_back(ks / A * J);
    inv_area_.push_back(1.0 / A);
    r_over_i_.push_back(par.moment_contribution * R / I);
    r_over_j_.push_back(par.moment_contribution * R / J);
    lever_ratio_.push_back(ri / (ri + rj));
    bn_.push_back(par.normal_strength);
    bs_.push_back(par.shear_strength);
    tan_phi_.push_back(std::tan(par.friction_angle));
    mohr_coulomb_.push_back(par.criterion == BondFailureCriterion::mohr_coulomb);
    fn_.push_back(0.0);
    mt_.push_back(0.0);
    fs_.push_back(Vec3::Zero());
    mb_.push_back(Vec3::Zero());
    force_i_.push_back(Vec3::Zero());
    torque_i_.push_back(Vec3::Zero());
    torque_j_.push_back(Vec3::Zero());
    // Dashpots: c = 2 zeta sqrt(m_eff k) of each spring, on the pair's
    // effective mass and moment of inertia (the node masses m_DEM + m_SPH);
    // zero for an undamped bond. The step loop reads them only if damped_.
    const double zn = par.normal_damping_ratio, zs = par.tangential_damping_ratio;
    damped_ = damped_ || zn > 0.0 || zs > 0.0;
    const double mi = p.mass(i), mj = p.mass(j);
    const double m_eff = mi * mj / (mi + mj);
    const double Ii = p.inertia(i), Ij = p.inertia(j);
    const double I_eff = Ii > 0.0 && Ij > 0.0 ? Ii * Ij / (Ii + Ij) : 0.0;
    cn_.push_back(2.0 * zn * std::sqrt(m_eff * kn));
    cs_.push_back(2.0 * zs * std::sqrt(m_eff * ks));
    ct_.push_back(2.0 * zs * std::sqrt(I_eff * kt_.back()));
    cb_.push_back(2.0 * zn * std::sqrt(I_eff * kb_.back()));
    viscous_i_.push_back(Eigen::Vector3f::Zero());
    viscous_torque_i_.push_back(Eigen::Vector3f::Zero());
    viscous_torque_j_.push_back(Eigen::Vector3f::Zero());
    return std::uint32_t(i_.size() - 1);
  }

  void BondList::finalize(std::size_t n_particles)
  {
    incident_start_.assign(n_particles + 1, 0);
    for (std::size_t b = 0; b < n_bonds(); ++b)
      {
        ++incident_start_[i_[b] + 1];
        ++incident_start_[j_[b] + 1];
      }
    for (std::size_t i = 0; i < n_particles; ++i)
      incident_start_[i + 1] += incident_start_[i];
    incident_.resize(incident_start_[n_particles]);
    std::vector<std::uint32_t> fill(incident_start_.begin(), incident_start_.end() - 1);
    for (std::size_t b = 0; b < n_bonds(); ++b)
      {
        incident_[fill[i_[b]]++] = std::uint32_t(b);
        incident_[fill[j_[b]]++] = std::uint32_t(b);
      }
  }

  double BondList::max_normal_stiffness() const
  {
    double k = 0.0;
    for (double v : kn_)
      k = std::max(k, v);
    return k;
  }

  double BondList::sigma(std::size_t b) const
  {
    return fn_[b] * inv_area_[b] + mb_[b].norm() * r_over_i_[b];
  }

  double BondList::tau(std::size_t b) const
  {
    return fs_[b].norm() * inv_area_[b] + std::abs(mt_[b]) * r_over_j_[b];
  }

  double BondList::strain_energy(std::size_t b) const
  {
    return 0.5 * (fn_[b] * fn_[b] / kn_[b] + fs_[b].squaredNorm() / ks_[b] +
                  mt_[b] * mt_[b] / kt_[b] + mb_[b].squaredNorm() / kb_[b]);
  }

  double BondList::total_strain_energy() const
  {
    double e = 0.0;
    for (std::size_t b = 0; b < n_bonds(); ++b)
      if (intact_[b])
        e += strain_energy(b);
    return e;
  }

  bool BondList::fails(std::size_t b, double sig, double ta,
                       BreakMode &mode) const
  {
    // Compression alone never breaks a bond: sig <= 0 cannot exceed b_n > 0.
    const double tension_ratio = sig / bn_[b];
    double shear_limit = bs_[b];
    if (mohr_coulomb_[b] && fn_[b] < 0.0)
      shear_limit += (-fn_[b] * inv_area_[b]) * tan_phi_[b];
    const double shear_ratio = ta / shear_limit;
    if (tension_ratio <= 1.0 && shear_ratio <= 1.0)
      return false;
    mode = tension_ratio >= shear_ratio ? BreakMode::tension : BreakMode::shear;
    return true;
  }

  void BondList::compute(ParticleStorage &p, double dt, double t,
                         double *energy, double *damping_dissipated)
  {
    const std::size_t nb = n_bonds();
    double            e  = 0.0, e_damp = 0.0;
    const std::size_t events_before = events_.size();
    const bool        damped = damped_;

#pragma omp parallel for schedule(static) reduction(+ : e, e_damp)
    for (std::size_t b = 0; b < nb; ++b)
      {
        if (!intact_[b])
          continue;
        const std::uint32_t i = i_[b], j = j_[b];
        const Vec3   d   = p.position[j] - p.position[i];
        const double len = d.norm();
        const Vec3   n   = d * (1.0 / len);
        // Lever arms to the bond centre, split in the ratio of the radii.
        const double li = len * lever_ratio_[b];
        const double lj = len - li;
        const Vec3 v_rel = (p.velocity[j] - lj * p.angular_velocity[j].cross(n)) -
                           (p.velocity[i] + li * p.angular_velocity[i].cross(n));
        const double dun = v_rel.dot(n) * dt;
        const Vec3   dus = (v_rel - v_rel.dot(n) * n) * dt;
        const Vec3   dth = (p.angular_velocity[j] - p.angular_velocity[i]) * dt;
        const double dth_n = dth.dot(n);
        const Vec3   dth_s = dth - dth_n * n;

        rotate_into_plane(fs_[b], n);
        rotate_into_plane(mb_[b], n);
        fn_[b] += kn_[b] * dun;   // eq 13, tension positive
        fs_[b] += ks_[b] * dus;   // eq 14, force on i
        mt_[b] += kt_[b] * dth_n; // twisting moment on i
        mb_[b] += kb_[b] * dth_s; // bending moment on i

        const double sig = fn_[b] * inv_area_[b] + mb_[b].norm() * r_over_i_[b];
        const double ta  = fs_[b].norm() * inv_area_[b] + std::abs(mt_[b]) * r_over_j_[b];
        BreakMode mode;
        // Cheap common case first: far from both strengths.
        if ((sig > bn_[b] || ta > bs_[b] || mohr_coulomb_[b]) && fails(b, sig, ta, mode))
          {
            intact_[b]            = 0;
            force_i_[b].setZero();
            torque_i_[b].setZero();
            torque_j_[b].setZero();
            if (damped)
              {
                viscous_i_[b].setZero();
                viscous_torque_i_[b].setZero();
                viscous_torque_j_[b].setZero();
              }
            BreakEvent ev{t, std::uint32_t(b), i, j,
                          p.position[i] + li * n, mode, sig, ta};
#pragma omp critical(floe_bond_events)
            events_.push_back(ev);
            continue;
          }
        force_i_[b]  = fn_[b] * n + fs_[b];
        const Vec3 tw = mt_[b] * n;
        torque_i_[b] = li * n.cross(fs_[b]) + tw + mb_[b];
        torque_j_[b] = lj * n.cross(fs_[b]) - tw - mb_[b];
        if (damped)
          {
            // Dashpots on the step's relative motion: force on i along
            // v_rel (it resists the pair's separation and sliding), moments
            // on i along omega_j - omega_i.
            const double vn    = v_rel.dot(n);
            const Vec3   fv_s  = cs_[b] * (v_rel - vn * n);
            const Vec3   fv    = cn_[b] * vn * n + fv_s;
            const Vec3   w_rel = dth * (1.0 / dt);
            const double wn    = dth_n / dt;
            const Vec3   mv    = ct_[b] * wn * n + cb_[b] * (w_rel - wn * n);
            const Vec3 tvi = li * n.cross(fv_s) + mv, tvj = lj * n.cross(fv_s) - mv;
            viscous_i_[b]        = fv.cast<float>();
            viscous_torque_i_[b] = tvi.cast<float>();
            viscous_torque_j_[b] = tvj.cast<float>();
            force_i_[b] += fv;
            torque_i_[b] += tvi;
            torque_j_[b] += tvj;
            // Old-velocity half of the work they take (>= 0).
            e_damp += 0.5 * dt * (fv.dot(v_rel) + mv.dot(w_rel));
          }
        if (energy)
          e += strain_energy(b);
      }

    // Deterministic bookkeeping of this step's failures.
    if (events_.size() != events_before)
      {
        std::sort(events_.begin() + events_before, events_.end(),
                  [](const BreakEvent &a, const BreakEvent &c) { return a.bond < c.bond; });
        // The released energy is summed here, in bond order, not in the
        // critical section above: its order there follows the threads, and
        // the sum would differ in its last bits from run to run. A broken
        // bond keeps its spring forces, so strain_energy(b) is the energy
        // it held when it failed.
        for (std::size_t k = events_before; k < events_.size(); ++k)
          {
            released_energy_ += strain_energy(events_[k].bond);
            ++n_broken_;
            if (events_[k].mode == BreakMode::tension)
              ++n_broken_tension_;
            else
              ++n_broken_shear_;
          }
      }

    // Gather: each particle sums its own bonds in a fixed order (the
    // dashpot shares, for the integrator's ledger, in the same pass).
    const std::size_t np = p.n_particles();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i)
      {
        Vec3 f = Vec3::Zero(), tq = Vec3::Zero();
        Eigen::Vector3f fv = Eigen::Vector3f::Zero(), tv = Eigen::Vector3f::Zero();
        for (std::uint32_t k = incident_start_[i]; k < incident_start_[i + 1]; ++k)
          {
            const std::uint32_t b = incident_[k];
            if (i_[b] == i)
              {
                f += force_i_[b];
                tq += torque_i_[b];
                if (damped)
                  {
                    fv += viscous_i_[b];
                    tv += viscous_torque_i_[b];
                  }
              }
            else
              {
                f -= force_i_[b];
                tq += torque_j_[b];
                if (damped)
                  {
                    fv -= viscous_i_[b];
                    tv += viscous_torque_j_[b];
                  }
              }
          }
        p.force[i] += f;
        p.torque[i] += tq;
        if (damped)
          {
            p.viscous_force[i] += fv.cast<double>();
            p.viscous_torque[i] += tv.cast<double>();
          }
      }
    if (energy)
      *energy = e;
    if (damping_dissipated)
      *damping_dissipated = e_damp;
  }

  void BondList::intact_count(std::vector<int> &count) const
  {
    count.assign(incident_start_.empty() ? 0 : incident_start_.size() - 1, 0);
    for (std::size_t b = 0; b < n_bonds(); ++b)
      if (intact_[b])
        {
          ++count[i_[b]];
          ++count[j_[b]];
        }
  }

  void BondList::max_stress_ratio(std::vector<double> &ratio) const
  {
    ratio.assign(incident_start_.empty() ? 0 : incident_start_.size() - 1, 0.0);
    for (std::size_t b = 0; b < n_bonds(); ++b)
      if (intact_[b])
        {
          const double s = std::max(sigma(b) / bn_[b], tau(b) / bs_[b]);
          ratio[i_[b]] = std::max(ratio[i_[b]], s);
          ratio[j_[b]] = std::max(ratio[j_[b]], s);
        }
  }

  void BondList::save(StateWriter &w, const std::string &prefix) const
  {
    w.put(prefix + "/i", i_);
    w.put(prefix + "/j", j_);
    w.put(prefix + "/intact", intact_);
    w.put(prefix + "/normal_force", fn_);
    w.put(prefix + "/twisting_moment", mt_);
    w.put(prefix + "/shear_force", fs_);
    w.put(prefix + "/bending_moment", mb_);
    // The per-step results of broken bonds stay zero once set so, and those
    // of intact bonds are recomputed every step: they need not be kept.
    const std::size_t ne = events_.size();
    std::vector<double> time(ne), sigma(ne), tau(ne);
    std::vector<Vec3>   position(ne);
    std::vector<std::int64_t> bond(ne), i(ne), j(ne), mode(ne);
    for (std::size_t k = 0; k < ne; ++k)
      {
        const BreakEvent &e = events_[k];
        time[k]     = e.time;
        sigma[k]    = e.sigma;
        tau[k]      = e.tau;
        position[k] = e.position;
        bond[k]     = e.bond;
        i[k]        = e.i;
        j[k]        = e.j;
        mode[k]     = std::int64_t(e.mode);
      }
    w.put(prefix + "/events/time", time);
    w.put(prefix + "/events/sigma", sigma);
    w.put(prefix + "/events/tau", tau);
    w.put(prefix + "/events/position", position);
    w.put(prefix + "/events/bond", bond);
    w.put(prefix + "/events/i", i);
    w.put(prefix + "/events/j", j);
    w.put(prefix + "/events/mode", mode);
    w.put_count(prefix + "/n_broken_tension", n_broken_tension_);
    w.put_count(prefix + "/n_broken_shear", n_broken_shear_);
    w.put(prefix + "/released_energy", released_energy_);
  }

  void BondList::restore(const StateReader &r, const std::string &prefix)
  {
    const std::size_t nb = n_bonds();
    std::vector<std::uint32_t> i, j;
    r.get(prefix + "/i", i, nb);
    r.get(prefix + "/j", j, nb);
    if (i != i_ || j != j_)
      throw StateError("'" + prefix + "': the stored bonds join other particles than this "
                       "scene's");
    r.get(prefix + "/intact", intact_, nb);
    r.get(prefix + "/normal_force", fn_, nb);
    r.get(prefix + "/twisting_moment", mt_, nb);
    r.get(prefix + "/shear_force", fs_, nb);
    r.get(prefix + "/bending_moment", mb_, nb);
    for (std::size_t b = 0; b < nb; ++b)
      if (!intact_[b])
        {
          force_i_[b].setZero();
          torque_i_[b].setZero();
          torque_j_[b].setZero();
          viscous_i_[b].setZero();
          viscous_torque_i_[b].setZero();
          viscous_torque_j_[b].setZero();
        }
    std::vector<double> time, sigma, tau;
    std::vector<Vec3>   position;
    std::vector<std::int64_t> bond, pi, pj, mode;
    r.get(prefix + "/events/time", time);
    const std::size_t ne = time.size();
    r.get(prefix + "/events/sigma", sigma, ne);
    r.get(prefix + "/events/tau", tau, ne);
    r.get(prefix + "/events/position", position, ne);
    r.get(prefix + "/events/bond", bond, ne);
    r.get(prefix + "/events/i", pi, ne);
    r.get(prefix + "/events/j", pj, ne);
    r.get(prefix + "/events/mode", mode, ne);
    events_.resize(ne);
    for (std::size_t k = 0; k < ne; ++k)
      events_[k] = {time[k],          std::uint32_t(bond[k]), std::uint32_t(pi[k]),
                    std::uint32_t(pj[k]), position[k],       BreakMode(mode[k]),
                    sigma[k],         tau[k]};
    n_broken_tension_ = r.get_count(prefix + "/n_broken_tension");
    n_broken_shear_   = r.get_count(prefix + "/n_broken_shear");
    n_broken_         = n_broken_tension_ + n_broken_shear_;
    released_energy_  = r.get_double(prefix + "/released_energy");
  }
} // namespace floe::particles
