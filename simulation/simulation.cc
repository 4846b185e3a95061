#include "simulation/simulation.h"
#include "simulation/simulation_output.h"

#include "simulation/surface_output.h"
#include "structure/structure.h"
#include "structure/structure_output.h"

#include "particles/hcp_lattice.h"
#include "particles/integrator.h"
#include "particles/water_tank.h"
#include "simulation/ice_packing.h"
#include "simulation/input_error.h"
#include "simulation/particle_output.h"
#include "simulation/time_series.h"

#include <deal.II/base/timer.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace floe::simulation
{
  using particles::Vec3;

  Simulation::Simulation(const CaseParameters &c, std::ostream &info)
    : par_(c), info_(info)
  {}

  Simulation::~Simulation() = default;

  void Simulation::setup()
  {
    const int threads = par_.threads > 0 ? int(par_.threads) : omp_get_max_threads();
    omp_set_num_threads(threads);
    build_scene();
    // The structure's setup (its direct solver) may lower the OpenMP thread
    // count; the particles keep the one asked for.
    omp_set_num_threads(threads);
    choose_time_step();
    if (par_.clearing.on)
      {
        // The lot lies downstream along the drift (+x for a sheet not driven).
        Vec3 drift(par_.pusher_velocity[0], par_.pusher_velocity[1], 0.0);
        if (drift.norm() == 0.0)
          drift = Vec3::UnitX();
        clearing_ = std::make_unique<RubbleClearing>(par_.clearing, drift, particles_, n_ice_,
                                                     contact_surfaces());
      }
  }

  std::vector<const contact::TriangleSurface *> Simulation::contact_surfaces() const
  {
    std::vector<const contact::TriangleSurface *> s;
    for (const auto &c : couplings_)
      s.push_back(&c->triangles());
    return s;
  }

  void Simulation::clear_rubble()
  {
    if (!clearing_ || !clearing_->due(time_))
      return;
    dealii::TimerOutput::Scope s(out_->timers, "clearing");
    const std::vector<std::size_t> &rubble =
      clearing_->find_rubble(particles_, bonds_, n_ice_, contact_surfaces(), time_);
    if (rubble.empty())
      return;
    // What leaves the ledger with the pieces: their kinetic energy; in
    // hydrostatic water their buoyancy potential (energy() books it for
    // free nodes only); the springs of their contacts with the rest of the
    // ice, with each other and with the structure, which the move breaks
    // (to within the step's own change of them). Their gravity and bond
    // energies, and the contacts within a piece, stay: a piece moves
    // horizontally and rigidly.
    if (par_.has("contact") && dem_pairs_)
      cleared_energy_ +=
        contacts_.elastic_energy_between(particles_, particle_law_, clearing_->piece_labels());
    for (const std::size_t i : rubble)
      {
        const Vec3 &v = particles_.velocity[i], &w = particles_.angular_velocity[i];
        cleared_energy_ += 0.5 * particles_.mass(i) * v.squaredNorm() +
                           0.5 * particles_.inertia(i) * w.squaredNorm();
        if (hydrostatic_ && particles_.radius[i] > 0.0 && particles_.inv_mass[i] > 0.0)
          cleared_energy_ += hydrostatic_->potential(particles_.radius[i],
                                                     particles_.position[i].z(), gravity_.norm());
        for (const auto &c : couplings_)
          cleared_energy_ += c->contact().elastic_energy_of(i, particles_.radius[i], wall_law_);
      }
    clearing_->park_rubble(particles_, time_);
    // The parked pieces jumped: the contact lists start again from here.
    if (dem_pairs_)
      rebuild_neighbors();
    clearing_->write_csv(par_.output_directory + "/rubble_cleared.csv");
  }

  void Simulation::build_scene()
  {
    particle_law_ = par_.particle_law();
    wall_law_     = par_.wall_law();
    if (par_.has("gravity"))
      gravity_ = Vec3(0, 0, -9.81);
    if (par_.is_lab())
      lab_ = build_lab(par_, particles_, bonds_, walls_);
    else
      build_free_scene();
    n_ice_ = particles_.n_particles();
    build_water();
    if (par_.float_ice)
      float_ice();
    build_structure();
    bonds_.finalize(particles_.n_particles()); // per-node arrays cover the water too
    neighbors_.set_skin(par_.skin_fraction * par_.diameter);
    // A water-only scene has no DEM spheres: no DEM neighbour list.
    dem_pairs_ = n_ice_ > 0;
    if (dem_pairs_)
      rebuild_neighbors();

    report_.effects.assign(par_.effects.begin(), par_.effects.end());
    report_.n_particles = particles_.n_particles();
    report_.n_bonds     = bonds_.n_bonds();
  }

  void Simulation::build_free_scene()
  {
    // Test = none: the ice block (bonded DS particles) at Specimen/Position.
    if (!par_.ice)
      {
        bonds_.finalize(0);
        return;
      }
    particles::HcpBox box;
    box.lower         = Vec3(par_.position[0], par_.position[1], par_.position[2]);
    box.upper         = box.lower + Vec3(par_.size[0], par_.size[1], par_.size[2]);
    box.diameter      = par_.diameter;
    box.stacking_axis = 2;
    box.row_axis      = par_.row_direction == "y" ? 1 : 0;
    std::vector<Vec3> centres = ice_centres(par_, box);
    const auto leave_out = [&centres](const auto &outside) {
      centres.erase(std::remove_if(centres.begin(), centres.end(), outside), centres.end());
    };
    if (par_.cut_out[2] > 0.0)
      {
        // Specimen/Cut-out: no sphere reaches into the cylinder.
        const double reach = par_.cut_out[2] + 0.5 * par_.diameter;
        leave_out([&](const Vec3 &x) {
          return std::hypot(x.x() - par_.cut_out[0], x.y() - par_.cut_out[1]) < reach;
        });
      }
    if (par_.cusp[2] > 0.0)
      {
        // Specimen/Cusp: every sphere lies wholly behind both faces of the
        // cusp (with Cusp spacing, of the cusp whose apex is nearest across
        // the drift). A face's outward normal is (sin(a/2), +-cos(a/2)) for
        // the interior angle a, so a sphere is kept when its centre lies at
        // least D/2 behind each face.
        const double half = 0.5 * par_.cusp[2] * M_PI / 180.0;
        const double s = std::sin(half), c = std::cos(half), r = 0.5 * par_.diameter;
        const double spacing = par_.cusp_spacing;
        leave_out([&](const Vec3 &x) {
          double dy = x.y() - par_.cusp[1];
          if (spacing > 0.0)
            dy -= spacing * std::round(dy / spacing);
          const double dx = x.x() - par_.cusp[0];
          return std::max(s * dx + c * dy, s * dx - c * dy) > -r;
        });
      }
    if (centres.empty() && (par_.cut_out[2] > 0.0 || par_.cusp[2] > 0.0))
      throw InputError(par_.file, par_.cusp[2] > 0.0 ? "Specimen/Cusp" : "Specimen/Cut-out",
                       "it leaves no sphere of the ice block (Specimen/Size and Position): "
                       "put the apex or the axis at the block's front");
    const std::size_t first = particles::add_spheres(particles_, centres, par_.diameter,
                                                     par_.dem_density, par_.sph_mass());
    if (par_.has("bonds"))
      particles::bond_touching_pairs(particles_, bonds_, par_.bond, first, ice_bond_tolerance(par_));
    bonds_.finalize(particles_.n_particles());
    add_driver(first);
  }

  void Simulation::float_ice()
  {
    // Shift the ice vertically until the submerged cap volumes carry its
    // weight, rho_w g sum V_sub = g sum m (bisection: the buoyancy grows
    // monotonically as the ice sinks). The pusher, if any, moves with it.
    const double rho_w = par_.water.density, level = par_.water.level;
    double mass = 0.0;
    for (std::size_t i = 0; i < n_ice_; ++i)
      mass += particles_.mass(i);
    const auto excess = [&](double dz) {
      double v = 0.0;
      for (std::size_t i = 0; i < n_ice_; ++i)
        v += particles::submerged_cap_volume(particles_.radius[i], particles_.position[i].z() + dz, level);
      return rho_w * v - mass;
    };
    double lo = -10.0 * par_.diameter - par_.size[2], hi = 10.0 * par_.diameter + par_.size[2];
    for (int k = 0; k < 80; ++k)
      {
        const double mid = 0.5 * (lo + hi);
        (excess(mid) > 0.0 ? lo : hi) = mid; // too much buoyancy: lift (dz larger)
      }
    const double dz = 0.5 * (lo + hi);
    for (std::size_t i = 0; i < n_ice_; ++i)
      particles_.position[i].z() += dz;
  }

  void Simulation::add_driver(std::size_t first)
  {
    // The sheet is driven by its far edge (issue "Field cases"), by one of
    // two drivers (Loading/Driver). A pusher: a plane that touches the last
    // spheres and moves at the ice velocity; the edge keeps its own dynamics
    // (it can lift, rotate, open and break) and the load it needs is the
    // wall's reaction. A band: the far edge's horizontal velocity is the
    // drift, as in level ice whose far field the structure cannot slow or
    // open (particles/velocity_band.h).
    const Vec3 v(par_.pusher_velocity[0], par_.pusher_velocity[1], par_.pusher_velocity[2]);
    if (v.norm() == 0.0 || first == particles_.n_particles())
      return;
    const Vec3 n = v.normalized();
    if (par_.driver == "band")
      {
        band_.select(particles_, first, particles_.n_particles(), n, gravity_, par_.band_depth,
                     2.0 * par_.diameter, par_.band_edges == "far and sides");
        return;
      }
    // A pusher is a wall: read_case refuses it without the walls effect.
    double lowest = std::numeric_limits<double>::max();
    for (std::size_t i = first; i < particles_.n_particles(); ++i)
      lowest = std::min(lowest, particles_.position[i].dot(n) - particles_.radius[i]);
    contact::Wall w;
    w.name     = "pusher";
    w.shape    = contact::WallShape::plane;
    w.normal   = n;
    w.point    = lowest * n;
    w.velocity = par_.pusher_ramp_time > 0.0 ? Vec3(Vec3::Zero()) : v;
    pusher_    = walls_.add(w);
  }

  Vec3 Simulation::driver_velocity() const
  {
    const Vec3 v(par_.pusher_velocity[0], par_.pusher_velocity[1], par_.pusher_velocity[2]);
    if (par_.pusher_ramp_time <= 0.0)
      return v;
    return std::min(1.0, (time_ + 0.5 * dt_) / par_.pusher_ramp_time) * v;
  }

  void Simulation::build_water()
  {
    if (par_.has("hydrostatic water"))
      hydrostatic_ = std::make_unique<particles::HydrostaticWater>(par_.water);
    if (par_.plate_added_mass && n_ice_ > 0)
      build_plate_added_mass();
    sph_on_ = par_.has_sph();
    if (!sph_on_)
      return;
    // One smoothing length for the scene: factor x the coarser spacing.
    const double dx = par_.water_spacing > 0 ? par_.water_spacing : par_.diameter;
    double spacing  = par_.has("sph water") ? dx : 0.0;
    if (par_.has("sph") && n_ice_ > 0)
      spacing = std::max(spacing, par_.diameter);
    particles::SphParameters sp = par_.sph;
    sp.smoothing_length = par_.sph_smoothing_factor * spacing;
    sp.particle_spacing = par_.has("sph water") ? dx : spacing; // the water's, for the artificial stress
    sp.skin             = par_.skin_fraction * spacing;
    sp.gravity          = gravity_; // the hydrostatic part of the density diffusion
    sph_.set_parameters(sp);
    sph_.resize(particles_.n_particles());
    if (par_.has("sph"))
      for (std::size_t i = 0; i < n_ice_; ++i)
        sph_.add(i, particles::SphKind::ds, par_.sph_density, par_.sph_density);
    if (par_.has("sph water"))
      {
        const double g = gravity_.norm();
        particles::WaterBlock w;
        w.lower   = Vec3(par_.water_lower[0], par_.water_lower[1], par_.water_lower[2]);
        w.upper   = Vec3(par_.water_upper[0], par_.water_upper[1], par_.water_upper[2]);
        w.spacing = dx;
        w.density = par_.water.density;
        w.surface = par_.water.level;
        w.gravity = g;
        particles::add_water_block(particles_, sph_, w);
        particles::TankBoundary t;
        t.lower   = Vec3(par_.tank_lower[0], par_.tank_lower[1], par_.tank_lower[2]);
        t.upper   = Vec3(par_.tank_upper[0], par_.tank_upper[1], par_.tank_upper[2]);
        t.spacing = dx;
        t.layers  = par_.tank_layers;
        t.density = par_.water.density;
        t.surface = par_.water.level;
        t.gravity = g;
        particles::add_tank_boundary(particles_, sph_, t);
        water_depth_ = par_.water.level - w.lower.z();
      }
    sph_.resize(particles_.n_particles());
    report_.n_sph_ds   = sph_.n_of(particles::SphKind::ds);
    report_.n_water    = sph_.n_of(particles::SphKind::water);
    report_.n_boundary = sph_.n_of(particles::SphKind::boundary);
    report_.smoothing_length = sp.smoothing_length;
  }

  void Simulation::build_plate_added_mass()
  {
    // The grid covers the ice's plan.
    particles::PlateAddedMassParameters a;
    a.density   = par_.water.density;
    a.level     = par_.water.level;
    a.cell_size = par_.added_mass_cell > 0 ? par_.added_mass_cell : 4.0 * par_.diameter;
    a.lid_depth = par_.added_mass_depth;
    a.solver    = par_.added_mass_solver == "fft" ? particles::AddedMassSolver::fft
                                                  : particles::AddedMassSolver::dense;
    // The plan area per particle of an HCP stack: (sqrt 3/2) D^2 per sphere
    // of a layer, shared by the layers (counted as the distinct heights).
    std::vector<double> heights;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (std::size_t i = 0; i < n_ice_; ++i)
      {
        const Vec3 &x = particles_.position[i];
        x0 = std::min(x0, x.x()), x1 = std::max(x1, x.x());
        y0 = std::min(y0, x.y()), y1 = std::max(y1, x.y());
        heights.push_back(x.z());
      }
    std::sort(heights.begin(), heights.end());
    std::size_t layers = 1;
    for (std::size_t k = 1; k < heights.size(); ++k)
      layers += heights[k] - heights[k - 1] > 0.25 * par_.diameter;
    a.footprint = 0.5 * std::sqrt(3.0) * par_.diameter * par_.diameter / double(layers);
    // A random packing has no layers to count: its plan area per particle
    // is the sheet's plan over its particle count.
    if (par_.lattice == "random" && n_ice_ > 0)
      {
        a.footprint = (x1 - x0 + par_.diameter) * (y1 - y0 + par_.diameter) / double(n_ice_);
        layers      = 0;
      }
    // Room for the drift over the run (driver velocity x End time, on the
    // side it drifts to) and the margin plus a cell for the lateral spread.
    const Vec3   drift = par_.end_time * Vec3(par_.pusher_velocity[0], par_.pusher_velocity[1], 0.0);
    const double pad   = par_.added_mass_margin + a.cell_size;
    a.x_lower = x0 - pad + std::min(0.0, drift.x()), a.x_upper = x1 + pad + std::max(0.0, drift.x());
    a.y_lower = y0 - pad + std::min(0.0, drift.y()), a.y_upper = y1 + pad + std::max(0.0, drift.y());
    try
      {
        plate_ = std::make_unique<particles::PlateAddedMass>(a);
      }
    catch (const std::invalid_argument &e)
      {
        throw InputError(par_.file, "Water/Added mass cell size", e.what());
      }
    plate_layers_ = layers;
  }

  void Simulation::build_structure()
  {
    if (!par_.has("structure"))
      return;
    structure_ = std::make_unique<structure::Structure>(par_.structure);
    structure_->setup();
    // A deforming structure reports its lowest natural frequencies at the
    // start (issue "Field cases": the response is read against them).
    if (structure_->model() != structure::Model::rigid && structure_->modes().frequencies.size() < 2)
      structure_->compute_modes(2);
    // The surfaces' broad phase shares the particles' skin.
    for (const std::string &g : par_.structure.contact_groups)
      couplings_.push_back(std::make_unique<contact::SurfaceCoupling>(
        structure_->surface(g), par_.skin_fraction * par_.diameter));
    load_impulse_.assign(couplings_.size(), particles::Vec3::Zero());
    // Ice that starts inside the structure would be shot out by the stiff
    // penalty (f_s = 152): refuse overlaps beyond 1% of D before the run.
    particles::ParticleStorage probe = particles_;
    for (auto &c : couplings_)
      {
        probe.clear_forces();
        c->particle_substep(probe, wall_law_, 0.0, 0.0, nullptr);
        const double depth = c->contact().max_overlap();
        if (depth > 0.01 * par_.diameter)
          {
            const Vec3 &x = probe.position[c->contact().deepest_particle()];
            std::ostringstream m;
            m << c->contact().n_contacts() << " particle contacts start overlapping the structure's '"
              << c->name() << "' surface, the deepest by " << depth << " m (" << depth / par_.diameter
              << " D) at (" << x.x() << ", " << x.y() << ", " << x.z()
              << "); move the ice away from the structure (at most 1% of D overlap)";
            throw InputError(par_.file, "Specimen/Position", m.str());
          }
        c->begin_step(0.0); // forget the probe's impulse
      }
  }

  void Simulation::couple_structure(contact::WallEnergy &e)
  {
    for (auto &c : couplings_)
      {
        if (substep_ == 0)
          c->begin_step(time_);
        c->particle_substep(particles_, wall_law_, time_, dt_, &e);
      }
    // The impulse since the last series sample, for the load's interval
    // mean (record): the sampled force is one step's out of every
    // Series interval / dt, which aliases impacts shorter than the interval.
    for (std::size_t k = 0; k < couplings_.size(); ++k)
      load_impulse_[k] += dt_ * couplings_[k]->force();
    load_impulse_time_ += dt_;
  }

  void Simulation::choose_time_step()
  {
    particles::TimeStepInputs in;
    in.particle_law = par_.has("contact") ? &particle_law_ : nullptr;
    // The structure's surfaces carry the wall law (eq 9) as the walls do.
    in.wall_law     = par_.has("walls") || par_.has("structure") ? &wall_law_ : nullptr;
    report_.critical = particles::critical_time_step(particles_, bonds_, in);
    const double crit = report_.critical.critical;
    if (par_.time_step > 0.0)
      {
        if (par_.time_step > crit)
          {
            std::ostringstream m;
            m << "the time step " << par_.time_step << " s is above the critical step "
              << std::setprecision(4) << crit << " s of this scene (limited by "
              << report_.critical.limited_by << "); set it to at most " << crit
              << " s, or to 0 to use " << par_.safety_factor << " x critical";
            throw InputError(par_.file, "Time/Time step", m.str());
          }
        dt_ = par_.time_step;
      }
    else
      dt_ = par_.safety_factor * crit;
    report_.time_step_limited_by = "DEM";
    if (sph_on_)
      {
        // CFL 0.25 h/(c + v_max): v_max the free-fall speed from the water
        // depth, or the loading speed (DS parts in the lab).
        const double v_max = std::max({std::sqrt(2.0 * gravity_.norm() * water_depth_),
                                       par_.is_lab() ? par_.loading_speed : 0.0});
        report_.sph_time_step = sph_.cfl_time_step(v_max);
        if (report_.sph_time_step < dt_)
          {
            if (par_.time_step > 0.0)
              {
                std::ostringstream m;
                m << "the time step " << par_.time_step << " s is above the SPH CFL step "
                  << std::setprecision(4) << report_.sph_time_step
                  << " s (0.25 h/(c + v_max)); set it to at most that, or to 0";
                throw InputError(par_.file, "Time/Time step", m.str());
              }
            dt_ = report_.sph_time_step;
            report_.time_step_limited_by = "SPH CFL";
          }
      }
    report_.time_step      = dt_;
    smallest_dt_ = dt_;
    if (structure_)
      structure_->set_time_step(par_.coupling_substeps * dt_); // factorises K_eff once
    report_.end_time_bound = par_.is_lab() ? par_.max_displacement / par_.loading_speed
                                           : par_.end_time;
    report_.steps_bound    = std::size_t(std::ceil(report_.end_time_bound / dt_));
  }

  // The start-up CFL step assumes a speed (free fall from the water depth,
  // the loading speed); a splash or a jet can outrun it. Powers of two keep
  // the structure's refactorisations (one per new step) few, and the 20%
  // margin on the way back up keeps the step from flapping.
  void Simulation::adapt_sph_time_step()
  {
    const double cfl = sph_.cfl_time_step(sph_.max_speed(particles_));
    const double start = report_.time_step; // the adaptive step is start / 2^m
    double dt = dt_;
    while (dt > cfl && dt > 1e-6 * start)
      dt *= 0.5;
    while (dt < start && 2.0 * dt <= 0.8 * cfl)
      dt *= 2.0;
    if (dt == dt_)
      return;
    dt_ = dt;
    smallest_dt_ = std::min(smallest_dt_, dt_);
    if (structure_)
      structure_->set_time_step(par_.coupling_substeps * dt_);
  }

  void Simulation::print_report(std::ostream &o) const
  {
    o << "floe scene: " << (par_.test == LabTest::uniaxial_compression ? "uniaxial compression"
                            : par_.test == LabTest::uniaxial_tension  ? "uniaxial tension"
                            : par_.test == LabTest::none              ? "free scene"
                                                                       : "three-point bending")
      << " (" << par_.file << ")\n  effects:";
    for (const auto &e : report_.effects)
      o << ' ' << e;
    o << "\n  particles: " << report_.n_particles << "  bonds: " << report_.n_bonds
      << "  walls: " << walls_.size() << "  threads: " << omp_get_max_threads()
      << "\n  critical time step: " << std::setprecision(4) << report_.critical.critical
      << " s (limited by " << report_.critical.limited_by
      << "; rigorous Gershgorin bound " << report_.critical.critical_bound
      << " s; single-spring sqrt(m/k) " << report_.critical.single_spring << " s)"
      << "\n  time step: " << report_.time_step << " s (limited by "
      << report_.time_step_limited_by << ")";
    if (clearing_)
      o << "\n  rubble clearing (a diagnostic, Loading/Rubble clearing): pieces of fewer than "
        << par_.clearing.piece_size << " spheres within " << par_.clearing.reach
        << " m of the structure leave the run every " << par_.clearing.interval
        << " s (rubble_cleared.csv)";
    if (sph_on_)
      o << "\n  SPH: " << report_.n_sph_ds << " DS parts, " << report_.n_water
        << " water, " << report_.n_boundary << " boundary particles; h = "
        << report_.smoothing_length << " m; CFL step " << report_.sph_time_step << " s"
        << (par_.adaptive_sph_step ? "; adaptive: the step halves while 0.25 h/(c + v_max) "
                                     "is below it" : "");
    if (sph_on_ && report_.n_water > 0 && par_.sph.density_diffusion > 0)
      o << "; density diffusion delta = " << par_.sph.density_diffusion;
    if (band_.n_particles() > 0)
      o << "\n  driver: velocity band of " << band_.n_particles() << " particles within "
        << par_.band_depth << " m of the far edge"
        << (par_.band_edges == "far and sides" ? " and of both lateral edges" : "") << ", "
        << band_.n_strips()
        << " strips (mean horizontal velocity of each prescribed)";
    else if (pusher_ != npos_wall)
      o << "\n  driver: pusher wall at the far edge";
    if (par_.test == LabTest::uniaxial_tension)
      o << "\n  grips: " << lab_.grips[0].n_particles() << " and " << lab_.grips[1].n_particles()
        << " particles within " << par_.grip_depth << " D of the ends along "
        << "xyz"[par_.tension_axis] << " (the mean velocity of each prescribed); gauge length "
        << lab_.length0 << " m, section " << lab_.area << " m^2";
    if (hydrostatic_)
      o << "\n  hydrostatic water: level " << par_.water.level << " m, rho_w "
        << par_.water.density << " kg/m^3";
    if (plate_)
      {
        const auto &a = plate_->parameters();
        o << "\n  plate added mass: " << plate_->n_cells() << " cells of " << a.cell_size
          << " m over x " << a.x_lower << " .. " << a.x_upper << ", y " << a.y_lower << " .. "
          << a.y_upper << " m; plan area per particle " << a.footprint << " m^2 ("
          << (plate_layers_ > 0 ? std::to_string(plate_layers_) + " layers" : std::string("random packing"))
          << "); " << par_.added_mass_solver << " solver";
      }
    if (structure_)
      {
        const auto model = structure_->model();
        o << "\n  structure: "
          << (model == structure::Model::rigid ? "rigid" : model == structure::Model::elastic ? "elastic" : "modal")
          << ", " << structure_->n_dofs() << " dofs, contact groups";
        for (const auto &c : couplings_)
          o << ' ' << c->name();
        const auto &f = structure_->modes().frequencies;
        if (!f.empty())
          {
            o << "; natural frequencies";
            for (std::size_t k = 0; k < std::min<std::size_t>(f.size(), 3); ++k)
              o << ' ' << f[k];
            o << " Hz";
          }
      }
    o
      << "\n  at most " << report_.steps_bound << " steps to "
      << report_.end_time_bound << " s\n";
  }

  void Simulation::rebuild_neighbors()
  {
    neighbors_.build(particles_);
    contacts_.rebuild(neighbors_, bonds_, particles_.n_particles());
    // Say once that fragments have drifted far from the ice (the run goes
    // on: the search clamps them into a grid around the bulk).
    if (neighbors_.n_clamped() > 0 && !reported_far_particles_)
      {
        info_ << "  note: at t = " << time_ << " s, " << neighbors_.n_clamped()
              << " particle(s) lie far from the rest of the ice (fragments thrown clear); "
                 "the neighbour search keeps them in its grid's boundary cells\n";
        reported_far_particles_ = true;
      }
  }

  void Simulation::report_unconverged_added_mass_solve()
  {
    // The solve goes on from where it stopped (the next step starts from
    // this solution); a residual well below 1e-3 is harmless, one near 1 is
    // not, so the warning gives it.
    info_ << "floe: warning: at t = " << time_ << " s, the plate added mass's solve stopped "
          << "after " << plate_->last_iterations() << " iterations with a relative residual of "
          << plate_->last_relative_residual() << ", short of its 1e-10 (Water/Added mass solver = "
          << par_.added_mass_solver << "; this is reported once a run)" << std::endl;
    reported_unconverged_added_mass_ = true;
  }

  void Simulation::report_ice_outside_added_mass_grid()
  {
    const auto &a = plate_->parameters();
    info_ << "floe: warning: at t = " << time_ << " s, " << plate_->n_outside()
          << " particle(s) touching the water have left the plate added mass's grid (x "
          << a.x_lower << " .. " << a.x_upper << ", y " << a.y_lower << " .. " << a.y_upper
          << " m) and carry no added mass; widen Water/Added mass margin (now "
          << par_.added_mass_margin << " m) to keep them in it" << std::endl;
    reported_outside_added_mass_ = true;
  }

  void Simulation::step()
  {
    // Timer section names stay within std::string's small-buffer size (15
    // characters) so that entering a section allocates nothing.
    auto &timers = out_->timers;
    if (par_.adaptive_sph_step && sph_on_ && substep_ == 0)
      adapt_sph_time_step();
    if (dem_pairs_ && neighbors_.needs_rebuild(particles_, last_step_max_))
      {
        dealii::TimerOutput::Scope s(timers, "neighbours");
        rebuild_neighbors();
      }
    particles_.clear_forces();
    if (par_.has("bonds"))
      {
        dealii::TimerOutput::Scope s(timers, "bonds");
        double damped = 0.0; // the bond dashpots' old-velocity half
        bonds_.compute(particles_, dt_, time_, nullptr, &damped);
        dissipated_ += damped;
      }
    if (par_.has("contact") && dem_pairs_)
      {
        dealii::TimerOutput::Scope s(timers, "contacts");
        particles::ContactEnergy e;
        contacts_.compute(particles_, bonds_, particle_law_, dt_, &e);
        dissipated_ += e.dissipated;
        contact_energy_ = e.elastic;
      }
    {
      contact::WallEnergy e;
      {
        dealii::TimerOutput::Scope s(timers, "walls");
        walls_.compute(particles_, wall_law_, dt_, &e);
      }
      if (structure_)
        {
          dealii::TimerOutput::Scope s(timers, "surfaces");
          couple_structure(e);
        }
      dissipated_ += e.dissipated;
      wall_energy_ = e.elastic;
    }
    if (sph_on_)
      {
        dealii::TimerOutput::Scope s(timers, "sph");
        if (walls_.size() > 0 && par_.has("sph water"))
          {
            // The analytic walls hold the water too (contact/walls.h).
            contact::WallEnergy e;
            contact::compute_sph_with_walls(sph_, walls_, particles_, par_.water_wall_law(), dt_,
                                            last_step_max_, &e);
            wall_energy_ += e.elastic;
            dissipated_ += e.dissipated;
          }
        else
          sph_.compute(particles_, dt_, last_step_max_);
        // Artificial viscosity and stress, density diffusion.
        dissipated_ += sph_.artificial_work_old_half() + sph_.diffusion_work();
      }
    if (hydrostatic_)
      {
        dealii::TimerOutput::Scope s(timers, "water");
        hydrostatic_->compute(particles_, gravity_);
        water_drag_ -= hydrostatic_->drag_power() * dt_;
      }
    if (plate_)
      {
        // After every vertical force: the columns' accelerations are solved
        // with the water's inertia from the whole force on them.
        dealii::TimerOutput::Scope s(timers, "added mass");
        plate_->compute(particles_, gravity_, n_ice_);
        if (plate_->n_outside() > 0 && !reported_outside_added_mass_)
          report_ice_outside_added_mass_grid();
        if (!plate_->last_converged() && !reported_unconverged_added_mass_)
          report_unconverged_added_mass_solve();
      }
    if (band_.n_particles() > 0)
      band_.constrain(particles_, driver_velocity(), dt_); // after every force
    if (par_.test == LabTest::uniaxial_tension)
      constrain_grips(par_, lab_, particles_, dt_); // after every force, as the band
    {
      dealii::TimerOutput::Scope s(timers, "integration");
      // On steps that will be recorded keep v_{n-1/2} for the energy.
      energy_velocities_valid_ = time_ + 1.5 * dt_ >= next_series_;
      if (energy_velocities_valid_)
        {
          velocity_before_.assign(particles_.velocity.begin(), particles_.velocity.end());
          spin_before_.assign(particles_.angular_velocity.begin(), particles_.angular_velocity.end());
        }
      double viscous = 0.0; // the dashpots' new-velocity half (ContactResult)
      last_step_max_ = particles::advance_symplectic_euler(particles_, gravity_, dt_, &viscous);
      dissipated_ += viscous;
      if (plate_)
        plate_->finish_step(particles_, dt_);
      if (pusher_ != npos_wall && par_.pusher_ramp_time > 0.0)
        walls_[pusher_].velocity = driver_velocity();
      walls_.advance(dt_);
    }
    time_ += dt_;
    ++step_;
    if (structure_ && ++substep_ == par_.coupling_substeps)
      {
        // DESIGN.md "One coupling step": the structure advances with the
        // mean contact force of its k particle substeps, as the mean load
        // of its step (so that it takes the work of that load exactly).
        dealii::TimerOutput::Scope s(timers, "structure");
        for (auto &c : couplings_)
          c->end_step();
        structure_->clear_load();
        structure_->apply_surface_forces();
        structure_->advance_with_mean_load();
        substep_ = 0;
      }
  }

  EnergyBudget Simulation::energy() const
  {
    EnergyBudget e;
    const std::size_t n = particles_.n_particles();
    // Symplectic Euler is leapfrog with v_{n+1/2} = the new velocity: the
    // energy it conserves pairs U(x_n) (the bond and contact energies of the
    // forces just computed) with 1/2 m v_{n-1/2}.v_{n+1/2} and the gravity
    // potential at x_n. The plain 1/2 m v^2 + U oscillates by O(omega dt).
    const bool leapfrog = energy_velocities_valid_ && velocity_before_.size() == n;
    for (std::size_t i = 0; i < n; ++i)
      {
        const Vec3 &v = particles_.velocity[i], &w = particles_.angular_velocity[i];
        const Vec3 &v0 = leapfrog ? velocity_before_[i] : v;
        const Vec3 &w0 = leapfrog ? spin_before_[i] : w;
        e.kinetic += 0.5 * particles_.mass(i) * v.dot(v0) + 0.5 * particles_.inertia(i) * w.dot(w0);
        const Vec3 x = leapfrog ? Vec3(particles_.position[i] - v * dt_) : particles_.position[i];
        e.gravity -= particles_.mass(i) * gravity_.dot(x);
        if (hydrostatic_ && particles_.radius[i] > 0.0 && particles_.inv_mass[i] > 0.0)
          e.buoyancy += hydrostatic_->potential(particles_.radius[i], x.z(), gravity_.norm());
      }
    e.water_drag = water_drag_;
    e.cleared    = cleared_energy_;
    if (plate_)
      e.water_inertia = plate_->energy_taken();
    if (sph_on_)
      e.sph_internal = sph_.internal_energy(particles_);
    e.bond    = bonds_.total_strain_energy();
    e.contact      = contact_energy_;
    e.wall_contact = wall_energy_;
    e.dissipated         = dissipated_;
    e.released_by_breaks = bonds_.released_energy();
    for (std::size_t k = 0; k < walls_.size(); ++k)
      e.wall_work += walls_[k].work;
    e.wall_work += band_.work(); // the driver band's work, booked like a wall's
    for (const auto &grip : lab_.grips)
      e.wall_work += grip.work(); // the tension test's grips, booked like walls
    if (structure_)
      {
        // With the particles' work of the coupling step under way, which
        // reaches the structure at the step's end (SurfaceCoupling::step_work).
        e.structure = structure_->energies().total();
        for (const auto &c : couplings_)
          e.structure += c->step_work();
        e.structure_damped = structure_->damping_dissipated();
      }
    return e;
  }

  void Simulation::record(bool force)
  {
    if (!force && time_ + 0.5 * dt_ < next_series_)
      return;
    next_series_ += par_.series_interval;
    dealii::TimerOutput::Scope s(out_->timers, "output");
    const bool   lab  = par_.is_lab();
    const double disp = lab ? lab_displacement(lab_, walls_) : 0.0;
    const double load = lab ? lab_load(lab_, walls_) : 0.0;
    const double lat  = lab ? lab_lateral_strain(lab_, particles_) : 0.0;
    disp_.push_back(disp);
    load_.push_back(load);
    lateral_.push_back(lat);
    peak_load_ = std::max(peak_load_, load);
    const EnergyBudget e = energy();
    std::vector<double> row = {time_, double(step_), dt_, disp, load, lat,
                               e.kinetic, e.bond, e.contact, e.wall_contact, e.gravity,
                               e.dissipated, e.released_by_breaks, e.wall_work,
                               double(bonds_.n_broken(particles::BreakMode::tension)),
                               double(bonds_.n_broken(particles::BreakMode::shear)),
                               double(contacts_.n_touching()),
                               e.imbalance(initial_energy_)};
    for (std::size_t k = 0; k < walls_.size(); ++k)
      {
        row.push_back(walls_[k].reaction.x());
        row.push_back(walls_[k].reaction.y());
        row.push_back(walls_[k].reaction.z());
        row.push_back(walls_[k].displacement.z());
      }
    if (band_.n_particles() > 0)
      {
        const Vec3 &f = band_.reaction();
        row.insert(row.end(), {f.x(), f.y(), f.z(), band_.displacement().norm()});
      }
    if (sph_on_ || hydrostatic_)
      {
        // Ice mean height (floating block: freeboard) and the largest ice
        // and water speeds (water at rest, splash).
        double zm = 0.0, v_ice = 0.0, v_water = 0.0;
        for (std::size_t i = 0; i < particles_.n_particles(); ++i)
          {
            const double v = particles_.velocity[i].norm();
            if (i < n_ice_)
              {
                zm += particles_.position[i].z();
                v_ice = std::max(v_ice, v);
              }
            else if (particles_.material_id[i] == particles::water_material)
              v_water = std::max(v_water, v);
          }
        row.push_back(n_ice_ ? zm / n_ice_ : 0.0);
        row.push_back(v_ice);
        row.push_back(v_water);
        if (hydrostatic_)
          row.insert(row.end(), {e.buoyancy, e.water_drag});
        if (plate_)
          row.insert(row.end(), {e.water_inertia, plate_->total_force()});
        if (sph_on_)
          row.push_back(e.sph_internal);
      }
    if (structure_)
      {
        // Ice load per contact group (force of the ice on the structure in
        // the last particle step, and its moment about Coupling/Moment
        // point), the structure's energy and its monitor displacements.
        const Vec3 o(par_.moment_point[0], par_.moment_point[1], par_.moment_point[2]);
        if (out_->ice_load_csv.is_open())
          out_->ice_load_csv << std::setprecision(10) << time_;
        // Then its mean over the interval since the last sample (impulse /
        // time; the step's force on the first sample, before any step).
        for (std::size_t k = 0; k < couplings_.size(); ++k)
          {
            const auto &c = couplings_[k];
            const Vec3 f = c->force(), m = c->moment_about(o);
            const Vec3 mean = load_impulse_time_ > 0 ? Vec3(load_impulse_[k] / load_impulse_time_) : f;
            row.insert(row.end(), {f.x(), f.y(), f.z(), m.x(), m.y(), m.z(),
                                   double(c->contact().n_contacts()), mean.x(), mean.y(), mean.z()});
            if (out_->ice_load_csv.is_open())
              out_->ice_load_csv << ',' << f.x() << ',' << f.y() << ',' << f.z() << ',' << m.x()
                                 << ',' << m.y() << ',' << m.z() << ',' << mean.x() << ','
                                 << mean.y() << ',' << mean.z();
            load_impulse_[k].setZero();
          }
        load_impulse_time_ = 0.0;
        if (out_->ice_load_csv.is_open())
          out_->ice_load_csv << '\n';
        row.insert(row.end(), {e.structure, e.structure_damped});
        for (unsigned k = 0; k < structure_->monitors().size(); ++k)
          {
            const auto u = structure_->monitor_value(structure_->displacement(), k);
            row.insert(row.end(), {u[0], u[1], u[2]});
          }
      }
    if (clearing_)
      row.insert(row.end(), {double(clearing_->n_cleared_spheres()), e.cleared});
    out_->series.append(row);
    out_->series.append_breaks(bonds_.events(), events_written_);
    events_written_ = bonds_.events().size();
  }

  void Simulation::write_snapshot()
  {
    dealii::TimerOutput::Scope s(out_->timers, "output");
    out_->snapshots.write(particles_, par_.has("bonds") ? &bonds_ : nullptr, time_,
                          sph_on_ ? &sph_ : nullptr);
    if (structure_)
      {
        out_->structure_snapshots.write(*structure_, time_);
        for (const auto &c : couplings_)
          out_->surfaces.write(*c, time_);
      }
  }

  bool Simulation::finished() const
  {
    if (!par_.is_lab())
      return time_ + 0.5 * dt_ >= par_.end_time;
    const double disp = disp_.empty() ? 0.0 : disp_.back();
    if (disp >= par_.max_displacement)
      return true;
    // The post-peak drop that ends a test is fracture: bonds must have broken
    // (an elastic unloading transient does not stop the run).
    const bool fractured = !par_.has("bonds") || bonds_.n_intact() < bonds_.n_bonds();
    if (par_.stop_fraction > 0.0 && fractured && peak_load_ > 0.0 && !load_.empty() &&
        load_.back() < par_.stop_fraction * peak_load_)
      {
        // Only after the peak: the load rose to the peak before falling.
        const std::size_t peak = std::size_t(std::max_element(load_.begin(), load_.end()) - load_.begin());
        return peak + 1 < load_.size() && disp_[peak] > 0.0;
      }
    return false;
  }

  void Simulation::print_progress(bool final)
  {
    using clock = std::chrono::steady_clock;
    const auto   now     = clock::now();
    const double elapsed = std::chrono::duration<double>(now - out_->start).count();
    if (!par_.progress)
      return;
    if (!final && (elapsed < 3.0 || std::chrono::duration<double>(now - out_->last_progress).count() < 2.0))
      return;
    if (final && !out_->printed_progress)
      return;
    out_->last_progress    = now;
    out_->printed_progress = true;
    const double rate  = (step_ - out_->step_at_start) / std::max(elapsed, 1e-9);
    const double disp  = disp_.empty() ? 0.0 : disp_.back();
    const double frac  = par_.is_lab() ? std::min(1.0, disp / par_.max_displacement)
                                       : std::min(1.0, time_ / par_.end_time);
    const double t_end = report_.end_time_bound;
    const double eta   = rate > 0 ? (t_end - time_) / dt_ / rate : 0.0;
    std::ostringstream s;
    s << std::fixed << std::setprecision(4) << "  t = " << time_ << " s, "
      << step_ << " steps, " << std::setprecision(0) << rate << " steps/s, ";
    if (structure_)
      {
        // A field run: the ice load on the structure now (all contact groups).
        Vec3 f = Vec3::Zero();
        for (const auto &c : couplings_)
          f += c->force();
        s << "ice load H " << std::setprecision(2) << std::hypot(f.x(), f.y()) / 1e3 << " kN, V "
          << f.z() / 1e3 << " kN";
      }
    else
      s << "load " << std::setprecision(2) << (load_.empty() ? 0.0 : load_.back()) / 1e3
        << " kN (peak " << peak_load_ / 1e3 << ")";
    s << ", broken bonds " << (bonds_.n_bonds() - bonds_.n_intact());
    if (clearing_)
      s << ", cleared spheres " << clearing_->n_cleared_spheres();
    s << (par_.is_lab() ? ", displacement " : ", time ") << std::setprecision(1) << 100 * frac
      << "% of max, ETA <= "
      << std::setprecision(0) << eta << " s";
    info_ << s.str() << std::endl;
  }

  double Simulation::time_steps(unsigned int n)
  {
    const bool had_output = bool(out_);
    if (!had_output)
      out_ = std::make_unique<Output>(par_.output_directory, info_);
    const auto t0 = std::chrono::steady_clock::now();
    for (unsigned int k = 0; k < n; ++k)
      step();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s / std::max(1u, n);
  }

  void Simulation::write_structure_front()
  {
    // The foremost point of the contact surfaces along the drift: the
    // analysis counts the sheet's failures ahead of it
    // (analysis/failure_events.h).
    const Vec3 v(par_.pusher_velocity[0], par_.pusher_velocity[1], par_.pusher_velocity[2]);
    if (!structure_ || v.norm() == 0)
      return;
    const Vec3 d = v / v.norm();
    double front = std::numeric_limits<double>::infinity();
    for (const auto &[name, surface] : structure_->surfaces())
      {
        const auto &X = surface.reference_positions();
        for (std::size_t k = 0; k + 2 < X.size(); k += 3)
          front = std::min(front, X[k] * d.x() + X[k + 1] * d.y() + X[k + 2] * d.z());
      }
    if (std::isfinite(front))
      out_->series.set_result("structure_front", front);
  }

  void Simulation::write_structure_compliance()
  {
    const Vec3 v(par_.pusher_velocity[0], par_.pusher_velocity[1], par_.pusher_velocity[2]);
    if (!structure_ || structure_->model() == structure::Model::rigid || v.norm() == 0 ||
        structure_->monitors().empty() || structure_->surfaces().empty())
      return;
    const Vec3 d = v / v.norm();
    // Once, before the first step: the step's load vector is saved and
    // given back, so the run starts as it would without this.
    const auto saved = structure_->load();
    double total_area = 0.0;
    for (const auto &[name, surface] : structure_->surfaces())
      total_area += structure_->surface_area(name);
    auto u = structure_->make_vector();
    const std::pair<const char *, Vec3> loads[] = {{"horizontal", d}, {"vertical", Vec3(0, 0, 1)}};
    for (const auto &[label, direction] : loads)
      {
        structure_->clear_load();
        for (const auto &[name, surface] : structure_->surfaces())
          {
            const double share = structure_->surface_area(name) / total_area;
            dealii::Tensor<1, 3> f;
            for (unsigned int c = 0; c < 3; ++c)
              f[c] = share * direction[c];
            structure_->add_surface_load(name, f);
          }
        structure_->solve_static(u);
        for (unsigned int k = 0; k < structure_->monitors().size(); ++k)
          {
            const auto x = structure_->monitor_value(u, k);
            out_->series.set_result(structure_->monitors()[k].name + "_compliance_" + label,
                                    x[0] * d.x() + x[1] * d.y() + x[2] * d.z());
          }
      }
    structure_->load() = saved;
  }

  LabResult Simulation::run()
  {
    std::filesystem::create_directories(par_.output_directory);
    out_ = std::make_unique<Output>(par_.output_directory, info_);
    if (!restart_)
      next_checkpoint_ = par_.checkpoint_interval;
    std::vector<std::string> columns = {"time", "step", "time_step", "displacement", "load",
                                        "lateral_strain", "kinetic_energy", "bond_energy",
                                        "contact_energy", "wall_contact_energy",
                                        "gravity_energy", "dissipated_energy",
                                        "released_bond_energy", "wall_work",
                                        "broken_tension", "broken_shear", "touching_pairs",
                                        "energy_imbalance"};
    std::vector<std::string> units = {"s", "-", "s", "m", "N", "-", "J", "J", "J", "J", "J",
                                      "J", "J", "J", "-", "-", "-", "J"};
    for (std::size_t k = 0; k < walls_.size(); ++k)
      {
        std::string n = walls_[k].name;
        std::replace(n.begin(), n.end(), ' ', '_');
        for (const char *c : {"_fx", "_fy", "_fz", "_dz"})
          {
            columns.push_back(n + c);
            units.push_back(c[1] == 'd' ? "m" : "N");
          }
      }
    if (band_.n_particles() > 0)
      {
        columns.insert(columns.end(), {"band_fx", "band_fy", "band_fz", "band_displacement"});
        units.insert(units.end(), {"N", "N", "N", "m"});
      }
    if (sph_on_ || hydrostatic_)
      {
        columns.insert(columns.end(), {"ice_mean_z", "ice_max_speed", "water_max_speed"});
        units.insert(units.end(), {"m", "m/s", "m/s"});
        if (hydrostatic_)
          {
            columns.insert(columns.end(), {"buoyancy_energy", "water_drag_energy"});
            units.insert(units.end(), {"J", "J"});
          }
        if (plate_)
          {
            columns.insert(columns.end(), {"water_inertia_energy", "added_mass_force"});
            units.insert(units.end(), {"J", "N"});
          }
        if (sph_on_)
          {
            columns.push_back("sph_internal_energy");
            units.push_back("J");
          }
      }
    if (structure_)
      {
        for (const auto &c : couplings_)
          {
            for (const char *q : {"_Fx", "_Fy", "_Fz"})
              {
                columns.push_back(c->name() + q);
                units.push_back("N");
              }
            for (const char *q : {"_Mx", "_My", "_Mz"})
              {
                columns.push_back(c->name() + q);
                units.push_back("N m");
              }
            columns.push_back(c->name() + "_contacts");
            units.push_back("-");
            for (const char *q : {"_Fx_mean", "_Fy_mean", "_Fz_mean"})
              {
                columns.push_back(c->name() + q);
                units.push_back("N");
              }
          }
        if (par_.ice_load_csv && !restart_) // a restart continues the file
          {
            out_->ice_load_csv.open(par_.output_directory + "/ice_load.csv");
            out_->ice_load_csv << "time_s";
            for (const auto &c : couplings_)
              for (const char *q : {"_Fx_N", "_Fy_N", "_Fz_N", "_Mx_Nm", "_My_Nm", "_Mz_Nm",
                                    "_Fx_mean_N", "_Fy_mean_N", "_Fz_mean_N"})
                out_->ice_load_csv << ',' << c->name() << q;
            out_->ice_load_csv << '\n';
          }
        columns.insert(columns.end(), {"structure_energy", "structure_damping_energy"});
        units.insert(units.end(), {"J", "J"});
        for (const auto &m : structure_->monitors())
          for (const char *q : {"_ux", "_uy", "_uz"})
            {
              columns.push_back(m.name + q);
              units.push_back("m");
            }
      }
    if (clearing_)
      {
        columns.insert(columns.end(), {"cleared_spheres", "cleared_energy"});
        units.insert(units.end(), {"-", "J"});
        // Rewritten whole: after a restart it holds the checkpoint's log.
        clearing_->write_csv(par_.output_directory + "/rubble_cleared.csv");
      }
    if (restart_)
      resume_output(columns); // series.h5, ice_load.csv, .pvd from the checkpoint on
    else
      {
        out_->series.open(par_.output_directory + "/series.h5", columns, units);
        out_->series.set_attribute("case", par_.file);
        out_->series.set_attribute("floe", "0.1.0");
        write_structure_front();
        write_structure_compliance();
        initial_energy_ = energy().total();
      }
    out_->start = out_->last_progress = std::chrono::steady_clock::now();
    out_->step_at_start = step_;

    if (!restart_)
      {
        record(true);
        write_snapshot();
        next_snapshot_ = par_.snapshot_interval;
      }
    while (!finished())
      {
        step();
        clear_rubble();
        record(false);
        if (par_.snapshot_interval > 0 && time_ + 0.5 * dt_ >= next_snapshot_)
          {
            write_snapshot();
            next_snapshot_ += par_.snapshot_interval;
          }
        print_progress(false);
        if (!particles_.position.empty() && !std::isfinite(particles_.position[0].x()))
          throw std::runtime_error("the simulation became unstable (non-finite positions)");
        // After the finiteness check: an unstable state never replaces a checkpoint.
        if (par_.checkpoint_interval > 0 && time_ + 0.5 * dt_ >= next_checkpoint_)
          {
            next_checkpoint_ += par_.checkpoint_interval; // saved with the state
            write_checkpoint();
          }
      }
    record(true);
    write_snapshot();
    print_progress(true);

    LabResult r;
    r.test = par_.test;
    if (par_.is_lab())
      r = analyse_lab(par_, lab_, disp_, load_, lateral_);
    if (r.test == LabTest::none)
      ;
    else if (r.test == LabTest::uniaxial_compression)
      {
        out_->series.set_result("compressive_modulus", r.compressive_modulus);
        out_->series.set_result("poissons_ratio", r.poissons_ratio);
        out_->series.set_result("compressive_strength", r.compressive_strength);
      }
    else if (r.test == LabTest::uniaxial_tension)
      {
        out_->series.set_result("tensile_modulus", r.tensile_modulus);
        out_->series.set_result("poissons_ratio", r.poissons_ratio);
        out_->series.set_result("tensile_strength", r.tensile_strength);
        out_->series.set_result("tension_axis", double(par_.tension_axis)); // 0 x, 1 y, 2 z
      }
    else
      {
        out_->series.set_result("flexural_modulus", r.flexural_modulus);
        out_->series.set_result("flexural_strength", r.flexural_strength);
      }
    out_->series.set_result("peak_load", r.peak_load);
    {
      // The final state, for the fracture picture of tools/plot_lab.py.
      const std::size_t n = particles_.n_particles();
      std::vector<double> x(n), y(n), z(n), bonds(n);
      std::vector<int> count;
      bonds_.intact_count(count);
      for (std::size_t i = 0; i < n; ++i)
        {
          x[i] = particles_.position[i].x();
          y[i] = particles_.position[i].y();
          z[i] = particles_.position[i].z();
          bonds[i] = count.empty() ? 0.0 : count[i];
        }
      out_->series.write_array("final", "x", x);
      out_->series.write_array("final", "y", y);
      out_->series.write_array("final", "z", z);
      out_->series.write_array("final", "intact_bonds", bonds);
      {
          // Final velocities (splash counts, tools/splash_count.py).
          for (std::size_t i = 0; i < n; ++i)
            {
              x[i] = particles_.velocity[i].x();
              y[i] = particles_.velocity[i].y();
              z[i] = particles_.velocity[i].z();
            }
          out_->series.write_array("final", "vx", x);
          out_->series.write_array("final", "vy", y);
          out_->series.write_array("final", "vz", z);
        }
    }
    out_->series.set_result("time_step", dt_);
    out_->series.close();
    if (par_.is_lab())
      write_curve_files(r);
    out_->timers.print_summary();
    return r;
  }

  void Simulation::write_curve_files(const LabResult &r) const
  {
    std::ofstream csv(par_.output_directory + "/curve.csv");
    const bool uni = r.test == LabTest::uniaxial_compression || r.test == LabTest::uniaxial_tension;
    csv << (uni ? "displacement_m,load_N,strain,stress_Pa,lateral_strain\n"
                : "deflection_m,load_N,strain,stress_Pa,lateral_strain\n");
    csv << std::setprecision(10);
    for (std::size_t k = 0; k < disp_.size(); ++k)
      {
        const double strain = uni ? disp_[k] / lab_.length0
                                  : 6.0 * lab_.height * disp_[k] / (lab_.span * lab_.span);
        const double stress = uni ? load_[k] / lab_.area
                                  : 3.0 * load_[k] * lab_.span /
                                      (2.0 * lab_.width * lab_.height * lab_.height);
        csv << disp_[k] << ',' << load_[k] << ',' << strain << ',' << stress << ','
            << lateral_[k] << '\n';
      }
  }
} // namespace floe::simulation
