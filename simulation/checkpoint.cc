#include "simulation/checkpoint.h"

#include "simulation/input_error.h"
#include "simulation/simulation_output.h"
#include "structure/structure.h"

#include "simulation/quiet_hdf5.h"

#include <hdf5.h>

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace floe::simulation
{
  namespace
  {
    namespace fs = std::filesystem;
    using particles::StateError;
    using particles::Vec3;

    /// Bumped when the layout changes; a checkpoint of another format is refused.
    constexpr std::int64_t format_version = 2; // 2: structure/damping_dissipated, coupling step_work, smallest_time_step

    class Hdf5Writer : public particles::StateWriter
    {
    public:
      explicit Hdf5Writer(const std::string &file) : name_(file)
      {
        file_ = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        if (file_ < 0)
          throw std::runtime_error("cannot create " + file);
        links_ = H5Pcreate(H5P_LINK_CREATE);
        H5Pset_create_intermediate_group(links_, 1);
      }
      ~Hdf5Writer() override { close(); }
      /// Close the file; throws if HDF5 could not write it out.
      void finish()
      {
        const herr_t a = H5Pclose(links_), b = H5Fclose(file_);
        links_ = file_ = -1;
        if (a < 0 || b < 0)
          throw std::runtime_error("cannot write " + name_ + " out (disk full?)");
      }

      void put_doubles(const std::string &path, const double *v, std::size_t rows,
                       std::size_t cols) override
      {
        put(path, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, rows, cols);
      }
      void put_integers(const std::string &path, const std::int64_t *v, std::size_t n) override
      {
        put(path, H5T_STD_I64LE, H5T_NATIVE_INT64, v, n, 1);
      }
      void put_text(const std::string &path, const std::string &text) override
      {
        hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, std::max<std::size_t>(1, text.size()));
        hid_t space = H5Screate(H5S_SCALAR);
        hid_t ds = H5Dcreate2(file_, path.c_str(), type, space, links_, H5P_DEFAULT, H5P_DEFAULT);
        const herr_t ok = ds < 0 ? -1 : H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                                 text.empty() ? "" : text.data());
        if (ds >= 0)
          H5Dclose(ds);
        H5Sclose(space);
        H5Tclose(type);
        if (ok < 0)
          throw std::runtime_error("cannot write " + path + " into " + name_);
      }

    private:
      void put(const std::string &path, hid_t file_type, hid_t mem_type, const void *v,
               std::size_t rows, std::size_t cols)
      {
        const hsize_t dims[2] = {rows, cols};
        hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
        hid_t ds = H5Dcreate2(file_, path.c_str(), file_type, space, links_, H5P_DEFAULT,
                              H5P_DEFAULT);
        herr_t ok = ds < 0 ? -1 : 0;
        if (ds >= 0 && rows * cols > 0)
          ok = H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
        if (ds >= 0)
          H5Dclose(ds);
        H5Sclose(space);
        if (ok < 0)
          throw std::runtime_error("cannot write " + path + " into " + name_);
      }
      void close()
      {
        if (links_ >= 0)
          H5Pclose(links_);
        if (file_ >= 0)
          H5Fclose(file_);
        links_ = file_ = -1;
      }
      std::string name_;
      hid_t       file_ = -1, links_ = -1;
    };

    class Hdf5Reader : public particles::StateReader
    {
    public:
      Hdf5Reader(hid_t file, std::string name) : file_(file), name_(std::move(name)) {}
      ~Hdf5Reader() override { H5Fclose(file_); }

      std::size_t rows(const std::string &path) const override { return shape(path)[0]; }
      std::size_t cols(const std::string &path) const override { return shape(path)[1]; }
      void get_doubles(const std::string &path, double *v, std::size_t rows,
                       std::size_t cols) const override
      {
        get(path, H5T_NATIVE_DOUBLE, v, rows, cols);
      }
      void get_integers(const std::string &path, std::int64_t *v, std::size_t n) const override
      {
        get(path, H5T_NATIVE_INT64, v, n, 1);
      }
      std::string get_text(const std::string &path) const override
      {
        QuietHdf5 quiet;
        hid_t ds = open(path);
        hid_t type = H5Dget_type(ds);
        std::string text(H5Tget_size(type), '\0');
        const herr_t ok = H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data());
        H5Tclose(type);
        H5Dclose(ds);
        if (ok < 0)
          throw StateError("'" + path + "' cannot be read");
        return text.substr(0, text.find('\0'));
      }

    private:
      hid_t open(const std::string &path) const
      {
        // H5Lexists needs every group on the way to exist.
        for (std::size_t k = path.find('/'); k != std::string::npos; k = path.find('/', k + 1))
          if (H5Lexists(file_, path.substr(0, k).c_str(), H5P_DEFAULT) <= 0)
            throw StateError("'" + path + "' is missing");
        if (H5Lexists(file_, path.c_str(), H5P_DEFAULT) <= 0)
          throw StateError("'" + path + "' is missing");
        hid_t ds = H5Dopen2(file_, path.c_str(), H5P_DEFAULT);
        if (ds < 0)
          throw StateError("'" + path + "' cannot be opened");
        return ds;
      }
      std::array<std::size_t, 2> shape(const std::string &path) const
      {
        QuietHdf5 quiet;
        hid_t   ds    = open(path);
        hid_t   space = H5Dget_space(ds);
        hsize_t dims[2] = {0, 1};
        const int rank = H5Sget_simple_extent_ndims(space);
        if (rank >= 1 && rank <= 2)
          H5Sget_simple_extent_dims(space, dims, nullptr);
        H5Sclose(space);
        H5Dclose(ds);
        if (rank < 1 || rank > 2)
          throw StateError("'" + path + "' is not an array");
        return {std::size_t(dims[0]), rank == 2 ? std::size_t(dims[1]) : 1};
      }
      void get(const std::string &path, hid_t mem_type, void *v, std::size_t rows,
               std::size_t cols) const
      {
        const auto s = shape(path);
        if (s[0] != rows || s[1] != cols)
          throw StateError("'" + path + "' is " + std::to_string(s[0]) + " x " +
                           std::to_string(s[1]) + ", expected " + std::to_string(rows) + " x " +
                           std::to_string(cols));
        if (rows * cols == 0)
          return;
        QuietHdf5 quiet;
        hid_t ds = open(path);
        const herr_t ok = H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
        H5Dclose(ds);
        if (ok < 0)
          throw StateError("'" + path + "' cannot be read (damaged data)");
      }
      hid_t       file_;
      std::string name_;
    };

    /// fsync a file or directory so that what was written (or renamed into
    /// it) survives a crash of the machine, not only of the process.
    void sync_path(const std::string &path, bool directory)
    {
      const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
      if (fd < 0)
        throw std::runtime_error("cannot open " + path + " to sync it: " + std::strerror(errno));
      const int rc = ::fsync(fd);
      ::close(fd);
      if (rc != 0 && !directory) // some file systems refuse fsync on a directory
        throw std::runtime_error("cannot sync " + path + ": " + std::strerror(errno));
    }

    // Series of pairs (time, name), as the .pvd writers keep them.
    using Records = std::vector<std::pair<double, std::string>>;
    void put_records(particles::StateWriter &w, const std::string &path, const Records &r)
    {
      std::vector<double> t;
      std::string         names;
      for (const auto &[time, name] : r)
        {
          t.push_back(time);
          names += name + '\n';
        }
      w.put(path + "/time", t);
      w.put_text(path + "/names", names);
    }
    Records get_records(const particles::StateReader &r, const std::string &path)
    {
      std::vector<double> t;
      r.get(path + "/time", t);
      std::istringstream names(r.get_text(path + "/names"));
      Records            out;
      for (double time : t)
        {
          std::string name;
          if (!std::getline(names, name))
            throw StateError("'" + path + "/names' lists fewer files than times");
          out.emplace_back(time, name);
        }
      return out;
    }
  } // namespace

  std::string previous_checkpoint(const std::string &file)
  {
    const fs::path p(file);
    return (p.parent_path() / (p.stem().string() + ".prev" + p.extension().string())).string();
  }

  void write_checkpoint_file(const std::string &file,
                             const std::function<void(particles::StateWriter &)> &fill)
  {
    const std::string tmp = file + ".tmp", prev = previous_checkpoint(file);
    QuietHdf5         quiet;
    try
      {
        Hdf5Writer w(tmp);
        fill(w);
        w.finish();
        sync_path(tmp, false);
      }
    catch (const std::exception &e)
      {
        std::error_code ec;
        if (!fs::is_directory(tmp, ec))
          fs::remove(tmp, ec);
        throw std::runtime_error("checkpoint " + file + " not written: " + e.what() +
                                 "; the last checkpoint is kept");
      }
    // Keep the last checkpoint as .prev (a hard link: file itself never
    // goes missing), then replace file in one rename.
    std::error_code ec;
    if (fs::exists(file, ec))
      {
        fs::remove(prev, ec);
        fs::create_hard_link(file, prev, ec);
        if (ec)
          fs::copy_file(file, prev, fs::copy_options::overwrite_existing, ec);
        if (ec)
          {
            fs::remove(tmp, ec);
            throw std::runtime_error("checkpoint " + file + " not written: cannot keep the last "
                                     "one as " + prev + "; the last checkpoint is kept");
          }
      }
    if (std::rename(tmp.c_str(), file.c_str()) != 0)
      {
        const std::string why = std::strerror(errno);
        fs::remove(tmp, ec);
        throw std::runtime_error("checkpoint " + file + " not written: rename failed (" + why +
                                 "); the last checkpoint is kept");
      }
    const fs::path dir = fs::path(file).parent_path();
    sync_path(dir.empty() ? "." : dir.string(), true);
  }

  std::unique_ptr<particles::StateReader> open_checkpoint(const std::string &file,
                                                          std::string &why)
  {
    std::error_code ec;
    if (!fs::exists(file, ec))
      {
        why = "there is no checkpoint " + file;
        return nullptr;
      }
    QuietHdf5 quiet;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0)
      {
        why = "the checkpoint " + file + " is truncated or damaged (HDF5 cannot open it)";
        return nullptr;
      }
    return std::make_unique<Hdf5Reader>(f, file);
  }

  // ---- the Simulation's state ------------------------------------------

  void Simulation::save_state(particles::StateWriter &w) const
  {
    w.put_integers("meta/format", &format_version, 1);
    w.put_text("meta/case_hash", par_.parameter_hash);
    w.put_text("meta/case_file", par_.file);
    w.put_text("meta/floe", "0.1.0");

    // The time loop: clock, step, the neighbour check's drift, the coupling
    // substep, the energy ledger, the output and checkpoint clocks and what
    // the lab's stop test looks at.
    w.put("simulation/time", time_);
    w.put_count("simulation/step", step_);
    w.put("simulation/time_step", dt_);
    w.put("simulation/smallest_time_step", smallest_dt_);
    w.put("simulation/last_step_max", last_step_max_);
    w.put_count("simulation/substep", substep_);
    w.put("simulation/dissipated", dissipated_);
    w.put("simulation/contact_energy", contact_energy_);
    w.put("simulation/wall_energy", wall_energy_);
    w.put("simulation/water_drag", water_drag_);
    if (plate_)
      plate_->save(w, "plate_added_mass/");
    if (clearing_)
      {
        clearing_->save(w, "clearing");
        w.put("simulation/cleared_energy", cleared_energy_);
      }
    w.put("simulation/initial_energy", initial_energy_);
    w.put("simulation/next_series", next_series_);
    w.put("simulation/next_snapshot", next_snapshot_);
    w.put("simulation/next_checkpoint", next_checkpoint_);
    w.put("simulation/displacement", disp_);
    w.put("simulation/load", load_);
    w.put("simulation/lateral", lateral_);
    w.put("simulation/peak_load", peak_load_);
    w.put("simulation/load_impulse", load_impulse_);
    w.put("simulation/load_impulse_time", load_impulse_time_);
    w.put_count("simulation/events_written", events_written_);

    // Particles: all per-node arrays but force and torque, which every step
    // clears and computes before it uses them (hydrostatic added mass
    // changes inv_mass, so the inverse masses are kept as they are).
    const auto &p = particles_;
    w.put("particles/position", p.position);
    w.put("particles/velocity", p.velocity);
    w.put("particles/angular_velocity", p.angular_velocity);
    w.put("particles/radius", p.radius);
    w.put("particles/mass_dem", p.mass_dem);
    w.put("particles/mass_sph", p.mass_sph);
    w.put("particles/inv_mass", p.inv_mass);
    w.put("particles/inv_inertia", p.inv_inertia);
    w.put("particles/material_id", p.material_id);

    bonds_.save(w, "bonds");
    neighbors_.save(w, "neighbors");
    contacts_.save(w, "contacts");
    for (std::size_t k = 0; k < walls_.size(); ++k)
      {
        const contact::Wall &wall = walls_[k];
        const std::string    g    = "walls/" + std::to_string(k);
        w.put_text(g + "/name", wall.name);
        w.put(g + "/kinematics", std::vector<Vec3>{wall.point, wall.velocity, wall.displacement,
                                                   wall.reaction});
        w.put(g + "/work", wall.work);
        w.put_count(g + "/n_contacts", wall.n_contacts);
        w.put(g + "/history", wall.history);
      }
    if (band_.n_particles() > 0)
      band_.save(w, "band");
    for (std::size_t k = 0; k < lab_.grips.size(); ++k)
      if (lab_.grips[k].n_particles() > 0)
        lab_.grips[k].save(w, "grips/" + std::to_string(k));
    if (sph_on_)
      sph_.save(w, "sph");
    if (structure_)
      {
        structure_->save(w, "structure");
        for (std::size_t k = 0; k < couplings_.size(); ++k)
          couplings_[k]->save(w, "coupling/" + std::to_string(k));
      }

    // Output writers: rows and breaks in series.h5, bytes of ice_load.csv,
    // the .pvd records.
    w.put_count("output/series_rows", out_->series.n_rows());
    w.put_count("output/series_breaks", out_->series.n_breaks());
    const std::int64_t csv =
      out_->ice_load_csv.is_open() ? std::int64_t(out_->ice_load_csv.tellp()) : -1;
    w.put_integers("output/ice_load_csv_bytes", &csv, 1);
    put_records(w, "output/particles", out_->snapshots.records());
    put_records(w, "output/structure", out_->structure_snapshots.records());
    const auto &surfaces = out_->surfaces.records();
    w.put_count("output/surfaces/n", surfaces.size());
    for (std::size_t k = 0; k < surfaces.size(); ++k)
      {
        w.put_text("output/surfaces/" + std::to_string(k) + "/group", surfaces[k].first);
        put_records(w, "output/surfaces/" + std::to_string(k), surfaces[k].second);
      }
  }

  void Simulation::write_checkpoint()
  {
    dealii::TimerOutput::Scope s(out_->timers, "checkpoint");
    // What the checkpoint says is on disk must be on disk: the buffered
    // series rows and the CSV go out first.
    out_->series.flush();
    if (out_->ice_load_csv.is_open())
      out_->ice_load_csv.flush();
    try
      {
        write_checkpoint_file(par_.checkpoint_file,
                              [this](particles::StateWriter &w) { save_state(w); });
      }
    catch (const std::exception &e)
      {
        // A failed checkpoint does not end a run that is otherwise well:
        // say so, keep the last one, try again at the next interval.
        info_ << "floe: warning: " << e.what() << std::endl;
      }
  }

  void Simulation::restore_state(const particles::StateReader &r)
  {
    time_           = r.get_double("simulation/time");
    step_           = r.get_count("simulation/step");
    if (par_.adaptive_sph_step)
      {
        // The adaptive SPH step was where the run had taken it.
        dt_          = r.get_double("simulation/time_step");
        smallest_dt_ = r.get_double("simulation/smallest_time_step");
        if (structure_)
          structure_->set_time_step(par_.coupling_substeps * dt_);
      }
    else if (r.get_double("simulation/time_step") != dt_)
      throw StateError("'simulation/time_step' differs from this run's time step");
    last_step_max_  = r.get_double("simulation/last_step_max");
    substep_        = unsigned(r.get_count("simulation/substep"));
    dissipated_     = r.get_double("simulation/dissipated");
    contact_energy_ = r.get_double("simulation/contact_energy");
    wall_energy_    = r.get_double("simulation/wall_energy");
    water_drag_     = r.get_double("simulation/water_drag");
    if (plate_)
      {
        // The cells are numbered on the grid of the run that wrote them,
        // which spans its drift to its End time; checkpoints written before
        // floe kept that grid can only be carried on on the same one.
        if (!restart_->legacy_fingerprint &&
            !particles::PlateAddedMass::holds_grid(r, "plate_added_mass/"))
          throw StateError("'plate_added_mass/grid' is missing: the checkpoint was written before "
                           "floe kept the water's added-mass grid in it, so it can only continue "
                           "to the Time/End time that wrote it");
        plate_->restore(r, "plate_added_mass/");
      }
    if (clearing_)
      {
        clearing_->restore(r, "clearing");
        cleared_energy_ = r.get_double("simulation/cleared_energy");
      }
    initial_energy_ = r.get_double("simulation/initial_energy");
    next_series_    = r.get_double("simulation/next_series");
    next_snapshot_  = r.get_double("simulation/next_snapshot");
    next_checkpoint_ = r.get_double("simulation/next_checkpoint");
    r.get("simulation/displacement", disp_);
    r.get("simulation/load", load_, disp_.size());
    r.get("simulation/lateral", lateral_, disp_.size());
    peak_load_      = r.get_double("simulation/peak_load");
    r.get("simulation/load_impulse", load_impulse_, load_impulse_.size());
    load_impulse_time_ = r.get_double("simulation/load_impulse_time");
    events_written_ = r.get_count("simulation/events_written");

    auto &p = particles_;
    const std::size_t n = p.n_particles();
    r.get("particles/position", p.position, n);
    r.get("particles/velocity", p.velocity, n);
    r.get("particles/angular_velocity", p.angular_velocity, n);
    r.get("particles/radius", p.radius, n);
    r.get("particles/mass_dem", p.mass_dem, n);
    r.get("particles/mass_sph", p.mass_sph, n);
    r.get("particles/inv_mass", p.inv_mass, n);
    r.get("particles/inv_inertia", p.inv_inertia, n);
    r.get("particles/material_id", p.material_id, n);
    p.clear_forces();

    bonds_.restore(r, "bonds");
    if (dem_pairs_)
      {
        neighbors_.restore(r, "neighbors");
        contacts_.restore(r, "contacts", neighbors_, bonds_, n);
      }
    for (std::size_t k = 0; k < walls_.size(); ++k)
      {
        contact::Wall    &wall = walls_[k];
        const std::string g    = "walls/" + std::to_string(k);
        if (r.get_text(g + "/name") != wall.name)
          throw StateError("'" + g + "/name' is '" + r.get_text(g + "/name") + "', not '" +
                           wall.name + "'");
        std::vector<Vec3> kin;
        r.get(g + "/kinematics", kin, 4);
        wall.point        = kin[0];
        wall.velocity     = kin[1];
        wall.displacement = kin[2];
        wall.reaction     = kin[3];
        wall.work         = r.get_double(g + "/work");
        wall.n_contacts   = r.get_count(g + "/n_contacts");
        r.get(g + "/history", wall.history);
        if (!wall.history.empty() && wall.history.size() != n)
          throw StateError("'" + g + "/history' does not hold one spring per particle");
      }
    if (band_.n_particles() > 0)
      band_.restore(r, "band");
    for (std::size_t k = 0; k < lab_.grips.size(); ++k)
      if (lab_.grips[k].n_particles() > 0)
        lab_.grips[k].restore(r, "grips/" + std::to_string(k));
    if (sph_on_)
      sph_.restore(r, "sph");
    if (structure_)
      {
        structure_->restore(r, "structure");
        for (std::size_t k = 0; k < couplings_.size(); ++k)
          couplings_[k]->restore(r, "coupling/" + std::to_string(k), n);
      }

    restart_->series_rows        = r.get_count("output/series_rows");
    restart_->series_breaks      = r.get_count("output/series_breaks");
    r.get_integers("output/ice_load_csv_bytes", &restart_->ice_load_csv_bytes, 1);
    restart_->particle_records  = get_records(r, "output/particles");
    restart_->structure_records = get_records(r, "output/structure");
    const std::size_t ns = r.get_count("output/surfaces/n");
    for (std::size_t k = 0; k < ns; ++k)
      restart_->surface_records.emplace_back(
        r.get_text("output/surfaces/" + std::to_string(k) + "/group"),
        get_records(r, "output/surfaces/" + std::to_string(k)));
  }

  void Simulation::restore_checkpoint()
  {
    const std::string &file  = par_.checkpoint_file;
    const std::string  entry = "Checkpoint/File";
    const std::string  prev  = previous_checkpoint(file);
    const std::string  fresh = "run the case without --restart to start it afresh";
    std::string        why;
    const auto reader = open_checkpoint(file, why);
    if (!reader)
      throw InputError(par_.file, entry,
                       why + (fs::exists(prev) ? "; the one before it is kept as " + prev +
                                                   ": copy it to " + file + " to restart from it, or "
                                               : "; ") +
                         fresh);
    try
      {
        if (reader->get_count("meta/format") != std::size_t(format_version))
          throw InputError(par_.file, entry,
                           "the checkpoint " + file + " has another format than this floe's; " +
                             fresh);
        // The fingerprint leaves out Time/End time, so that a run can be
        // carried on past the end it was set to; checkpoints written until
        // 2026-12-21 have it in, and are taken up by their own End time.
        const std::string hash = reader->get_text("meta/case_hash");
        if (hash != par_.parameter_hash && hash != par_.parameter_hash_with_end_time)
          throw InputError(par_.file, entry,
                           "the checkpoint " + file + " was written by another case (" +
                             reader->get_text("meta/case_file") +
                             ", or this one with other parameters: fingerprint " + hash +
                             ", this case's " + par_.parameter_hash +
                             "); restart with the case and --set options that wrote it (for a checkpoint "
                             "written before 2026-12-21, with its Time/End time too), or " +
                             fresh);
        restart_       = std::make_unique<Restart>();
        restart_->file = file;
        restart_->legacy_fingerprint = hash == par_.parameter_hash_with_end_time;
        restore_state(*reader);
      }
    catch (const StateError &e)
      {
        restart_.reset();
        throw InputError(par_.file, entry,
                         "the checkpoint " + file + " does not fit this scene: " + e.what() +
                           "; " + fresh);
      }
    // A run carried on must end after its checkpoint (it may end later than
    // the run that wrote it: the fingerprint leaves the End time out).
    if (!par_.is_lab() && par_.end_time < time_ - 0.5 * dt_)
      {
        std::ostringstream m;
        m << "is " << par_.end_time << " s, before the checkpoint " << file << " at t = " << time_
          << " s; give an End time at or after it to carry the run on, or " << fresh;
        restart_.reset();
        throw InputError(par_.file, "Time/End time", m.str());
      }
    // The output it continues must be there and reach the checkpoint.
    const std::string series = par_.output_directory + "/series.h5";
    const std::string bad =
      TimeSeriesWriter::why_not_resumable(series, restart_->series_rows, restart_->series_breaks);
    const std::string csv = par_.output_directory + "/ice_load.csv";
    std::string       bad_csv;
    if (restart_->ice_load_csv_bytes >= 0 &&
        (!fs::exists(csv) || std::int64_t(fs::file_size(csv)) < restart_->ice_load_csv_bytes))
      bad_csv = csv + " is missing or shorter than the checkpoint recorded";
    if (!bad.empty() || !bad_csv.empty())
      {
        restart_.reset();
        throw InputError(par_.file, entry,
                         "cannot continue from the checkpoint " + file + ": " +
                           (bad.empty() ? bad_csv : bad) + "; " + fresh);
      }
    restart_->step = step_;
    info_ << "  restarting from " << file << " at t = " << time_ << " s (step " << step_
          << ")\n";
  }

  std::size_t Simulation::step_at_restart() const { return restart_ ? restart_->step : 0; }

  void Simulation::resume_output(const std::vector<std::string> &columns)
  {
    const Restart &r = *restart_;
    out_->series.resume(par_.output_directory + "/series.h5", columns, r.series_rows,
                        r.series_breaks);
    if (r.ice_load_csv_bytes >= 0)
      {
        // Rows a killed run wrote after the checkpoint are cut off.
        const std::string csv = par_.output_directory + "/ice_load.csv";
        fs::resize_file(csv, std::uintmax_t(r.ice_load_csv_bytes));
        // in|out opens without truncating; writes continue at the end (and
        // tellp() there is the byte count the next checkpoint records).
        out_->ice_load_csv.open(csv, std::ios::in | std::ios::out);
        out_->ice_load_csv.seekp(0, std::ios::end);
      }
    out_->snapshots.restore_records(r.particle_records);
    if (structure_)
      {
        out_->structure_snapshots.restore_records(r.structure_records);
        out_->surfaces.restore_records(r.surface_records);
      }
  }
} // namespace floe::simulation
