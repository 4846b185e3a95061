// The floe time loop (DESIGN.md "One coupling step", particle part): a
// scene of DS particles, bonds, contacts and walls built from a case file,
// stepped with the symplectic Euler of paper eqs 5-8, recorded to HDF5 and
// ParaView. Private member functions are the verbs of the algorithm.
#pragma once

#include "contact/surface_coupling.h"
#include "contact/walls.h"
#include "particles/bond_list.h"
#include "particles/critical_time_step.h"
#include "particles/des_contact_law.h"
#include "particles/hydrostatic_water.h"
#include "particles/plate_added_mass.h"
#include "particles/neighbor_list.h"
#include "particles/pair_contacts.h"
#include "particles/particle_storage.h"
#include "particles/velocity_band.h"
#include "particles/sph.h"
#include "particles/state_archive.h"
#include "simulation/parameters.h"
#include "simulation/rubble_clearing.h"
#include "simulation/virtual_lab.h"

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace floe::structure
{
  class Structure;
}

namespace floe::simulation
{
  /// Energies of the whole system (J); see docs/theory.md for the balance.
  struct EnergyBudget
  {
    double kinetic = 0, bond = 0, contact = 0, wall_contact = 0, gravity = 0;
    /// Kinetic + strain energy of the FE structure, plus the work the
    /// particles did on its surfaces in the coupling step under way.
    double structure = 0;
    double structure_damped = 0; ///< what its Rayleigh damping took
    double dissipated = 0, released_by_breaks = 0, wall_work = 0;
    /// Hydrostatic water: buoyancy potential, and the energy the drag took
    /// (particles/hydrostatic_water.h).
    double buoyancy = 0, water_drag = 0;
    /// Plate added mass: the energy the water's inertia has taken from the
    /// ice (its kinetic energy; particles/plate_added_mass.h).
    double water_inertia = 0;
    /// Rubble clearing: the kinetic energy and buoyancy potential of the
    /// pieces taken out of the run (simulation/rubble_clearing.h).
    double cleared = 0;
    /// SPH: the nodes' compression energy sum m e(rho) (particles/sph.h);
    /// the artificial viscosity's and stress's work is in `dissipated`.
    double sph_internal = 0;
    /// Mechanical energy held by the system now.
    double total() const
    {
      return kinetic + bond + contact + wall_contact + gravity + buoyancy + structure +
             sph_internal;
    }
    /// Energy balance error: held + lost - (initial + work put in). Zero for
    /// an exact integrator; the stability suite bounds it.
    double imbalance(double initial) const
    {
      return total() + dissipated + released_by_breaks + water_drag + water_inertia +
             structure_damped + cleared - initial - wall_work;
    }
  };

  /// Start-up report: what is on and what it will cost.
  struct StartupReport
  {
    std::vector<std::string> effects;
    std::size_t n_particles = 0, n_bonds = 0;
    particles::TimeStepEstimate critical;
    double time_step = 0.0;
    double end_time_bound = 0.0; ///< time at the maximum displacement (s)
    std::size_t steps_bound = 0;
    // SPH (effects "sph", "sph water")
    std::size_t n_sph_ds = 0, n_water = 0, n_boundary = 0;
    double sph_time_step = 0.0;  ///< CFL 0.25 h/(c + v_max) (s); 0: no SPH
    double smoothing_length = 0.0;
    std::string time_step_limited_by; ///< "DEM" or "SPH CFL"
  };

  class Simulation
  {
  public:
    /// info: where the start-up report, progress and timers go.
    Simulation(const CaseParameters &c, std::ostream &info);
    ~Simulation();

    /// Build particles, bonds, walls; choose and check the time step.
    /// Throws InputError if a user time step exceeds the critical one.
    void setup();
    const StartupReport &report() const { return report_; }
    void print_report(std::ostream &out) const;

    /// Continue from the case's last checkpoint (floe run CASE --restart):
    /// call after setup(), before run(). Throws InputError naming the case,
    /// Checkpoint/File and the checkpoint if there is none, HDF5 cannot read
    /// it (truncated, damaged), another case wrote it, or the output it
    /// continues is missing; the output folder is not touched until run().
    void restore_checkpoint();
    bool restarted() const { return restart_ != nullptr; }
    /// The step the run restarted at (0 without --restart).
    std::size_t step_at_restart() const;

    /// Run the lab test to its end, writing output; returns the analysis.
    /// After restore_checkpoint() it continues the run and its output files
    /// from the checkpoint.
    LabResult run();
    /// Time n steps without output (for cost estimates), in seconds per step.
    double time_steps(unsigned int n);

    const particles::ParticleStorage &particles() const { return particles_; }
    const particles::BondList &bonds() const { return bonds_; }
    const contact::Walls &walls() const { return walls_; }
    const particles::VelocityBand &band() const { return band_; }
    const particles::Sph &sph() const { return sph_; }
    /// Ice particles (the DS nodes) are [0, n_ice()); water and boundary
    /// particles follow.
    std::size_t n_ice() const { return n_ice_; }
    /// The water's inertia under the sheet (Water/Plate added mass), or
    /// null without it.
    const particles::PlateAddedMass *plate_added_mass() const { return plate_.get(); }
    double time() const { return time_; }
    /// The smallest particle step taken (below report().time_step only
    /// with Time/Adaptive SPH step).
    double smallest_time_step() const { return smallest_dt_; }
    std::size_t step_number() const { return step_; }
    EnergyBudget energy() const;

  private:
    void build_scene();
    void build_free_scene();
    void build_water();
    void build_plate_added_mass();
    void report_ice_outside_added_mass_grid();
    /// Once per run: a plate added mass solve stopped short of its tolerance.
    void report_unconverged_added_mass_solve();
    void build_structure();
    void add_driver(std::size_t first);
    particles::Vec3 driver_velocity() const; ///< Loading/Pusher velocity, ramped, at mid-step
    void float_ice();
    void couple_structure(contact::WallEnergy &e); ///< the particle substep against it
    void choose_time_step();
    void adapt_sph_time_step(); ///< Time/Adaptive SPH step, between structure steps
    void rebuild_neighbors();
    void step();
    /// Loading/Rubble clearing: when a search is due, take the rubble near
    /// the structure out of the run (simulation/rubble_clearing.h).
    void clear_rubble();
    /// The contact surfaces of the structure, for the clearing's distances.
    std::vector<const contact::TriangleSurface *> contact_surfaces() const;
    void record(bool force);
    void write_snapshot();
    /// /results/structure_front in series.h5: the contact surfaces' foremost
    /// point along the drift (m), where the sheet's failures are counted from.
    void write_structure_front();
    /// /results/<monitor>_compliance_horizontal and _vertical in series.h5
    /// (elastic and modal structures): each monitor's static displacement
    /// along the drift per newton of load along the drift and along z,
    /// spread over the contact surfaces by area. The field report takes
    /// the quasi-static displacement from them (analysis/dynamic_amplification.h).
    void write_structure_compliance();
    void write_curve_files(const LabResult &r) const;
    bool finished() const;
    void print_progress(bool final);
    // Checkpoint and restart (simulation/checkpoint.cc).
    void write_checkpoint();
    void save_state(particles::StateWriter &w) const;
    void restore_state(const particles::StateReader &r);
    void resume_output(const std::vector<std::string> &columns);

    CaseParameters              par_;
    std::ostream               &info_;
    bool reported_far_particles_ = false; ///< the far-fragment note is printed once
    /// Ice outside the plate added mass's grid is warned about once.
    bool reported_outside_added_mass_ = false;
    bool reported_unconverged_added_mass_ = false;
    particles::ParticleStorage  particles_;
    particles::BondList         bonds_;
    particles::NeighborList     neighbors_;
    particles::PairContacts     contacts_;
    particles::DesContactLaw    particle_law_, wall_law_;
    contact::Walls              walls_;
    LabGeometry                 lab_;
    StartupReport               report_;
    particles::Vec3             gravity_ = particles::Vec3::Zero();
    particles::Sph              sph_;
    std::unique_ptr<particles::HydrostaticWater> hydrostatic_;
    std::unique_ptr<particles::PlateAddedMass>   plate_; ///< Water/Plate added mass
    std::size_t plate_layers_ = 0; ///< the HCP layers the footprint shares
    // Structure (effect "structure") and one coupling per contact group.
    std::unique_ptr<structure::Structure>                 structure_;
    std::vector<std::unique_ptr<contact::SurfaceCoupling>> couplings_;
    unsigned int substep_ = 0;
    static constexpr std::size_t npos_wall = std::size_t(-1);
    std::size_t pusher_ = npos_wall; ///< index of the sheet's pusher wall
    particles::VelocityBand band_;   ///< Loading/Driver = band (empty otherwise)
    bool                        sph_on_ = false;
    bool                        dem_pairs_ = true; ///< a DEM neighbour list exists
    std::size_t                 n_ice_  = 0;
    double                      water_depth_ = 0.0; ///< SPH water: initial depth (m)

    double      dt_ = 0.0, time_ = 0.0, last_step_max_ = 0.0;
    double      smallest_dt_ = 0.0; ///< the smallest step taken (the adaptive SPH step)
    std::size_t step_ = 0;
    double      dissipated_ = 0.0, contact_energy_ = 0.0, wall_energy_ = 0.0;
    double      water_drag_ = 0.0; ///< energy taken by the hydrostatic drag (J)
    std::unique_ptr<RubbleClearing> clearing_; ///< Loading/Rubble clearing, or null
    double      cleared_energy_ = 0.0; ///< what the clearing took out (J)
    double      initial_energy_ = 0.0;
    // Velocities before the last kick, kept on recorded steps only.
    std::vector<particles::Vec3> velocity_before_, spin_before_;
    bool energy_velocities_valid_ = false;

    // Recording.
    struct Output;
    std::unique_ptr<Output> out_;
    double next_series_ = 0.0, next_snapshot_ = 0.0, next_checkpoint_ = 0.0;
    struct Restart;
    std::unique_ptr<Restart> restart_; ///< set by restore_checkpoint()
    std::vector<double> disp_, load_, lateral_;
    double peak_load_ = 0.0;
    // Each contact group's ice impulse (N s) over load_impulse_time_ (s),
    // the time since the last series sample: its interval-mean load.
    std::vector<particles::Vec3> load_impulse_;
    double load_impulse_time_ = 0.0;
    std::size_t events_written_ = 0;
  };
} // namespace floe::simulation
