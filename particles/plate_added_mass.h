// The inertia of the water under a floating ice sheet (Water/Plate added
// mass; docs/theory.md "The water's inertia under the sheet").
//
// Why: the hydrostatic model gives each sphere its buoyancy and drag, but no
// water moves, so a sheet deflects against the water's weight alone (the
// Winkler foundation rho_w g, characteristic length L_c = (D/(rho_w g))^1/4).
// Real level ice deflects against deep water that has to be set in motion:
// for a deflection of wavenumber k the water's added mass is rho_w/k per unit
// area (the flexural-gravity dispersion of a floating plate on deep water,
// omega^2 (rho_i h + rho_w/k) = D k^4 + rho_w g). For a sheet 0.32 m thick
// deflected over metres that is ten times the ice's own mass, and the cone
// loads the ice to failure in a few tenths of a second, faster than the
// sheet-and-water's heave period: the water's inertia, not its weight, then
// sets how far from the structure the moment peaks.
//
// Model: linear potential flow in deep water below the surface z = z_w, the
// sheet covering the surface as a rigid lid where it is not moving (no
// waves radiated: the surface condition of the ice-covered sea on the
// loading's time scale). A vertical acceleration a(x') of the surface gives
// the dynamic pressure under it
//   p(x) = -rho_w/(2 pi) int a(x') / |x - x'| dA'
// (the Neumann Green's function of the half-space; its Fourier transform is
// -rho_w a^/k, the added mass above). Discretised on a horizontal grid of
// square cells of side s: the sheet's particles touching the water are
// shared bilinearly by the four nearest cell centres (weights w_ic), so
// that a lattice whose rows do not fit a cell whole still covers it evenly:
// each column gets the shares of their mass m_c, vertical force F_c (with
// gravity) and footprint (covered area A_c = min(s^2, sum w_ic a), a the
// sheet's plan area per particle: stacked rubble does not cover a cell
// twice); the columns' mean accelerations solve
//   (diag(m_c) + M_a) a_c = F_c,
//   M_a,cd = rho_w A_c A_d <1/R>_cd / (2 pi),
// <1/R>_cd the mean inverse distance between the two cells (exact to 0.1%
// by sub-cell quadrature for neighbours within 3 cells, the centres' 1/R
// beyond; an isolated patch of area A has the self term
// rho_w 2.9732 A^3/2 / (2 pi), the square piston's). Each node then gets
// sum_c w_ic m_i/m_c of the columns' water forces W_c = -(M_a a)_c: the
// cells' mean motion carries the added mass, the nodes' motion relative to
// it (wavelengths shorter than two cells, whose added mass is small) does
// not. The nodes' effective inverse mass stays symmetric and positive.
// The solve is implicit (the added mass is many times the ice's, and an
// explicit pressure would be unstable): conjugate gradients preconditioned
// by the inverse of the same matrix from an earlier step (from its Cholesky
// factor, kept explicit so that each iteration is two parallel products).
// Cells once covered stay in the system, so the factor is recomputed when a
// cell joins, when more than 8 iterations were needed, or when the system is
// rebuilt because a quarter of it is no longer covered.
//
// Or (Water/Added mass solver = fft) matrix-free: <1/R> depends only on two
// cells' offset, so the product with M_a over the whole grid is a discrete
// convolution, done by FFT on the grid zero-padded to twice its size
// (particles/even_kernel_convolution.h) in O(N log N) for the grid's N
// cells, where the dense product costs n^2 and each factor n^3 for the n
// cells in the system (and 8 n^2 bytes). The conjugate gradients are then
// preconditioned by the inverse of the uniform, fully covered sheet's
// operator on the padded grid (a circulant, inverted mode by mode by the
// same FFT), scaled by the cells' own diagonal: exact for a uniform sheet
// covering the whole grid, and Jacobi's for a cell far from others. Both
// solvers solve the same system to the same tolerance; the dense one is the
// default, since every earlier run (and its checkpoints) used it.
//
// The lid is the ice cover at the surface. Ice pushed below it (a broken
// piece under the sheet, rubble at a structure's toe) is a body of its own
// in the water under the lid, not part of it: tied to a column, it would
// move with the sheet above it and be held down against its buoyancy. So a
// node whose centre lies deeper than the lid's depth d below the level
// (`Water/Added mass depth`) takes a share that falls linearly from all at
// depth d to none at 2 d (continuous, so no jolt when a node crosses it);
// d = 0 takes every node that touches the water.
//
// Checks (tests/unit/plate_added_mass_test.cc): a uniformly accelerated
// disc gets the baffled piston's added mass 8/3 rho_w R^3 and a square
// 0.4732 rho_w L^3; a floating bonded block heaves at the period
// 2 pi sqrt((M + m_a)/k), k its hydrostatic stiffness.
//
// Energy: the water force does work on the ice; the energy it takes (the
// water's kinetic energy, plus what a change of the covered area leaves in
// the water) is booked at the step's mid velocity, -dt/2 sum_c W_c (v_c,old +
// v_c,new), as `water_inertia_energy` in the ledger.
#pragma once

#include "particles/even_kernel_convolution.h"
#include "particles/particle_storage.h"
#include "particles/state_archive.h"

#include <Eigen/Dense>

#include <memory>
#include <vector>

namespace floe::particles
{
  /// How the implicit system is solved (see the file's header).
  enum class AddedMassSolver
  {
    dense, ///< the cells' dense matrix, CG preconditioned by an earlier factor
    fft    ///< matrix-free products by FFT, CG with a circulant preconditioner
  };

  struct PlateAddedMassParameters
  {
    double density   = 1025.0; ///< rho_w (kg/m^3)
    double level     = 0.0;    ///< still-water level z_w (m)
    double cell_size = 0.0;    ///< s (m)
    double footprint = 0.0;    ///< the sheet's plan area per particle a (m^2)
    /// The lid's depth d (m): a node whose centre is more than d below the
    /// level carries less of the added mass, none below 2 d (0: no limit).
    double lid_depth = 0.0;
    double x_lower = 0, y_lower = 0, x_upper = 0, y_upper = 0; ///< the grid (m)
    AddedMassSolver solver = AddedMassSolver::dense;
  };

  class PlateAddedMass
  {
  public:
    /// Refuses (std::invalid_argument) a cell size or footprint that is not
    /// positive, or a grid of more than 40,000 cells.
    explicit PlateAddedMass(const PlateAddedMassParameters &par);
    const PlateAddedMassParameters &parameters() const { return par_; }

    /// Add the water's vertical force to the particles of the columns, from
    /// the forces already on them (call after every other force, before the
    /// integrator) and gravity (along -z). Particles [0, n_ice) with a DEM
    /// sphere and free mass that touch the water take part.
    void compute(ParticleStorage &p, const Vec3 &gravity, std::size_t n_ice);
    /// After the integrator: book the new-velocity half of the step's work.
    void finish_step(const ParticleStorage &p, double dt);

    /// Energy the water has taken from the ice so far (J).
    double energy_taken() const { return energy_taken_; }
    /// Checkpoint: the cells in the system in their order, the matrix of the
    /// current factor and the last solution (the next solve's start), so
    /// that a restarted run repeats the uninterrupted one bit for bit.
    /// The grid the cells are numbered on is kept too: restore renumbers
    /// them onto this run's grid, which may be larger (a run carried on to
    /// a later End time spans a longer drift) but must be the same grid
    /// shifted by whole cells. A checkpoint without it (written before
    /// 2026-12-21) is taken to be on this run's grid.
    void save(StateWriter &w, const std::string &prefix) const;
    void restore(const StateReader &r, const std::string &prefix);
    /// Whether the checkpoint at prefix holds the grid (see save).
    static bool holds_grid(const StateReader &r, const std::string &prefix);
    /// Added-mass force of the last compute() on the ice (N, along +z).
    double total_force() const { return total_force_; }
    std::size_t n_cells() const { return nx_ * ny_; }
    /// Cells in the system: those covered since it was last rebuilt.
    std::size_t n_system_cells() const { return active_.size(); }
    /// Particles of the last compute() that touched the water outside the
    /// grid (they get no added mass).
    std::size_t n_outside() const { return n_outside_; }
    /// How often the preconditioner was refactored (for the performance
    /// note), and the conjugate-gradient iterations of the last solve.
    std::size_t n_factorizations() const { return n_factorizations_; }
    int         last_iterations() const { return last_iterations_; }
    /// Whether the last solve reached its tolerance (10^-10 of |F|) within
    /// its iterations, and its relative residual |F - S a|/|F|.
    bool        last_converged() const { return last_converged_; }
    double      last_relative_residual() const { return last_relative_residual_; }
    /// How often the system was rebuilt from the covered cells (a drifting
    /// sheet leaves cells behind).
    std::size_t n_rebuilds() const { return n_rebuilds_; }

    /// The added-mass matrix applied to a field of cell accelerations
    /// (cells listed in `cells`, each covering `area`): the water's force on
    /// each, -(M_a a)_c (N). For the tests.
    std::vector<double> water_force(const std::vector<std::size_t> &cells,
                                    const std::vector<double> &area,
                                    const std::vector<double> &acceleration) const;
    /// The cell containing (x, y), or n_cells() outside the grid.
    std::size_t cell_of(double x, double y) const;

  private:
    double mean_inverse_distance(std::size_t c, std::size_t d) const;
    void   extend_inverse_distances();
    void   apply_added_mass(const Eigen::VectorXd &x, Eigen::VectorXd &y);
    /// z = P r, the conjugate gradients' preconditioner of either solver.
    void   precondition(const Eigen::VectorXd &r, Eigen::VectorXd &z);
    /// The fft solver's preconditioner for this step's cells, and its
    /// start: the last solution, new cells at their Jacobi value.
    void   prepare_fft_solve();
    /// grid_y_ = the padded grid's circulant with `multiplier` per mode
    /// applied to v, a field on the cells in the system (zero elsewhere).
    void   grid_product(const Eigen::VectorXd &v, const std::vector<double> &multiplier);
    void   refactor();
    void   invert_factored_matrix();
    void   solve();
    /// y = S x for a symmetric S, in parallel, bit-identical for any
    /// thread count.
    static void symmetric_product(const Eigen::MatrixXd &S, const Eigen::VectorXd &x,
                                  Eigen::VectorXd &y);

    PlateAddedMassParameters par_;
    std::size_t nx_ = 0, ny_ = 0;
    /// <1/R> between two cells, indexed by |di| + nx |dj| (1/m).
    std::vector<double> inverse_distance_;
    // Per step: each node's shares of its four nearest cell centres, the
    // columns.
    struct Share
    {
      long   i0 = 0, j0 = 0;   ///< the lower-left of the four cells
      double tx = 0, ty = 0;   ///< bilinear coordinates in them
      double lid = 1;          ///< the node's part of the lid (its depth)
      bool   in_water = false;
    };
    template <typename Visit>
    void for_each_share(std::size_t i, Visit &&visit) const;
    std::vector<Share> share_;
    std::vector<double> column_mass_, column_force_, coverage_, column_momentum_;
    static constexpr std::size_t npos = std::size_t(-1);
    std::vector<std::size_t> slot_; ///< each cell's index among the active ones
    /// The cells in the system: every cell ever covered, in the order they
    /// joined (the factor is of this set).
    std::vector<std::size_t> active_, factored_active_;
    Eigen::MatrixXd inverse_distances_; ///< <1/R> between them, zero diagonal (1/m)
    /// A_c of the cells in the system and their self terms 2.9732 A_c^3/2.
    Eigen::VectorXd area_, self_;
    Eigen::VectorXd scratch_, mass_, rhs_, acceleration_, water_force_, r_, z_, q_, d_;
    Eigen::MatrixXd             factored_matrix_; ///< what factor_ factors
    Eigen::LLT<Eigen::MatrixXd> factor_;
    Eigen::MatrixXd             preconditioner_; ///< the inverse of factored_matrix_
    // The fft solver: the zero-diagonal <1/R> as a grid convolution, the
    // grid's fields of one product, the circulant preconditioner's
    // multiplier per mode and the cells' D^-1/2 (D the system's diagonal),
    // and a full cell's diagonal d0 (the preconditioner is d0 D^-1/2 C^-1
    // D^-1/2).
    std::unique_ptr<EvenKernelConvolution> convolution_;
    std::vector<double> grid_x_, grid_y_, multiplier_;
    Eigen::VectorXd     inverse_sqrt_diagonal_;
    double              full_cell_diagonal_ = 0.0;
    double energy_taken_ = 0.0, total_force_ = 0.0, old_power_ = 0.0;
    std::size_t n_outside_ = 0, n_factorizations_ = 0, n_rebuilds_ = 0;
    int last_iterations_ = 0;
    bool   last_converged_ = true;
    double last_relative_residual_ = 0.0;
  };
} // namespace floe::particles
