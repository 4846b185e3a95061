#include "particles/plate_added_mass.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace floe::particles
{
  namespace
  {
    /// int int 1/|x - x'| dA dA' over the unit square: (4/3)(1 - sqrt 2 +
    /// 3 ln(1 + sqrt 2)); a square of side L has L^3 times this.
    constexpr double unit_square_self = 2.9732095982473780;
    /// Neighbours within this many cells get the quadrature, not 1/R.
    constexpr int near_cells = 3;
    constexpr int sub_cells  = 16;
    constexpr double relative_tolerance = 1e-10;
    constexpr int    refactor_after     = 8; ///< CG iterations that ask for a new factor
    /// The most CG iterations of one solve: the dense solver's earlier
    /// factor brings it to a few; the fft solver's circulant to tens.
    constexpr int max_iterations_dense = 100, max_iterations_fft = 400;

    /// Mean of 1/|x - x'| between the unit cells [0,1]^2 and (di, dj) +
    /// [0,1]^2, by midpoint quadrature on sub_cells^2 sub-squares with each
    /// sub-square's own integral for the coincident pairs.
    double unit_cell_mean_inverse_distance(int di, int dj)
    {
      const double h = 1.0 / sub_cells;
      double sum = 0.0;
      for (int a = 0; a < sub_cells; ++a)
        for (int b = 0; b < sub_cells; ++b)
          for (int c = 0; c < sub_cells; ++c)
            for (int d = 0; d < sub_cells; ++d)
              {
                const double dx = di + (c - a) * h, dy = dj + (d - b) * h;
                const double r2 = dx * dx + dy * dy;
                sum += r2 > 0.0 ? h * h * h * h / std::sqrt(r2) : unit_square_self * h * h * h;
              }
      return sum;
    }
  } // namespace

  PlateAddedMass::PlateAddedMass(const PlateAddedMassParameters &par) : par_(par)
  {
    const double s = par_.cell_size;
    if (!(s > 0.0) || !(par_.footprint > 0.0) || !(par_.density > 0.0))
      throw std::invalid_argument("plate added mass: the cell size, the footprint per particle "
                                  "and the water density must be positive");
    if (!(par_.lid_depth >= 0.0))
      throw std::invalid_argument("plate added mass: the lid's depth must be 0 (no limit) or "
                                  "positive");
    nx_ = std::size_t(std::max(1.0, std::ceil((par_.x_upper - par_.x_lower) / s)));
    ny_ = std::size_t(std::max(1.0, std::ceil((par_.y_upper - par_.y_lower) / s)));
    if (nx_ * ny_ > 40000)
      throw std::invalid_argument("plate added mass: a grid of " + std::to_string(nx_) + " x " +
                                  std::to_string(ny_) + " cells of " + std::to_string(s) +
                                  " m is too fine; give Water/Added mass cell size a larger value");
    inverse_distance_.assign(nx_ * ny_, 0.0);
    for (std::size_t j = 0; j < ny_; ++j)
      for (std::size_t i = 0; i < nx_; ++i)
        {
          const bool near = int(i) <= near_cells && int(j) <= near_cells;
          const double unit = near ? unit_cell_mean_inverse_distance(int(i), int(j))
                                   : 1.0 / std::hypot(double(i), double(j));
          inverse_distance_[i + nx_ * j] = unit / s;
        }
    if (par_.solver == AddedMassSolver::fft)
      {
        // <1/R> with a zero diagonal (the self terms are the cells' own),
        // continued as the centres' 1/R beyond the grid's offsets.
        convolution_ = std::make_unique<EvenKernelConvolution>(
          nx_, ny_, [&](std::size_t di, std::size_t dj) {
            if (di == 0 && dj == 0)
              return 0.0;
            if (di < nx_ && dj < ny_)
              return inverse_distance_[di + nx_ * dj];
            return 1.0 / (s * std::hypot(double(di), double(dj)));
          });
        grid_x_.assign(nx_ * ny_, 0.0);
        grid_y_.assign(nx_ * ny_, 0.0);
        multiplier_.assign(convolution_->n_modes(), 0.0);
      }
    slot_.assign(nx_ * ny_, npos);
    column_mass_.assign(nx_ * ny_, 0.0);
    column_force_.assign(nx_ * ny_, 0.0);
    coverage_.assign(nx_ * ny_, 0.0);
    column_momentum_.assign(nx_ * ny_, 0.0);
  }

  std::size_t PlateAddedMass::cell_of(double x, double y) const
  {
    const double fx = (x - par_.x_lower) / par_.cell_size, fy = (y - par_.y_lower) / par_.cell_size;
    if (!(fx >= 0.0) || !(fy >= 0.0) || fx >= double(nx_) || fy >= double(ny_))
      return n_cells();
    return std::size_t(fx) + nx_ * std::size_t(fy);
  }

  double PlateAddedMass::mean_inverse_distance(std::size_t c, std::size_t d) const
  {
    const std::size_t ic = c % nx_, jc = c / nx_, id = d % nx_, jd = d / nx_;
    const std::size_t di = ic > id ? ic - id : id - ic, dj = jc > jd ? jc - jd : jd - jc;
    return inverse_distance_[di + nx_ * dj];
  }

  std::vector<double> PlateAddedMass::water_force(const std::vector<std::size_t> &cells,
                                                  const std::vector<double> &area,
                                                  const std::vector<double> &acceleration) const
  {
    const double k = par_.density / (2.0 * M_PI);
    std::vector<double> w(cells.size(), 0.0);
    for (std::size_t a = 0; a < cells.size(); ++a)
      {
        double sum = unit_square_self * std::pow(area[a], 1.5) * acceleration[a];
        for (std::size_t b = 0; b < cells.size(); ++b)
          if (b != a)
            sum += area[a] * area[b] * mean_inverse_distance(cells[a], cells[b]) * acceleration[b];
        w[a] = -k * sum;
      }
    return w;
  }

  void PlateAddedMass::extend_inverse_distances()
  {
    // The set only grows, by appending: fill the new rows and columns.
    const long old = inverse_distances_.rows(), n = long(active_.size());
    if (old == n || par_.solver == AddedMassSolver::fft) // the fft solver has no matrix
      return;
    inverse_distances_.conservativeResize(n, n);
    for (long a = 0; a < n; ++a)
      for (long b = std::max(a, old); b < n; ++b)
        {
          const double t = a == b ? 0.0 : mean_inverse_distance(active_[std::size_t(a)], active_[std::size_t(b)]);
          inverse_distances_(a, b) = inverse_distances_(b, a) = t;
        }
  }

  void PlateAddedMass::apply_added_mass(const Eigen::VectorXd &x, Eigen::VectorXd &y)
  {
    // y = (diag(m) + M_a) x over the cells in the system, M_a = rho_w/(2 pi)
    // (A T A + the self terms), T the cells' <1/R> with a zero diagonal.
    const double k = par_.density / (2.0 * M_PI);
    if (par_.solver == AddedMassSolver::fft)
      {
        // T (A x) as the grid's convolution, the cells outside the system zero.
        const long n = long(active_.size());
        scratch_ = area_.cwiseProduct(x);
        grid_product(scratch_, convolution_->symbol());
        y.resize(n);
        for (long a = 0; a < n; ++a)
          y[a] = mass_[a] * x[a] +
                 k * (area_[a] * grid_y_[active_[std::size_t(a)]] + self_[a] * x[a]);
        return;
      }
    scratch_ = area_.cwiseProduct(x);
    symmetric_product(inverse_distances_, scratch_, y);
    y = mass_.cwiseProduct(x) + k * (area_.cwiseProduct(y) + self_.cwiseProduct(x));
  }

  void PlateAddedMass::precondition(const Eigen::VectorXd &r, Eigen::VectorXd &z)
  {
    if (par_.solver == AddedMassSolver::dense)
      {
        symmetric_product(preconditioner_, r, z);
        return;
      }
    // z = d0 D^-1/2 C^-1 D^-1/2 r, C^-1 on the padded grid mode by mode.
    const long n = long(active_.size());
    scratch_ = inverse_sqrt_diagonal_.cwiseProduct(r);
    grid_product(scratch_, multiplier_);
    z.resize(n);
    for (long a = 0; a < n; ++a)
      z[a] = full_cell_diagonal_ * inverse_sqrt_diagonal_[a] * grid_y_[active_[std::size_t(a)]];
  }

  void PlateAddedMass::grid_product(const Eigen::VectorXd &v, const std::vector<double> &multiplier)
  {
    std::fill(grid_x_.begin(), grid_x_.end(), 0.0);
    for (long a = 0; a < v.size(); ++a)
      grid_x_[active_[std::size_t(a)]] = v[a];
    convolution_->apply_multiplier(multiplier, grid_x_.data(), grid_y_.data());
  }

  void PlateAddedMass::prepare_fft_solve()
  {
    // The uniform sheet's operator per cell, C = m I + k (s^4 T + self):
    // m the covered cells' mass per full cell (so that a sheet of partly
    // covered cells gets its own density), its modes m + k (s^4 T^ +
    // 2.9732 s^3) (T^ the zero-diagonal kernel's symbol). The circulant of
    // 1/R is positive; that of its zero-diagonal part plus the self term
    // is too, up to the padded grid's round-off: held above m.
    const double k = par_.density / (2.0 * M_PI), s = par_.cell_size, s2 = s * s;
    const long   n = long(active_.size());
    double mass = 0.0, cover = 0.0;
    inverse_sqrt_diagonal_.resize(n);
    for (long a = 0; a < n; ++a)
      {
        inverse_sqrt_diagonal_[a] = 1.0 / std::sqrt(mass_[a] + k * self_[a]);
        if (area_[a] > 0.0)
          mass += mass_[a], cover += area_[a] / s2;
      }
    const double m = cover > 0.0 ? mass / cover : par_.density * s2 * s;
    full_cell_diagonal_ = m + k * unit_square_self * s2 * s;
    const std::vector<double> &symbol = convolution_->symbol();
    for (std::size_t q = 0; q < symbol.size(); ++q)
      multiplier_[q] = 1.0 / std::max(m, full_cell_diagonal_ + k * s2 * s2 * symbol[q]);
    // The start: the last solution where a cell was in the system, and its
    // Jacobi value for a cell that joined since (cells join at the end; a
    // rebuild renumbers them and starts afresh).
    const long old = std::min<long>(acceleration_.size(), n);
    acceleration_.conservativeResize(n);
    for (long a = old; a < n; ++a)
      acceleration_[a] = rhs_[a] * inverse_sqrt_diagonal_[a] * inverse_sqrt_diagonal_[a];
  }

  void PlateAddedMass::symmetric_product(const Eigen::MatrixXd &S, const Eigen::VectorXd &x,
                                         Eigen::VectorXd &y)
  {
    // S is symmetric, so row i is column i, contiguous in memory: each entry
    // of y is one dot product of its own, the same whichever thread takes
    // it (the result does not depend on the thread count). The system is
    // hundreds to thousands of cells, its matrices megabytes: the product
    // is limited by memory, and two threads read it at twice the rate.
    const long n = S.rows();
    y.resize(n);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
      y[i] = S.col(i).dot(x);
  }

  void PlateAddedMass::refactor()
  {
    const double k = par_.density / (2.0 * M_PI);
    factored_matrix_ = k * (area_.asDiagonal() * inverse_distances_ * area_.asDiagonal());
    factored_matrix_.diagonal() += mass_ + k * self_;
    factor_.compute(factored_matrix_);
    invert_factored_matrix();
    factored_active_ = active_;
    ++n_factorizations_;
  }

  void PlateAddedMass::invert_factored_matrix()
  {
    // The preconditioner as an explicit inverse: each CG iteration then
    // applies it as a symmetric product, which runs on every thread, where
    // the factor's two triangular solves are serial. It costs about 2 n^3
    // once per factor, against the n^2 saved in every iteration of the
    // hundreds of steps between factors. Symmetrised, since the solve's
    // rounding is not.
    const long      n   = factored_matrix_.rows();
    Eigen::MatrixXd inv = factor_.solve(Eigen::MatrixXd::Identity(n, n));
    preconditioner_     = 0.5 * (inv + inv.transpose());
  }

  void PlateAddedMass::solve()
  {
    // Conjugate gradients on (diag(m) + M_a) a = F, preconditioned by the
    // inverse of the last factored matrix (exact when it was just computed).
    const long n   = long(active_.size());
    const bool fft = par_.solver == AddedMassSolver::fft;
    if (fft)
      prepare_fft_solve();
    else if (factored_active_ != active_ || factor_.info() != Eigen::Success)
      {
        refactor();
        acceleration_ = factor_.solve(rhs_);
      }
    else if (acceleration_.size() != n)
      acceleration_ = factor_.solve(rhs_);
    r_.resize(n);
    q_.resize(n);
    apply_added_mass(acceleration_, q_);
    r_.noalias() = rhs_ - q_;
    const double f_norm = rhs_.norm(), target = relative_tolerance * f_norm;
    last_iterations_ = 0;
    last_converged_  = r_.norm() <= target;
    last_relative_residual_ = f_norm > 0.0 ? r_.norm() / f_norm : 0.0;
    if (last_converged_)
      return;
    precondition(r_, z_);
    d_ = z_;
    double rz = r_.dot(z_);
    const int max_iterations = fft ? max_iterations_fft : max_iterations_dense;
    for (int it = 1; it <= max_iterations; ++it)
      {
        apply_added_mass(d_, q_);
        const double alpha = rz / d_.dot(q_);
        acceleration_.noalias() += alpha * d_;
        r_.noalias() -= alpha * q_;
        last_iterations_ = it;
        last_converged_  = r_.norm() <= target;
        if (last_converged_)
          break;
        precondition(r_, z_);
        const double rz_new = r_.dot(z_);
        d_ = z_ + (rz_new / rz) * d_;
        rz = rz_new;
      }
    last_relative_residual_ = r_.norm() / f_norm;
    if (!fft && last_iterations_ > refactor_after)
      factored_active_.clear(); // the factor is stale: a new one next step
  }

  template <typename Visit>
  void PlateAddedMass::for_each_share(std::size_t i, Visit &&visit) const
  {
    const Share &sh = share_[i];
    for (long dj = 0; dj < 2; ++dj)
      for (long di = 0; di < 2; ++di)
        {
          const long ii = sh.i0 + di, jj = sh.j0 + dj;
          if (ii < 0 || jj < 0 || ii >= long(nx_) || jj >= long(ny_))
            continue;
          const double w =
            sh.lid * (di ? sh.tx : 1.0 - sh.tx) * (dj ? sh.ty : 1.0 - sh.ty);
          if (w > 0.0)
            visit(std::size_t(ii) + nx_ * std::size_t(jj), w);
        }
  }

  void PlateAddedMass::compute(ParticleStorage &p, const Vec3 &gravity, std::size_t n_ice)
  {
    const std::size_t n = std::min(n_ice, p.n_particles());
    const double      s = par_.cell_size;
    share_.resize(n);
    std::fill(column_mass_.begin(), column_mass_.end(), 0.0);
    std::fill(column_force_.begin(), column_force_.end(), 0.0);
    std::fill(coverage_.begin(), coverage_.end(), 0.0);
    std::fill(column_momentum_.begin(), column_momentum_.end(), 0.0);
    // The nodes' shares in parallel (each its own), then their sums over
    // the cells in node order, so that the result does not depend on the
    // thread count.
    std::size_t outside = 0;
#pragma omp parallel for schedule(static) reduction(+ : outside)
    for (std::size_t i = 0; i < n; ++i)
      {
        Share &sh = share_[i];
        sh.in_water = false;
        const Vec3 &x = p.position[i];
        if (p.radius[i] <= 0.0 || p.inv_mass[i] == 0.0 || x.z() - p.radius[i] >= par_.level)
          continue;
        // Below the lid (its depth d): a share falling from 1 at d to 0 at 2 d.
        const double depth = par_.level - x.z(), d = par_.lid_depth;
        sh.lid = d > 0.0 ? std::clamp(2.0 - depth / d, 0.0, 1.0) : 1.0;
        if (sh.lid == 0.0)
          continue;
        if (cell_of(x.x(), x.y()) == n_cells())
          {
            ++outside;
            continue;
          }
        // The node's share w of the four nearest cell centres (bilinear):
        // its mass, vertical force, momentum and footprint go to the cells
        // in these shares, and its water force comes back in them.
        const double fx = (x.x() - par_.x_lower) / s - 0.5, fy = (x.y() - par_.y_lower) / s - 0.5;
        sh.i0 = long(std::floor(fx)), sh.j0 = long(std::floor(fy));
        sh.tx = fx - double(sh.i0), sh.ty = fy - double(sh.j0);
        sh.in_water = true;
      }
    n_outside_ = outside;
    bool grown = false;
    for (std::size_t i = 0; i < n; ++i)
      {
        if (!share_[i].in_water)
          continue;
        const double m = p.mass(i), f = p.force[i].z() + m * gravity.z(), mv = m * p.velocity[i].z();
        for_each_share(i, [&](std::size_t c, double w) {
          column_mass_[c] += w * m;
          column_force_[c] += w * f;
          column_momentum_[c] += w * mv;
          coverage_[c] += w * par_.footprint;
          if (slot_[c] == npos)
            {
              slot_[c] = active_.size();
              active_.push_back(c);
              grown = true;
            }
        });
      }
    // Cells once covered stay in the system (an uncovered one as a
    // decoupled row), so that the factor is recomputed only when the set
    // grows. A drifting sheet leaves cells behind: once more than a quarter
    // of the system is uncovered, it is rebuilt from the covered cells, in
    // cell order.
    std::size_t uncovered = 0;
    for (const std::size_t c : active_)
      uncovered += column_mass_[c] == 0.0;
    if (uncovered > std::max<std::size_t>(16, (active_.size() - uncovered) / 4))
      {
        std::vector<std::size_t> covered;
        for (const std::size_t c : active_)
          {
            slot_[c] = npos;
            if (column_mass_[c] > 0.0)
              covered.push_back(c);
          }
        std::sort(covered.begin(), covered.end());
        active_ = covered;
        for (std::size_t a = 0; a < active_.size(); ++a)
          slot_[active_[a]] = a;
        inverse_distances_.resize(0, 0);
        acceleration_.resize(0);
        grown = true;
        ++n_rebuilds_;
      }
    const long na = long(active_.size());
    total_force_ = 0.0;
    old_power_   = 0.0;
    if (na == 0)
      return;
    const double full = s * s, decoupled = par_.density * s * s * s;
    area_.resize(na);
    self_.resize(na);
    mass_.resize(na);
    rhs_.resize(na);
    for (long a = 0; a < na; ++a)
      {
        const std::size_t c = active_[std::size_t(a)];
        const bool covered = column_mass_[c] > 0.0;
        area_[a] = covered ? std::min(full, coverage_[c]) : 0.0;
        self_[a] = unit_square_self * area_[a] * std::sqrt(area_[a]);
        mass_[a] = covered ? column_mass_[c] : decoupled;
        rhs_[a]  = covered ? column_force_[c] : 0.0;
      }
    if (grown)
      {
        extend_inverse_distances();
        factored_active_.clear();
      }
    solve();
    // The water's force on each column, -(M_a a)_c = m_c a_c - F_c.
    water_force_.resize(na);
    for (long a = 0; a < na; ++a)
      {
        const std::size_t c = active_[std::size_t(a)];
        const bool covered = column_mass_[c] > 0.0;
        water_force_[a] = covered ? mass_[a] * acceleration_[a] - rhs_[a] : 0.0;
        total_force_ += water_force_[a];
        if (covered)
          old_power_ += water_force_[a] * column_momentum_[c] / column_mass_[c];
      }
    // Back to the nodes in the same shares: f_i = sum_c w_ic m_i W_c / m_c.
    // The nodes' effective inverse mass M^-1 - B^T (D^-1 - (D + M_a)^-1) B
    // (B the shares, D = diag(m_c)) stays symmetric and positive
    // (Cauchy-Schwarz on the shares), so the step is as stable as without
    // the water; with shares of one cell each it is the exact solve.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        if (!share_[i].in_water)
          continue;
        double f = 0.0;
        for_each_share(i, [&](std::size_t c, double w) {
          f += w * water_force_[long(slot_[c])] / column_mass_[c];
        });
        p.force[i].z() += p.mass(i) * f;
      }
  }

  void PlateAddedMass::finish_step(const ParticleStorage &p, double dt)
  {
    // The new-velocity half: sum_c W_c v_c,new with this step's shares.
    const long na = long(active_.size());
    if (na == 0)
      return;
    std::fill(column_momentum_.begin(), column_momentum_.end(), 0.0);
    for (std::size_t i = 0; i < share_.size(); ++i)
      if (share_[i].in_water)
        {
          const double mv = p.mass(i) * p.velocity[i].z();
          for_each_share(i, [&](std::size_t c, double w) { column_momentum_[c] += w * mv; });
        }
    double new_power = 0.0;
    for (long a = 0; a < na; ++a)
      {
        const std::size_t c = active_[std::size_t(a)];
        if (column_mass_[c] > 0.0)
          new_power += water_force_[a] * column_momentum_[c] / column_mass_[c];
      }
    energy_taken_ -= 0.5 * dt * (old_power_ + new_power);
  }

  void PlateAddedMass::save(StateWriter &w, const std::string &prefix) const
  {
    w.put(prefix + "energy_taken", energy_taken_);
    // The grid the cells are numbered on: a run carried on to a later End
    // time spans a longer drift, so its grid has more cells.
    w.put(prefix + "grid", std::vector<double>{par_.x_lower, par_.y_lower, par_.cell_size,
                                               double(nx_), double(ny_)});
    w.put(prefix + "cells", active_);
    w.put(prefix + "factored_cells", factored_active_);
    const std::size_t nf = std::size_t(factored_matrix_.rows());
    w.put_count(prefix + "factored_size", factored_active_.empty() ? 0 : nf);
    if (!factored_active_.empty())
      w.put_doubles(prefix + "factored_matrix", factored_matrix_.data(), nf, nf);
    w.put(prefix + "acceleration",
          std::vector<double>(acceleration_.data(), acceleration_.data() + acceleration_.size()));
    w.put_count(prefix + "factorizations", n_factorizations_);
    w.put_count(prefix + "rebuilds", n_rebuilds_);
  }

  bool PlateAddedMass::holds_grid(const StateReader &r, const std::string &prefix)
  {
    try
      {
        return r.rows(prefix + "grid") == 5;
      }
    catch (const StateError &)
      {
        return false; // written before the grid was kept (2026-12-21)
      }
  }

  void PlateAddedMass::restore(const StateReader &r, const std::string &prefix)
  {
    energy_taken_ = r.get_double(prefix + "energy_taken");
    std::vector<std::size_t> cells, factored_cells;
    r.get(prefix + "cells", cells);
    r.get(prefix + "factored_cells", factored_cells);
    // Renumber the cells from the grid that wrote them to this run's (none
    // kept: a checkpoint written to this run's End time, on its grid).
    if (holds_grid(r, prefix))
      {
        std::vector<double> g;
        r.get(prefix + "grid", g, 5);
        const std::size_t nx_old = std::size_t(g[3]);
        const double      di = (g[0] - par_.x_lower) / par_.cell_size;
        const double      dj = (g[1] - par_.y_lower) / par_.cell_size;
        const long        oi = std::lround(di), oj = std::lround(dj);
        if (g[2] != par_.cell_size || std::abs(di - double(oi)) > 1e-6 ||
            std::abs(dj - double(oj)) > 1e-6 || !(nx_old >= 1))
          throw StateError("'" + prefix + "grid' is not this run's added-mass grid shifted by whole "
                           "cells (another Water/Added mass cell size, or a drift against the "
                           "x or y axis with another End time)");
        const auto renumber = [&](std::vector<std::size_t> &v) {
          for (std::size_t &c : v)
            {
              const long i = long(c % nx_old) + oi, j = long(c / nx_old) + oj;
              if (i < 0 || j < 0 || i >= long(nx_) || j >= long(ny_))
                throw StateError("'" + prefix + "cells' reach outside this run's added-mass grid");
              c = std::size_t(i) + nx_ * std::size_t(j);
            }
        };
        renumber(cells);
        renumber(factored_cells);
      }
    for (const std::size_t c : active_)
      slot_[c] = npos;
    active_.clear();
    for (const std::size_t c : cells)
      {
        if (c >= n_cells() || slot_[c] != npos)
          throw StateError("'" + prefix + "cells' does not fit this run's added-mass grid");
        slot_[c] = active_.size();
        active_.push_back(c);
      }
    inverse_distances_.resize(0, 0);
    extend_inverse_distances();
    factored_active_ = factored_cells;
    const std::size_t nf = r.get_count(prefix + "factored_size");
    if (nf != (factored_active_.empty() ? 0 : factored_active_.size()))
      throw StateError("'" + prefix + "factored_size' does not match its cells");
    if (nf > 0)
      {
        factored_matrix_.resize(long(nf), long(nf));
        r.get_doubles(prefix + "factored_matrix", factored_matrix_.data(), nf, nf);
        factor_.compute(factored_matrix_);
        invert_factored_matrix();
      }
    std::vector<double> a;
    r.get(prefix + "acceleration", a);
    acceleration_ = Eigen::Map<const Eigen::VectorXd>(a.data(), long(a.size()));
    n_factorizations_ = r.get_count(prefix + "factorizations");
    n_rebuilds_       = r.get_count(prefix + "rebuilds");
  }
} // namespace floe::particles
