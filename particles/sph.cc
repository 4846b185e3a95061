#include "particles/sph.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace floe::particles
{
  void Sph::resize(std::size_t n)
  {
    kind_.resize(n, std::uint8_t(SphKind::none));
    rest_density_.resize(n, 0.0);
    density_.resize(n, 0.0);
    pressure_.resize(n, 0.0);
    density_rate_.resize(n, 0.0);
    diffusion_rate_.resize(n, 0.0);
    reach_.resize(n, 0.0);
  }

  void Sph::add(std::size_t i, SphKind kind, double rho0, double rho)
  {
    if (i >= kind_.size())
      resize(i + 1);
    if (!(rho0 > 0.0) || !(rho > 0.0))
      throw std::invalid_argument("SPH: densities must be positive");
    if (kind_[i])
      --n_of_[kind_[i]]; // re-registered: count it once
    if (kind != SphKind::none)
      ++n_of_[int(kind)];
    kind_[i]         = std::uint8_t(kind);
    rest_density_[i] = rho0;
    density_[i]      = rho;
    pressure_[i]     = par_.eos.pressure(rho, rho0);
    built_           = false;
  }

  double Sph::kernel_value(double r) const
  {
    return par_.kernel == SphKernelType::wendland_c2
             ? WendlandC2Kernel::value(r, par_.smoothing_length)
             : CubicSplineKernel::value(r, par_.smoothing_length);
  }

  void Sph::rebuild(const ParticleStorage &p)
  {
    const std::size_t n = p.n_particles();
    resize(n);
    for (std::size_t i = 0; i < n; ++i)
      reach_[i] = kind_[i] ? par_.smoothing_length : 0.0;
    list_.set_skin(par_.skin);
    list_.build(p, reach_);
    make_full_rows();
  }

  void Sph::make_full_rows()
  {
    const std::size_t n = kind_.size();
    // Full rows: row i = its half row (j > i) followed by the pairs in
    // which i is the second member (j < i).
    // Pairs of two boundary particles (fixed, they never act on each other)
    // are left out: in a tank they are most of the list.
    const auto &hs = list_.row_starts();
    const auto &hn = list_.neighbors();
    constexpr std::uint8_t boundary = std::uint8_t(SphKind::boundary);
    auto kept = [&](std::size_t i, std::uint32_t j) {
      return !(kind_[i] == boundary && kind_[j] == boundary);
    };
    full_start_.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = hs[i]; k < hs[i + 1]; ++k)
        if (kept(i, hn[k]))
          {
            ++full_start_[i + 1];
            ++full_start_[hn[k] + 1];
          }
    for (std::size_t i = 0; i < n; ++i)
      full_start_[i + 1] += full_start_[i];
    full_.resize(full_start_[n]);
    fill_.assign(full_start_.begin(), full_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = hs[i]; k < hs[i + 1]; ++k)
        if (kept(i, hn[k]))
          {
            full_[fill_[i]++]     = hn[k];
            full_[fill_[hn[k]]++] = std::uint32_t(i);
          }
    built_ = true;
  }

  void Sph::update_pressures()
  {
    const std::size_t n = density_.size();
    const SphEosParameters eos = par_.eos;
    // The EOS choice is made once per call, outside the particle loop.
    if (eos.type == SphEosType::tait)
      {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
          if (kind_[i])
            pressure_[i] = std::max(TaitEos::pressure(density_[i], rest_density_[i],
                                                      eos.sound_speed, eos.gamma),
                                    -eos.cutoff);
      }
    else
      {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
          if (kind_[i])
            pressure_[i] = std::max(LinearGruneisenEos::pressure(density_[i], rest_density_[i],
                                                                 eos.sound_speed, eos.gamma),
                                    -eos.cutoff);
      }
  }

  template <class Kernel>
  void Sph::compute_summation(const ParticleStorage &p)
  {
    const std::size_t n = p.n_particles();
    const double      h = par_.smoothing_length;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        if (!kind_[i])
          continue;
        double rho = p.mass_sph[i] * Kernel::value(0.0, h);
        for (std::uint32_t k = full_start_[i]; k < full_start_[i + 1]; ++k)
          {
            const std::uint32_t j = full_[k];
            if (!kind_[j])
              continue;
            rho += p.mass_sph[j] * Kernel::value((p.position[i] - p.position[j]).norm(), h);
          }
        density_[i] = rho;
      }
  }

  template <class Kernel>
  void Sph::compute_density_rate(const ParticleStorage &p)
  {
    const std::size_t n    = p.n_particles();
    const double      h    = par_.smoothing_length;
    const double      cut2 = (Kernel::support * h) * (Kernel::support * h);
    constexpr std::uint8_t boundary = std::uint8_t(SphKind::boundary);
    constexpr std::uint8_t ds       = std::uint8_t(SphKind::ds);
    constexpr std::uint8_t water    = std::uint8_t(SphKind::water);
    const double c        = par_.eos.sound_speed;
    const double diffuse  = 2.0 * par_.density_diffusion * h * c; // 2 delta h c
    const Vec3   g_over_c2 = c > 0.0 ? Vec3(par_.gravity / (c * c)) : Vec3::Zero();
#pragma omp parallel for schedule(dynamic, 128)
    for (std::size_t i = 0; i < n; ++i)
      {
        const std::uint8_t ki = kind_[i];
        if (!ki)
          continue;
        const Vec3 xi = p.position[i], vi = p.velocity[i];
        const double rhoi = density_[i], rho0i = rest_density_[i];
        const bool   diffused = diffuse > 0.0 && ki == water;
        double     drho = 0.0, diffusion = 0.0;
        for (std::uint32_t k = full_start_[i]; k < full_start_[i + 1]; ++k)
          {
            const std::uint32_t j  = full_[k];
            const std::uint8_t  kj = kind_[j];
            if (!kj || (ki == boundary && kj == boundary))
              continue;
            // The SPH part of a DS particle stands for the ice: its density
            // follows the deformation of the ice lattice alone. Counting the
            // water would let water approaching a floe compress the DS
            // parts for good (nothing relaxes a continuity density in a
            // rigid lattice), a permanent repulsive layer that lifts the
            // floe out of the water (measured: freeboard 0.159 m against
            // Archimedes' 0.115 m, tests/integration/floating_block_sph_test.cc).
            if (ki == ds && kj != ds)
              continue;
            const Vec3   r  = xi - p.position[j];
            const double r2 = r.squaredNorm();
            if (r2 >= cut2 || r2 == 0.0)
              continue;
            const double dist = std::sqrt(r2);
            const double dw_r = Kernel::derivative(dist, h) / dist; // W'(r)/r
            const double Vj   = p.mass_sph[j] / density_[j];
            // drho_i/dt = rho_i sum_j V_j v_ij . grad_i W_ij
            drho += Vj * dw_r * (vi - p.velocity[j]).dot(r);
            if (diffused && kj == water)
              {
                // rho^H_ji = rho0 g . (x_j - x_i) / c^2 = -rho0 g/c^2 . r
                const double hydrostatic = -rho0i * g_over_c2.dot(r);
                diffusion -= (density_[j] - rhoi - hydrostatic) * dw_r * Vj;
              }
          }
        density_rate_[i]   = rhoi * drho;
        diffusion_rate_[i] = diffuse * diffusion;
      }
  }

  template <class Kernel>
  void Sph::compute_forces(ParticleStorage &p)
  {
    const std::size_t n     = p.n_particles();
    const double      h     = par_.smoothing_length;
    const double      cut2  = (Kernel::support * h) * (Kernel::support * h);
    const double      eta2  = 0.01 * h * h;
    const double      c     = par_.eos.sound_speed;
    const double      alpha = par_.alpha, beta = par_.beta;
    constexpr std::uint8_t boundary = std::uint8_t(SphKind::boundary);
    constexpr std::uint8_t ds       = std::uint8_t(SphKind::ds);
    // Artificial stress: R = eps |p| for p < 0, scaled by (W(r)/W(dp))^4.
    const double eps      = par_.artificial_stress;
    const double inv_w_dp = eps > 0.0 ? 1.0 / Kernel::value(par_.particle_spacing, h) : 0.0;
    double artificial_power = 0.0;
#pragma omp parallel for schedule(dynamic, 128) reduction(+ : artificial_power)
    for (std::size_t i = 0; i < n; ++i)
      {
        const std::uint8_t ki = kind_[i];
        if (!ki || ki == boundary) // boundary particles are fixed
          continue;
        const Vec3   xi = p.position[i], vi = p.velocity[i];
        const double mi = p.mass_sph[i], rhoi = density_[i], pi = pressure_[i];
        const double Vi = mi / rhoi;
        // Water only: the DS parts keep the paper's model (their lattice
        // neighbours sit at dp, where the term would take 20% of the tension
        // they carry, Fig 8).
        const double Ri = pi < 0.0 && ki != ds ? -eps * pi : 0.0;
        Vec3 f = Vec3::Zero(), f_art = Vec3::Zero();
        for (std::uint32_t k = full_start_[i]; k < full_start_[i + 1]; ++k)
          {
            const std::uint32_t j  = full_[k];
            if (!kind_[j])
              continue;
            const Vec3   r  = xi - p.position[j];
            const double r2 = r.squaredNorm();
            if (r2 >= cut2 || r2 == 0.0)
              continue;
            const double dist  = std::sqrt(r2);
            const Vec3   gradW = (Kernel::derivative(dist, h) / dist) * r; // grad_i W_ij
            const double mj = p.mass_sph[j], rhoj = density_[j];
            // Pressure (symmetric, momentum-conserving volume form).
            const double pj = pressure_[j];
            const double coef = -Vi * (mj / rhoj) * (pi + pj);
            // The artificial terms (their work is booked, not conserved).
            double art = 0.0;
            if (eps > 0.0 && (Ri > 0.0 || pj < 0.0) && ki != ds && kind_[j] != ds)
              {
                const double R  = Ri + (pj < 0.0 ? -eps * pj : 0.0);
                const double fr = Kernel::value(dist, h) * inv_w_dp, f2 = fr * fr;
                art -= Vi * (mj / rhoj) * R * f2 * f2;
              }
            // Monaghan artificial viscosity, only for approaching pairs.
            const double vr = (vi - p.velocity[j]).dot(r);
            if (vr < 0.0)
              {
                const double mu = h * vr / (r2 + eta2);
                const double Pi = (-alpha * c * mu + beta * mu * mu) / (0.5 * (rhoi + rhoj));
                art -= mi * mj * Pi;
              }
            f += (coef + art) * gradW;
            if (art != 0.0) // most pairs carry none (separating, no tension)
              f_art += art * gradW;
          }
        p.force[i] += f;
        p.viscous_force[i] += f_art;
        artificial_power += f_art.dot(vi);
      }
    artificial_old_half_ = -0.5 * dt_ * artificial_power;
  }

  void Sph::compute(ParticleStorage &p, double dt, double max_step)
  {
    compute_density(p, dt, max_step);
    compute_pressure_forces(p);
  }

  void Sph::compute_pressure_forces(ParticleStorage &p)
  {
    update_pressures();
    if (par_.kernel == SphKernelType::wendland_c2)
      compute_forces<WendlandC2Kernel>(p);
    else
      compute_forces<CubicSplineKernel>(p);
  }

  void Sph::compute_density(ParticleStorage &p, double dt, double max_step)
  {
    if (!built_ || list_.needs_rebuild(p, max_step))
      rebuild(p);
    dt_ = dt;
    const bool wendland = par_.kernel == SphKernelType::wendland_c2;
    const std::size_t n = density_.size();
    if (par_.density == SphDensityMethod::summation)
      {
        if (wendland)
          compute_summation<WendlandC2Kernel>(p);
        else
          compute_summation<CubicSplineKernel>(p);
      }
    else
      {
        if (wendland)
          compute_density_rate<WendlandC2Kernel>(p);
        else
          compute_density_rate<CubicSplineKernel>(p);
        // rho += dt (R + D). The diffusion's change of the internal energy is
        // booked exactly, e(rho + dt (R + D)) - e(rho + dt R) per node; D is 0
        // everywhere when the diffusion is off, and nothing is evaluated.
        double work = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : work)
        for (std::size_t i = 0; i < n; ++i)
          if (kind_[i])
            {
              const double rho_r = density_[i] + dt * density_rate_[i];
              const double rho   = rho_r + dt * diffusion_rate_[i];
              if (diffusion_rate_[i] != 0.0)
                work -= p.mass_sph[i] * (par_.eos.internal_energy(rho, rest_density_[i]) -
                                         par_.eos.internal_energy(rho_r, rest_density_[i]));
              density_[i] = rho;
            }
        diffusion_work_ = work;
      }
  }

  double Sph::internal_energy(const ParticleStorage &p) const
  {
    double e = 0.0;
    for (std::size_t i = 0; i < kind_.size() && i < p.n_particles(); ++i)
      if (kind_[i])
        e += p.mass_sph[i] * par_.eos.internal_energy(density_[i], rest_density_[i]);
    return e;
  }

  double Sph::cfl_time_step(double v_max) const
  {
    return 0.25 * par_.smoothing_length / (par_.eos.sound_speed + v_max);
  }

  double Sph::max_speed(const ParticleStorage &p) const
  {
    double v2 = 0.0;
    for (std::size_t i = 0; i < kind_.size() && i < p.n_particles(); ++i)
      if (kind_[i] && kind_[i] != std::uint8_t(SphKind::boundary))
        v2 = std::max(v2, p.velocity[i].squaredNorm());
    return std::sqrt(v2);
  }

  void Sph::save(StateWriter &w, const std::string &prefix) const
  {
    w.put(prefix + "/density", density_);
    w.put(prefix + "/pressure", pressure_);
    w.put_count(prefix + "/built", built_ ? 1 : 0);
    list_.save(w, prefix + "/neighbors");
  }

  void Sph::restore(const StateReader &r, const std::string &prefix)
  {
    const std::size_t n = kind_.size();
    r.get(prefix + "/density", density_, n);
    r.get(prefix + "/pressure", pressure_, n);
    built_ = r.get_count(prefix + "/built") != 0;
    list_.set_skin(par_.skin);
    list_.restore(r, prefix + "/neighbors");
    if (built_)
      {
        if (list_.row_starts().size() != n + 1)
          throw StateError("'" + prefix + "/neighbors': the stored SPH list has another node "
                           "count than this scene");
        make_full_rows();
      }
  }
} // namespace floe::particles
