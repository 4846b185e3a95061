#include "structure/structure.h"

#include "simulation/input_error.h"

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/numerics/vector_tools.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace floe::structure
{
  using namespace dealii;
  using simulation::InputError;

  namespace
  {
    // Newmark average acceleration (trapezoidal rule): gamma = 1/2,
    // beta = 1/4. Unconditionally stable, second order, no numerical damping.
    constexpr double newmark_gamma = 0.5;
    constexpr double newmark_beta  = 0.25;
  } // namespace

  Structure::Structure(const StructureParameters &parameters)
    : prm_(parameters)
    , timer_(std::cerr, TimerOutput::never, TimerOutput::wall_times)
  {
    prm_.check();
  }

  Structure::~Structure()
  {
    // The solvers hold the factorised matrices: release them first.
    effective_solver_.reset();
    stiffness_solver_.reset();
    dof_handler_.clear();
  }

  unsigned int Structure::n_cells() const { return triangulation_.n_active_cells(); }

  void Structure::setup()
  {
    if (!Utilities::MPI::job_supports_mpi())
      throw std::logic_error("floe::structure::Structure needs MPI: create a "
                             "dealii::Utilities::MPI::MPI_InitFinalize first");
    {
      TimerOutput::Scope t(timer_, "mesh");
      make_grid();
    }
    {
      TimerOutput::Scope t(timer_, "setup");
      setup_system();
    }
    if (prm_.model != Model::rigid)
      {
        {
          TimerOutput::Scope t(timer_, "assemble");
          assemble_matrices();
        }
        setup_damping();
        if (prm_.model == Model::modal)
          setup_modal();
      }
    set_time_step(prm_.time_step);
    update_surfaces();
  }

  // Mesh from gmsh, and every named group checked before any work is done.
  void Structure::make_grid()
  {
    mesh_.read(prm_.mesh, prm_.mesh_parameters, prm_.mesh_directory, triangulation_, prm_.file,
               "Structure/Mesh/File");
    group_id(prm_.clamped_group, "Structure/Mesh/Clamped group");
    for (const auto &g : prm_.contact_groups)
      group_id(g, "Structure/Mesh/Contact groups");
    if (!prm_.deck_group.empty())
      group_id(prm_.deck_group, "Structure/Mesh/Deck group");
    if (!prm_.load_group.empty())
      group_id(prm_.load_group, "Structure/Run/Load group");
    if (prm_.refinements > 0)
      triangulation_.refine_global(prm_.refinements);
  }

  types::boundary_id Structure::group_id(const std::string &group, const std::string &entry) const
  {
    const types::boundary_id id = mesh_.boundary_id(group, entry);
    for (const auto &cell : triangulation_.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() && face->boundary_id() == id)
          return id;
    throw InputError(prm_.file, entry,
                     "the physical surface '" + group + "' of '" + mesh_.msh_file() +
                       "' has no face on the boundary of the mesh; check its Physical "
                       "Surface in the .geo");
  }

  void Structure::setup_system()
  {
    fe_ = std::make_unique<FESystem<3>>(FE_Q<3>(prm_.degree), 3);
    dof_handler_.reinit(triangulation_);
    dof_handler_.distribute_dofs(*fe_);

    constraints_.clear();
    VectorTools::interpolate_boundary_values(dof_handler_,
                                             mesh_.boundary_id(prm_.clamped_group,
                                                               "Structure/Mesh/Clamped group"),
                                             Functions::ZeroFunction<3>(3), constraints_);
    constraints_.close();

    const IndexSet owned = complete_index_set(dof_handler_.n_dofs());
    for (Vector *x : {&u_, &v_, &a_, &load_, &rhs_, &w1_, &w2_, &tmp_})
      x->reinit(owned, MPI_COMM_WORLD);

    if (prm_.model != Model::rigid)
      {
        DynamicSparsityPattern dsp(dof_handler_.n_dofs());
        DoFTools::make_sparsity_pattern(dof_handler_, dsp, constraints_, false);
        // The deck mass couples every dof of the deck face with every other
        // of the same component (a dense block, see assemble_matrices).
        for (auto &list : deck_dofs_)
          list.clear();
        if (prm_.deck_mass > 0)
          {
            const types::boundary_id deck = mesh_.boundary_id(prm_.deck_group, "Structure/Mesh/Deck group");
            std::vector<types::global_dof_index> face_dofs(fe_->n_dofs_per_face());
            for (const auto &cell : dof_handler_.active_cell_iterators())
              for (const auto &face : cell->face_iterators())
                if (face->at_boundary() && face->boundary_id() == deck)
                  {
                    face->get_dof_indices(face_dofs);
                    for (unsigned int k = 0; k < face_dofs.size(); ++k)
                      if (!constraints_.is_constrained(face_dofs[k]))
                        deck_dofs_[fe_->face_system_to_component_index(k).first].push_back(
                          face_dofs[k]);
                  }
            for (auto &list : deck_dofs_)
              {
                std::sort(list.begin(), list.end());
                list.erase(std::unique(list.begin(), list.end()), list.end());
                for (const auto i : list)
                  dsp.add_entries(i, list.begin(), list.end(), true);
              }
          }
        stiffness_.reinit(owned, owned, dsp, MPI_COMM_WORLD);
        mass_.reinit(owned, owned, dsp, MPI_COMM_WORLD);
        effective_.reinit(owned, owned, dsp, MPI_COMM_WORLD);
      }

    support_points_.resize(dof_handler_.n_dofs());
    DoFTools::map_dofs_to_support_points(MappingQ1<3>(), dof_handler_, support_points_);

    // Monitor points: the nearest mesh vertex (a node of every degree).
    monitors_.clear();
    for (const auto &p : mesh_.monitor_points())
      {
        MonitorNode m;
        m.name      = p.name;
        m.requested = p.position;
        double best = std::numeric_limits<double>::max();
        for (const auto &cell : dof_handler_.active_cell_iterators())
          for (const unsigned int v : cell->vertex_indices())
            {
              const double d = cell->vertex(v).distance(p.position);
              if (d < best)
                {
                  best     = d;
                  m.vertex = cell->vertex(v);
                  for (unsigned int c = 0; c < 3; ++c)
                    m.dofs[c] = cell->vertex_dof_index(v, c);
                }
            }
        monitors_.push_back(m);
      }

    surfaces_.clear();
    for (const auto &g : prm_.contact_groups)
      surfaces_.emplace(g, extract_surface(g, "Structure/Mesh/Contact groups"));
  }

  // K and M cell by cell (step-8), then the deck mass.
  void Structure::assemble_matrices()
  {
    const QGauss<3>   quadrature(prm_.degree + 1);
    FEValues<3>       fe_values(*fe_, quadrature,
                                update_values | update_gradients | update_JxW_values);
    const unsigned int dofs_per_cell = fe_->n_dofs_per_cell();
    FullMatrix<double> cell_k(dofs_per_cell, dofs_per_cell), cell_m(dofs_per_cell, dofs_per_cell);
    std::vector<types::global_dof_index> dofs(dofs_per_cell);

    const double lambda = prm_.lame_lambda(), mu = prm_.lame_mu(), rho = prm_.density;

    std::vector<unsigned int> component(dofs_per_cell);
    for (unsigned int i = 0; i < dofs_per_cell; ++i)
      component[i] = fe_->system_to_component_index(i).first;

    for (const auto &cell : dof_handler_.active_cell_iterators())
      {
        cell_k = 0;
        cell_m = 0;
        fe_values.reinit(cell);
        for (const unsigned int q : fe_values.quadrature_point_indices())
          {
            const double JxW = fe_values.JxW(q);
            for (unsigned int i = 0; i < dofs_per_cell; ++i)
              {
                const unsigned int ci   = component[i];
                const auto        &gi   = fe_values.shape_grad(i, q);
                const double       phii = fe_values.shape_value(i, q);
                for (unsigned int j = 0; j < dofs_per_cell; ++j)
                  {
                    const unsigned int cj = component[j];
                    const auto        &gj = fe_values.shape_grad(j, q);
                    // sigma(phi_j) : eps(phi_i) for phi = N e_c (step-8).
                    double k = gi[cj] * gj[ci] * mu + gi[ci] * gj[cj] * lambda;
                    if (ci == cj)
                      k += mu * (gi * gj);
                    cell_k(i, j) += k * JxW;
                    if (ci == cj)
                      cell_m(i, j) += rho * phii * fe_values.shape_value(j, q) * JxW;
                  }
              }
          }
        cell->get_dof_indices(dofs);
        constraints_.distribute_local_to_global(cell_k, dofs, stiffness_);
        constraints_.distribute_local_to_global(cell_m, dofs, mass_);
      }
    stiffness_.compress(VectorOperation::add);
    mass_.compress(VectorOperation::add);

    // The deck: a rigid mass m_deck that follows the mean motion of the deck
    // face, u_deck = g_d . u with g_d = (1/A) integral phi . e_d (the same
    // weights as a uniform traction). Its kinetic energy m/2 (g_d . v)^2 adds
    // m g_d g_d^T to M, an RBE3-like coupling: the deck's inertia reaches the
    // structure as a uniform traction and adds no stiffness. A mass spread
    // node by node instead would ride on the ovalisation of a thin-walled
    // tube's open end, and its modes would be local, not the platform's.
    if (prm_.deck_mass > 0)
      {
        const auto         &g = unit_traction(prm_.deck_group);
        std::vector<double> row;
        for (unsigned int d = 0; d < 3; ++d)
          {
            const auto &list = deck_dofs_[d];
            row.resize(list.size());
            for (const auto i : list)
              {
                const double gi = g[d][i];
                for (std::size_t k = 0; k < list.size(); ++k)
                  row[k] = prm_.deck_mass * gi * g[d][list[k]];
                mass_.add(i, list, row);
              }
          }
        mass_.compress(VectorOperation::add);
      }
  }

  double Structure::mass() const
  {
    double volume = 0.0;
    for (const auto &cell : triangulation_.active_cell_iterators())
      volume += cell->measure();
    return prm_.density * volume + prm_.deck_mass;
  }

  // Rayleigh coefficients with zeta exact at f_a and f_b:
  // zeta(w) = alpha/(2w) + beta w/2.
  void Structure::setup_damping()
  {
    alpha_ = beta_ = 0.0;
    if (prm_.damping_ratio <= 0)
      {
        if (prm_.model == Model::modal)
          compute_modes(prm_.n_modes);
        return;
      }
    double fa = prm_.damping_frequencies[0], fb = prm_.damping_frequencies[1];
    if (fa <= 0 || fb <= 0)
      {
        compute_modes(std::max(2u, prm_.model == Model::modal ? prm_.n_modes : 2u));
        fa = modes_.frequencies[0];
        fb = modes_.frequencies[1];
      }
    const double wa = 2 * M_PI * fa, wb = 2 * M_PI * fb, z = prm_.damping_ratio;
    alpha_ = 2 * z * wa * wb / (wa + wb);
    beta_  = 2 * z / (wa + wb);
    if (prm_.model == Model::modal && modes_.frequencies.size() < prm_.n_modes)
      compute_modes(prm_.n_modes);
  }

  // The modal model keeps the first n_modes modes, each damped as the
  // Rayleigh matrix damps it: zeta_i = alpha/(2 w_i) + beta w_i/2.
  void Structure::setup_modal()
  {
    std::vector<double> omega, zeta;
    for (unsigned int i = 0; i < prm_.n_modes && i < modes_.frequencies.size(); ++i)
      {
        const double w = 2 * M_PI * modes_.frequencies[i];
        omega.push_back(w);
        zeta.push_back(alpha_ / (2 * w) + beta_ * w / 2);
      }
    modal_.setup(omega, zeta);
    modal_force_ = Eigen::VectorXd::Zero(Eigen::Index(omega.size()));
  }

  void Structure::set_time_step(double dt)
  {
    if (!(dt > 0))
      throw InputError(prm_.file, "Structure/Run/Time step", "must be positive (s)");
    dt_ = dt;
    if (prm_.model == Model::elastic && dt != factorised_dt_)
      {
        TimerOutput::Scope t(timer_, "factorise");
        factorise();
      }
    if (prm_.model == Model::modal)
      modal_.set_time_step(dt);
  }

  // K_eff = K + a0 M + a1 C with C = alpha M + beta K, factorised once for
  // this step size; every later step is two products and one solve.
  void Structure::factorise()
  {
    const double a0 = 1.0 / (newmark_beta * dt_ * dt_);
    const double a1 = newmark_gamma / (newmark_beta * dt_);
    effective_.copy_from(stiffness_);
    effective_ *= 1.0 + a1 * beta_;
    effective_.add(a0 + a1 * alpha_, mass_);
    // A solver keeps a reference to its control: one control per solver, for
    // the life of the structure.
    effective_solver_ = std::make_unique<TrilinosWrappers::SolverDirect>(
      effective_control_, TrilinosWrappers::SolverDirect::AdditionalData(false, prm_.direct_solver));
    effective_solver_->initialize(effective_);
    factorised_dt_ = dt_;
  }

  Vector Structure::make_vector() const
  {
    Vector x;
    x.reinit(complete_index_set(dof_handler_.n_dofs()), MPI_COMM_WORLD);
    return x;
  }

  void Structure::clear_load() { load_ = 0.0; }

  double Structure::surface_area(const std::string &group)
  {
    const auto it = areas_.find(group);
    if (it != areas_.end())
      return it->second;
    const types::boundary_id id = mesh_.boundary_id(group, "");
    const QGauss<2>          q(3);
    FEFaceValues<3>          fv(*fe_, q, update_JxW_values);
    double                   area = 0.0;
    for (const auto &cell : dof_handler_.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == id)
          {
            fv.reinit(cell, f);
            for (const unsigned int k : fv.quadrature_point_indices())
              area += fv.JxW(k);
          }
    return areas_[group] = area;
  }

  // g_d = (1/A) integral over the group of phi_i . e_d: a total force F
  // spread uniformly over the surface is f = sum_d F_d g_d.
  const std::array<Vector, 3> &Structure::unit_traction(const std::string &group)
  {
    const auto it = unit_tractions_.find(group);
    if (it != unit_tractions_.end())
      return it->second;
    const types::boundary_id id   = mesh_.boundary_id(group, "");
    const double             area = surface_area(group);
    std::array<Vector, 3>    g{{make_vector(), make_vector(), make_vector()}};
    const QGauss<2>          q(prm_.degree + 1);
    FEFaceValues<3>          fv(*fe_, q, update_values | update_JxW_values);
    const unsigned int       n = fe_->n_dofs_per_cell();
    std::vector<types::global_dof_index> dofs(n);
    std::array<dealii::Vector<double>, 3> cell_g;
    for (auto &c : cell_g)
      c.reinit(n);
    for (const auto &cell : dof_handler_.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == id)
          {
            fv.reinit(cell, f);
            for (auto &c : cell_g)
              c = 0;
            for (const unsigned int k : fv.quadrature_point_indices())
              for (unsigned int i = 0; i < n; ++i)
                cell_g[fe_->system_to_component_index(i).first](i) +=
                  fv.shape_value(i, k) * fv.JxW(k) / area;
            cell->get_dof_indices(dofs);
            for (int d = 0; d < 3; ++d)
              constraints_.distribute_local_to_global(cell_g[d], dofs, g[d]);
          }
    for (auto &x : g)
      x.compress(VectorOperation::add);
    return unit_tractions_[group] = std::move(g);
  }

  double Structure::surface_average(const std::string &group, const Vector &field,
                                    unsigned int component)
  {
    return unit_traction(group)[component] * field;
  }

  void Structure::add_surface_load(const std::string &group, const Tensor<1, 3> &F)
  {
    const auto &g = unit_traction(group);
    for (int d = 0; d < 3; ++d)
      if (F[d] != 0.0)
        load_.add(F[d], g[d]);
  }

  void Structure::apply_surface_forces()
  {
    double *f = load_.begin();
    for (auto &[name, s] : surfaces_)
      {
        const auto &dofs  = s.dofs();
        const auto &force = s.forces();
        for (std::size_t k = 0; k < dofs.size(); ++k)
          for (int d = 0; d < 3; ++d)
            f[dofs[k][d]] += force[3 * k + d];
      }
  }

  void Structure::set_state(const Vector &u, const Vector &v, double t)
  {
    time_ = t;
    if (prm_.model == Model::rigid)
      {
        u_ = 0.0;
        v_ = 0.0;
        a_ = 0.0;
        update_surfaces();
        return;
      }
    if (prm_.model == Model::modal)
      {
        // q = Phi^T M u (the modes are M-orthonormal).
        const Eigen::Index   N = modal_.n_modes();
        Eigen::VectorXd      q(N), qd(N), p(N);
        mass_.vmult(w1_, u);
        mass_.vmult(w2_, v);
        for (Eigen::Index i = 0; i < N; ++i)
          {
            q[i]  = modes_.shapes[i] * w1_;
            qd[i] = modes_.shapes[i] * w2_;
            p[i]  = modes_.shapes[i] * load_;
          }
        modal_.set_state(q, qd, p);
        rebuild_from_modes();
        update_surfaces();
        return;
      }
    u_ = u;
    v_ = v;
    constraints_.set_zero(u_);
    constraints_.set_zero(v_);
    // M a = f - K u - C v, with C v = alpha M v + beta K v.
    tmp_ = load_;
    constraints_.set_zero(tmp_);
    stiffness_.vmult(w1_, u_);
    tmp_.add(-1.0, w1_);
    stiffness_.vmult(w1_, v_);
    tmp_.add(-beta_, w1_);
    mass_.vmult(w1_, v_);
    tmp_.add(-alpha_, w1_);
    constraints_.set_zero(tmp_);
    a_ = 0.0;
    if (tmp_.l2_norm() > 0)
      {
        SolverControl                 control(1000, 1e-13 * tmp_.l2_norm());
        SolverCG<Vector>              cg(control);
        TrilinosWrappers::PreconditionJacobi jacobi;
        jacobi.initialize(mass_);
        cg.solve(mass_, a_, tmp_, jacobi);
      }
    constraints_.set_zero(a_);
    update_surfaces();
  }

  void Structure::advance() { step(false); }

  void Structure::advance_with_mean_load() { step(true); }

  void Structure::step(bool mean_load)
  {
    TimerOutput::Scope t(timer_, "advance");
    switch (prm_.model)
      {
        case Model::rigid:
          break;
        case Model::elastic:
          if (mean_load)
            advance_elastic_mean_load();
          else
            advance_elastic();
          break;
        case Model::modal:
          project_load_on_modes();
          if (mean_load)
            damping_dissipated_ += modal_.advance_with_mean_load(modal_force_);
          else
            modal_.advance(modal_force_);
          rebuild_from_modes();
          break;
      }
    time_ += dt_;
    if (prm_.model != Model::rigid)
      update_surfaces();
  }

  // K_eff du = 2 f + M (4/dt v) - 2 K u, with K_eff = 4/dt^2 M + K + 2/dt C
  // (advance_elastic's): twice the midpoint equations written for
  // du = u_{n+1} - u_n (C v_bar = C du/dt, so C leaves the right side).
  void Structure::advance_elastic_mean_load()
  {
    constraints_.set_zero(load_);
    w1_.equ(4.0 / dt_, v_);
    mass_.vmult(rhs_, w1_);
    w2_.equ(2.0, u_);
    stiffness_.vmult(tmp_, w2_);
    rhs_.add(-1.0, tmp_);
    rhs_.add(2.0, load_);
    constraints_.set_zero(rhs_);
    effective_solver_->solve(tmp_, rhs_); // tmp = du
    constraints_.set_zero(tmp_);
    if (alpha_ != 0.0 || beta_ != 0.0)
      damping_dissipated_ += (alpha_ * mass_.matrix_norm_square(tmp_) +
                              beta_ * stiffness_.matrix_norm_square(tmp_)) / dt_;
    u_.add(1.0, tmp_);
    // v_{n+1} = 2 du/dt - v_n; a = (v_{n+1} - v_n)/dt, the step's mean.
    w1_ = v_;
    v_.sadd(-1.0, 2.0 / dt_, tmp_);
    a_.equ(1.0 / dt_, v_);
    a_.add(-1.0 / dt_, w1_);
  }

  // Newmark: rhs = f + M (a0 u + a2 v + a3 a) + C (a1 u + a4 v + a5 a);
  // with gamma = 1/2, beta = 1/4: a3 = a4 = 1, a5 = 0.
  void Structure::advance_elastic()
  {
    const double a0 = 1.0 / (newmark_beta * dt_ * dt_);
    const double a1 = newmark_gamma / (newmark_beta * dt_);
    const double a2 = 1.0 / (newmark_beta * dt_);
    constraints_.set_zero(load_);
    // w1 = a0 u + a2 v + a + alpha (a1 u + v); w2 = beta (a1 u + v).
    w2_.equ(a1, u_);
    w2_.add(1.0, v_);
    w1_.equ(a0, u_);
    w1_.add(a2, v_, 1.0, a_);
    w1_.add(alpha_, w2_);
    mass_.vmult(rhs_, w1_);
    if (beta_ != 0.0)
      {
        stiffness_.vmult(tmp_, w2_);
        rhs_.add(beta_, tmp_);
      }
    rhs_.add(1.0, load_);
    // tmp = u_{n+1}
    effective_solver_->solve(tmp_, rhs_);
    // a_{n+1} = a0 (u_{n+1} - u_n) - a2 v_n - a_n, stored in w1.
    w1_.equ(a0, tmp_);
    w1_.add(-a0, u_, -a2, v_);
    w1_.add(-1.0, a_);
    // v_{n+1} = v_n + dt ((1 - gamma) a_n + gamma a_{n+1})
    v_.add((1 - newmark_gamma) * dt_, a_, newmark_gamma * dt_, w1_);
    a_.swap(w1_);
    u_.swap(tmp_);
  }

  // The modal force Phi^T f of the current load.
  void Structure::project_load_on_modes()
  {
    for (Eigen::Index i = 0; i < modal_.n_modes(); ++i)
      modal_force_[i] = modes_.shapes[i] * load_;
  }

  // u = Phi q, v = Phi q', a = Phi q''.
  void Structure::rebuild_from_modes()
  {
    const Eigen::Index N = modal_.n_modes();
    u_ = 0.0;
    v_ = 0.0;
    a_ = 0.0;
    for (Eigen::Index i = 0; i < N; ++i)
      {
        u_.add(modal_.q[i], modes_.shapes[i]);
        v_.add(modal_.qd[i], modes_.shapes[i]);
        a_.add(modal_.qdd[i], modes_.shapes[i]);
      }
  }

  // K itself, factorised once: the static solve and the shift-invert of
  // the eigenproblem (natural_modes.cc) share it.
  TrilinosWrappers::SolverDirect &Structure::stiffness_solver()
  {
    if (!stiffness_solver_)
      {
        TimerOutput::Scope t(timer_, "factorise K");
        stiffness_solver_ = std::make_unique<TrilinosWrappers::SolverDirect>(
          stiffness_control_, TrilinosWrappers::SolverDirect::AdditionalData(false, prm_.direct_solver));
        stiffness_solver_->initialize(stiffness_);
      }
    return *stiffness_solver_;
  }

  void Structure::solve_static(Vector &u)
  {
    if (prm_.model == Model::rigid)
      throw std::logic_error("a rigid structure has no static solution");
    TrilinosWrappers::SolverDirect &solver = stiffness_solver();
    tmp_ = load_;
    constraints_.set_zero(tmp_);
    solver.solve(u, tmp_);
    constraints_.set_zero(u);
  }

  Energies Structure::energies() const
  {
    Energies e;
    if (prm_.model == Model::rigid)
      return e;
    if (prm_.model == Model::modal)
      {
        e.kinetic = modal_.kinetic_energy();
        e.strain  = modal_.strain_energy();
        return e;
      }
    e.kinetic = 0.5 * mass_.matrix_norm_square(v_);
    e.strain  = 0.5 * stiffness_.matrix_norm_square(u_);
    return e;
  }

  Tensor<1, 3> Structure::monitor_value(const Vector &field, unsigned int k) const
  {
    Tensor<1, 3> x;
    for (int d = 0; d < 3; ++d)
      x[d] = field[monitors_.at(k).dofs[d]];
    return x;
  }

  ContactSurface &Structure::surface(const std::string &group)
  {
    const auto it = surfaces_.find(group);
    if (it == surfaces_.end())
      throw std::invalid_argument("the structure has no contact surface '" + group +
                                  "' (list it in Structure/Mesh/Contact groups)");
    return it->second;
  }

  namespace
  {
    // One rank: the locally owned range is the whole vector.
    void put_vector(particles::StateWriter &w, const std::string &path, const Vector &x)
    {
      w.put_doubles(path, x.begin(), std::size_t(x.end() - x.begin()), 1);
    }
    void get_vector(const particles::StateReader &r, const std::string &path, Vector &x)
    {
      const std::size_t n = std::size_t(x.end() - x.begin());
      if (r.rows(path) != n)
        throw particles::StateError("'" + path + "' holds " + std::to_string(r.rows(path)) +
                                    " degrees of freedom, the structure has " +
                                    std::to_string(n));
      r.get_doubles(path, x.begin(), n, 1);
    }
  } // namespace

  void Structure::save(particles::StateWriter &w, const std::string &prefix) const
  {
    put_vector(w, prefix + "/displacement", u_);
    put_vector(w, prefix + "/velocity", v_);
    put_vector(w, prefix + "/acceleration", a_);
    put_vector(w, prefix + "/load", load_);
    w.put(prefix + "/time", time_);
    w.put(prefix + "/time_step", dt_);
    w.put(prefix + "/damping_dissipated", damping_dissipated_);
    const auto eig = [](const Eigen::VectorXd &v) {
      return std::vector<double>(v.data(), v.data() + v.size());
    };
    w.put(prefix + "/modal_q", eig(modal_.q));
    w.put(prefix + "/modal_qd", eig(modal_.qd));
    w.put(prefix + "/modal_qdd", eig(modal_.qdd));
  }

  void Structure::restore(const particles::StateReader &r, const std::string &prefix)
  {
    get_vector(r, prefix + "/displacement", u_);
    get_vector(r, prefix + "/velocity", v_);
    get_vector(r, prefix + "/acceleration", a_);
    get_vector(r, prefix + "/load", load_);
    time_ = r.get_double(prefix + "/time");
    damping_dissipated_ = r.get_double(prefix + "/damping_dissipated");
    if (r.get_double(prefix + "/time_step") != dt_)
      throw particles::StateError("'" + prefix + "/time_step': the structure's step differs "
                                  "from this run's");
    const auto eig = [&](const std::string &name, Eigen::VectorXd &v) {
      std::vector<double> x;
      r.get(prefix + "/" + name, x, std::size_t(v.size()));
      v = Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size()));
    };
    eig("modal_q", modal_.q);
    eig("modal_qd", modal_.qd);
    eig("modal_qdd", modal_.qdd);
    if (prm_.model != Model::rigid)
      update_surfaces();
  }

  void Structure::update_surfaces()
  {
    const double *u = u_.begin(), *v = v_.begin();
    for (auto &[name, s] : surfaces_)
      s.update(u, v);
  }

  // The faces of one physical surface as triangles over the face nodes:
  // the (p+1) x (p+1) nodes of a degree-p face form p x p small quads, each
  // split in two. Nodes are shared between faces (keyed by their x dof).
  ContactSurface Structure::extract_surface(const std::string &group,
                                            const std::string &entry) const
  {
    const types::boundary_id id = group_id(group, entry);
    const FiniteElement<3>  &base = fe_->base_element(0);
    const unsigned int       p    = prm_.degree;
    const auto              &unit = base.get_unit_face_support_points();
    const unsigned int       dofs_per_face = fe_->n_dofs_per_face();

    std::map<types::global_dof_index, unsigned int> node_of;
    std::vector<std::array<std::uint64_t, 3>>       node_dofs;
    std::vector<double>                             reference;
    std::vector<ContactSurface::Triangle>           triangles;
    std::vector<types::global_dof_index>            face_dofs(dofs_per_face);
    std::vector<unsigned int> lattice((p + 1) * (p + 1));

    for (const auto &cell : dof_handler_.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        {
          const auto face = cell->face(f);
          if (!face->at_boundary() || face->boundary_id() != id)
            continue;
          face->get_dof_indices(face_dofs);
          // Group the face dofs into nodes (one scalar support point each).
          std::vector<std::array<std::uint64_t, 3>> local(unit.size());
          for (unsigned int k = 0; k < dofs_per_face; ++k)
            {
              const auto ci = fe_->face_system_to_component_index(k);
              local[ci.second][ci.first] = face_dofs[k];
            }
          for (unsigned int s = 0; s < unit.size(); ++s)
            {
              const unsigned int i = (unsigned int)std::lround(unit[s][0] * p);
              const unsigned int j = (unsigned int)std::lround(unit[s][1] * p);
              auto [it, added] = node_of.emplace(local[s][0], (unsigned int)node_dofs.size());
              if (added)
                {
                  node_dofs.push_back(local[s]);
                  const Point<3> &x = support_points_[local[s][0]];
                  reference.insert(reference.end(), {x[0], x[1], x[2]});
                }
              lattice[j * (p + 1) + i] = it->second;
            }
          // Outward: away from the cell's centre.
          const Tensor<1, 3> out = face->center() - cell->center();
          auto add = [&](unsigned int a, unsigned int b, unsigned int c) {
            const Point<3> A(reference[3 * a], reference[3 * a + 1], reference[3 * a + 2]);
            const Point<3> B(reference[3 * b], reference[3 * b + 1], reference[3 * b + 2]);
            const Point<3> C(reference[3 * c], reference[3 * c + 1], reference[3 * c + 2]);
            if (cross_product_3d(B - A, C - A) * out >= 0)
              triangles.push_back({{a, b, c}});
            else
              triangles.push_back({{a, c, b}});
          };
          for (unsigned int j = 0; j < p; ++j)
            for (unsigned int i = 0; i < p; ++i)
              {
                const unsigned int n00 = lattice[j * (p + 1) + i], n10 = lattice[j * (p + 1) + i + 1];
                const unsigned int n01 = lattice[(j + 1) * (p + 1) + i];
                const unsigned int n11 = lattice[(j + 1) * (p + 1) + i + 1];
                add(n00, n10, n11);
                add(n00, n11, n01);
              }
        }
    ContactSurface s;
    s.assign(group, std::move(triangles), std::move(node_dofs), std::move(reference));
    return s;
  }
} // namespace floe::structure
