// floe's structure: a deal.II linear-elastic finite-element model of a
// gmsh-meshed offshore structure (DESIGN.md "Layout": structure/), in the
// manner of deal.II's step-8 (elasticity) and step-18 (dynamics). The
// private functions are the algorithm's verbs: make_grid, setup_system,
// assemble_matrices, factorise, advance; natural_modes.cc adds
// compute_modes, structure_output.cc the ParaView output.
//
// Equations: M a + C v + K u = f on the free dofs, u = 0 on the clamped
// group; K and M from isotropic linear elasticity (E, nu, rho) with vector
// FE_Q of degree 1 or 2, M consistent (plus the deck's lumped mass on the
// mean motion of the deck face), C = alpha M + beta K (Rayleigh). Time stepping:
// Newmark average acceleration (gamma = 1/2, beta = 1/4), unconditionally
// stable and free of numerical damping, with K_eff = K + a0 M + a1 C
// factorised once (Trilinos Amesos) and reused every step.
//
// The three models of a scene share this class: rigid builds the mesh and
// the surfaces only; elastic steps the full system; modal steps the lowest
// N modes (modal_dynamics.h) and rebuilds u, v, a from them.
#pragma once

#include "structure/contact_surface.h"
#include "structure/gmsh_mesh.h"
#include "structure/modal_dynamics.h"
#include "structure/parameters.h"

#include "particles/state_archive.h"

#include <deal.II/base/tensor.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace floe::structure
{
  using Vector = dealii::TrilinosWrappers::MPI::Vector;
  using Matrix = dealii::TrilinosWrappers::SparseMatrix;

  /// The lowest natural modes: K phi = w^2 M phi, phi^T M phi = 1.
  struct NaturalModes
  {
    std::vector<double> frequencies; ///< Hz, ascending
    std::vector<Vector> shapes;      ///< mass-normalised mode shapes
  };

  struct Energies
  {
    double kinetic = 0.0; ///< v^T M v / 2 (J)
    double strain  = 0.0; ///< u^T K u / 2 (J)
    double total() const { return kinetic + strain; }
  };

  /// A monitor point followed at its nearest mesh vertex.
  struct MonitorNode
  {
    std::string                  name;
    dealii::Point<3>             requested, vertex;
    std::array<std::uint64_t, 3> dofs{};
  };

  class Structure
  {
  public:
    /// Needs MPI to be initialised (dealii::Utilities::MPI::MPI_InitFinalize):
    /// the matrices are Trilinos (Epetra) matrices.
    explicit Structure(const StructureParameters &parameters);
    ~Structure();

    /// Mesh, dofs, matrices, damping, the contact surfaces and, for the
    /// modal model (or damping at f1, f2), the natural modes. Errors in the
    /// input (missing mesh, unknown physical group) throw InputError.
    void setup();

    const StructureParameters &parameters() const { return prm_; }
    Model                      model() const { return prm_.model; }
    const GmshMesh            &mesh() const { return mesh_; }
    const dealii::DoFHandler<3> &dof_handler() const { return dof_handler_; }
    const dealii::AffineConstraints<double> &constraints() const { return constraints_; }
    unsigned int                n_cells() const;
    std::size_t                 n_dofs() const { return dof_handler_.n_dofs(); }
    const Matrix               &stiffness_matrix() const { return stiffness_; }
    const Matrix               &mass_matrix() const { return mass_; }
    /// Total mass (kg): steel (rho x volume of the cells) plus deck.
    double mass() const;
    double rayleigh_alpha() const { return alpha_; }
    double rayleigh_beta() const { return beta_; }
    dealii::TimerOutput &timer() { return timer_; }

    /// The lowest n natural modes (ARPACK, shift-invert about 0 with the
    /// factorised stiffness); kept for the modal model and output.
    const NaturalModes &compute_modes(unsigned int n);
    const NaturalModes &modes() const { return modes_; }

    // ---- loads in -----------------------------------------------------
    /// The load vector f_{n+1} of the next step (N per dof); cleared by
    /// clear_load(), summed into by the functions below or directly.
    Vector &load() { return load_; }
    void    clear_load();
    /// A total force spread uniformly over a physical surface (traction
    /// F/A), added to the load. The surface's unit-traction vectors are
    /// assembled on first use, so later calls allocate nothing.
    void add_surface_load(const std::string &group, const dealii::Tensor<1, 3> &total_force);
    /// Area-weighted mean of one component of a field over a physical
    /// surface, (1/A) integral of field_c dA (e.g. the mean tip deflection).
    double surface_average(const std::string &group, const Vector &field, unsigned int component);
    /// Area of a physical surface (m^2).
    double surface_area(const std::string &group);
    /// Add every contact surface's nodal forces to the load.
    void apply_surface_forces();

    // ---- stepping -----------------------------------------------------
    /// Newmark step size; refactorises K_eff when it changes.
    void set_time_step(double dt);
    double time_step() const { return dt_; }
    /// Start from displacement u and velocity v at time t; the acceleration
    /// follows from equilibrium with the current load, M a = f - C v - K u.
    void set_state(const Vector &u, const Vector &v, double t = 0.0);
    /// One step to t + dt with the current load as f_{n+1}: elastic solves
    /// K_eff u_{n+1} = rhs, modal advances the modal coordinates, rigid
    /// only advances the time. Updates the contact surfaces. No allocation.
    void advance();
    /// One step to t + dt with the current load taken as the *mean* load
    /// over the step, f_bar (the coupling's impulse / dt), in the implicit
    /// midpoint form of the same average-acceleration scheme:
    ///   M (v_{n+1} - v_n)/dt + C v_bar + K u_bar = f_bar,
    ///   (u_{n+1} - u_n)/dt = v_bar,   u_bar, v_bar the step's means.
    /// Its energy identity is exact, E_{n+1} - E_n = f_bar.(u_{n+1} - u_n)
    /// - dt v_bar^T C v_bar, so the structure takes exactly the work of the
    /// load it was handed; advance() instead averages the endpoint loads
    /// f_n and f_{n+1}, half a step behind a load that is a step mean. The
    /// acceleration kept is the step's mean, (v_{n+1} - v_n)/dt. Same
    /// K_eff, no allocation. The Rayleigh damping's take is summed into
    /// damping_dissipated().
    void advance_with_mean_load();
    /// Energy the Rayleigh damping took in advance_with_mean_load steps (J).
    double damping_dissipated() const { return damping_dissipated_; }
    double time() const { return time_; }
    /// Static solution K u = f of the current load (for tests and initial
    /// states).
    void solve_static(Vector &u);

    /// Checkpoint: u, v, a (and for the modal model its coordinates), the
    /// load of the last step and the time; restore brings the contact
    /// surfaces to the restored state. The matrices and their factorisation
    /// come from setup() and set_time_step(), as in the first run.
    void save(particles::StateWriter &w, const std::string &prefix) const;
    void restore(const particles::StateReader &r, const std::string &prefix);

    // ---- state out ----------------------------------------------------
    const Vector &displacement() const { return u_; }
    const Vector &velocity() const { return v_; }
    const Vector &acceleration() const { return a_; }
    /// Elastic: two sparse products; modal: from the modal coordinates.
    Energies      energies() const;
    /// A zero vector of the structure's layout (for initial states).
    Vector make_vector() const;

    const std::vector<MonitorNode> &monitors() const { return monitors_; }
    dealii::Tensor<1, 3> monitor_value(const Vector &field, unsigned int monitor) const;

    /// Contact surfaces of Structure/Mesh/Contact groups, by group name.
    ContactSurface       &surface(const std::string &group);
    const std::map<std::string, ContactSurface> &surfaces() const { return surfaces_; }
    /// Extract the boundary faces of any physical surface (ContactSurface).
    ContactSurface extract_surface(const std::string &group, const std::string &entry) const;

  private:
    void make_grid();
    void setup_system();
    void assemble_matrices();
    void setup_damping();
    void factorise();
    void step(bool mean_load); ///< advance() / advance_with_mean_load()
    void advance_elastic();
    void advance_elastic_mean_load();
    void project_load_on_modes();
    void setup_modal();
    void rebuild_from_modes();
    void update_surfaces();
    dealii::TrilinosWrappers::SolverDirect &stiffness_solver();
    const std::array<Vector, 3> &unit_traction(const std::string &group);
    dealii::types::boundary_id   group_id(const std::string &group, const std::string &entry) const;

    StructureParameters               prm_;
    GmshMesh                          mesh_;
    dealii::Triangulation<3>          triangulation_;
    std::unique_ptr<dealii::FESystem<3>> fe_;
    dealii::DoFHandler<3>             dof_handler_;
    dealii::AffineConstraints<double> constraints_;

    Matrix stiffness_, mass_, effective_;
    dealii::SolverControl effective_control_{100, 0}, stiffness_control_{100, 0};
    std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> effective_solver_, stiffness_solver_;
    double alpha_ = 0.0, beta_ = 0.0;

    Vector u_, v_, a_, load_, rhs_, w1_, w2_, tmp_;
    double dt_ = 0.0, factorised_dt_ = -1.0, time_ = 0.0;
    double damping_dissipated_ = 0.0;

    NaturalModes modes_;
    ModalDynamics modal_;
    Eigen::VectorXd modal_force_;

    std::map<std::string, std::array<Vector, 3>> unit_tractions_;
    std::map<std::string, double>                areas_;
    std::map<std::string, ContactSurface>        surfaces_;
    std::vector<MonitorNode>                     monitors_;
    std::vector<dealii::Point<3>>                support_points_;
    std::array<std::vector<dealii::types::global_dof_index>, 3> deck_dofs_;

    mutable dealii::TimerOutput timer_;
  };
} // namespace floe::structure
