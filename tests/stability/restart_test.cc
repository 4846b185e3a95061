// Checkpoint and restart (issue 8, docs/reliability.md "Checkpoint and
// restart"). The floe binary is run as a user runs it, in a child process:
// once to its end, and once killed with SIGKILL after it has written a
// checkpoint and some output past it, then continued with --restart. The
// continued run must end bit-identical to the uninterrupted one: every
// dataset of series.h5 (the time series, bond breaks, final particle state,
// results), curve.csv / ice_load.csv and the ParaView records. A truncated
// checkpoint, one of another case and a missing one are refused before the
// run; a checkpoint write that fails leaves the last one in place.
#include "simulation/checkpoint.h"
#include "simulation/input_error.h"
#include "simulation/parameters.h"
#include "simulation/simulation.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
  namespace fs = std::filesystem;
  using floe::simulation::InputError;

  const std::string source_dir = FLOE_SOURCE_DIR;

  class TempDir
  {
  public:
    explicit TempDir(const std::string &tag)
      : path_(fs::temp_directory_path() / ("floe-" + tag + "-" + std::to_string(::getpid())))
    {
      fs::remove_all(path_);
      fs::create_directories(path_);
    }
    ~TempDir()
    {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
    fs::path path() const { return path_; }

  private:
    fs::path path_;
  };

  /// Start `floe args...` with stdout and stderr into log; returns its pid.
  pid_t spawn_floe(const std::vector<std::string> &args, const fs::path &log, const fs::path &cwd)
  {
    const pid_t pid = ::fork();
    if (pid == 0)
      {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        if (::chdir(cwd.c_str()) != 0)
          ::_exit(126);
        std::vector<char *> argv{const_cast<char *>(FLOE_BINARY)};
        for (const auto &a : args)
          argv.push_back(const_cast<char *>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(FLOE_BINARY, argv.data());
        ::_exit(127);
      }
    return pid;
  }

  std::string read_text(const fs::path &file)
  {
    std::ifstream     in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// Run floe to its end; returns the exit code (its log on failure).
  int run_floe(const std::vector<std::string> &args, const fs::path &log, const fs::path &cwd)
  {
    const pid_t pid    = spawn_floe(args, log, cwd);
    int         status = 0;
    ::waitpid(pid, &status, 0);
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    EXPECT_EQ(rc, 0) << read_text(log);
    return rc;
  }

  /// Every dataset of an HDF5 file, read as doubles (bit patterns compared).
  std::map<std::string, std::vector<double>> read_datasets(const fs::path &file)
  {
    std::map<std::string, std::vector<double>> out;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << "cannot open " << file;
    if (f < 0)
      return out;
    H5Ovisit(
      f, H5_INDEX_NAME, H5_ITER_NATIVE,
      [](hid_t obj, const char *name, const H5O_info_t *info, void *data) -> herr_t {
        if (info->type != H5O_TYPE_DATASET)
          return 0;
        hid_t ds = H5Dopen2(obj, name, H5P_DEFAULT);
        hid_t type = H5Dget_type(ds);
        if (H5Tget_class(type) == H5T_FLOAT || H5Tget_class(type) == H5T_INTEGER)
          {
            hid_t space = H5Dget_space(ds);
            std::vector<double> v(std::size_t(H5Sget_simple_extent_npoints(space)));
            if (!v.empty())
              H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
            (*static_cast<std::map<std::string, std::vector<double>> *>(data))[name] = v;
            H5Sclose(space);
          }
        H5Tclose(type);
        H5Dclose(ds);
        return 0;
      },
      &out);
    H5Fclose(f);
    return out;
  }

  /// Bit-for-bit equality of the two files' datasets; returns the names that differ.
  std::vector<std::string> differing_datasets(const fs::path &a, const fs::path &b)
  {
    const auto da = read_datasets(a), db = read_datasets(b);
    std::vector<std::string> differ;
    for (const auto &[name, v] : da)
      {
        const auto it = db.find(name);
        if (it == db.end() || it->second.size() != v.size() ||
            (!v.empty() && std::memcmp(v.data(), it->second.data(), v.size() * sizeof(double))))
          differ.push_back(name);
      }
    for (const auto &[name, v] : db)
      if (!da.count(name))
        differ.push_back(name + " (only in the restarted run)");
    return differ;
  }

  /// A text output file without deal.II's "generated on <date>" comment.
  std::string without_date(const fs::path &file)
  {
    std::istringstream in(read_text(file));
    std::string        line, out;
    while (std::getline(in, line))
      if (line.find("generated by the deal.II library on") == std::string::npos)
        out += line + '\n';
    return out;
  }

  std::size_t series_rows(const fs::path &file)
  {
    const auto d = read_datasets(file);
    const auto it = d.find("series/time");
    return it == d.end() ? 0 : it->second.size();
  }

  /// Run case to its end in one/, and in two/ killed (SIGKILL) once the
  /// snapshot file `kill_after` exists (after a checkpoint), then restarted;
  /// then compare every output file.
  void kill_and_restart(const std::string &case_file, std::vector<std::string> sets,
                        const std::string &kill_after, const std::string &tag,
                        bool rows_past_checkpoint = true)
  {
    TempDir dir(tag);
    const fs::path one = dir.path() / "one", two = dir.path() / "two";
    const fs::path case_dir = fs::path(case_file).parent_path(); // the mesh path is relative
    const auto args = [&](const fs::path &out) {
      std::vector<std::string> a = {"run", case_file, "--threads", "1"};
      for (const auto &s : sets)
        a.insert(a.end(), {"--set", s});
      a.insert(a.end(), {"--set", "Output/Directory=" + out.string(), "--set",
                         "Output/Progress=false"});
      return a;
    };
    ASSERT_EQ(run_floe(args(one), dir.path() / "one.log", case_dir), 0);

    // The run to be killed: after a checkpoint and a snapshot past it.
    const pid_t pid = spawn_floe(args(two), dir.path() / "two.log", case_dir);
    int         status = 0;
    bool        ended  = false;
    const auto  t0     = std::chrono::steady_clock::now();
    while (!(fs::exists(two / "checkpoint.h5") && fs::exists(two / kill_after)))
      {
        if (::waitpid(pid, &status, WNOHANG) == pid)
          {
            ended = true;
            break;
          }
        if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(120))
          break;
        std::this_thread::sleep_for(std::chrono::microseconds(500));
      }
    ASSERT_FALSE(ended) << "the run ended before it could be killed: " << read_text(dir.path() / "two.log");
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "not killed";

    // The killed run wrote output past its checkpoint, which the restart must drop.
    std::size_t kept_rows = 0;
    {
      std::string why;
      const auto  r = floe::simulation::open_checkpoint((two / "checkpoint.h5").string(), why);
      ASSERT_TRUE(r) << why;
      kept_rows = r->get_count("output/series_rows");
      const std::size_t kept_snapshots = r->rows("output/particles/time");
      std::size_t       snapshots      = 0;
      while (fs::exists(two / ("particles_" + std::string(5 - std::to_string(snapshots).size(), '0') +
                               std::to_string(snapshots) + ".vtu")))
        ++snapshots;
      const std::size_t rows = series_rows(two / "series.h5");
      EXPECT_GT(snapshots, kept_snapshots) << "no snapshot written past the checkpoint";
      if (rows_past_checkpoint)
        EXPECT_GT(rows, kept_rows) << "no series rows written past the checkpoint";
      if (std::getenv("FLOE_TEST_VERBOSE"))
        std::printf("  [floe] killed at %zu rows on disk and %zu snapshots; the checkpoint keeps "
                    "%zu rows and %zu snapshots\n",
                    rows, snapshots, kept_rows, kept_snapshots);
    }
    EXPECT_FALSE(read_datasets(two / "series.h5").count("final/x")) << "the killed run had finished";

    auto restart = args(two);
    restart.push_back("--restart");
    ASSERT_EQ(run_floe(restart, dir.path() / "restart.log", case_dir), 0);
    EXPECT_NE(read_text(dir.path() / "restart.log").find("restarting from"), std::string::npos);

    // Bit-identical results.
    const auto differ = differing_datasets(one / "series.h5", two / "series.h5");
    EXPECT_TRUE(differ.empty()) << differ.size() << " datasets differ, the first " << differ[0];
    EXPECT_TRUE(read_datasets(two / "series.h5").count("final/x"));
    std::size_t compared = 0;
    for (const auto &e : fs::directory_iterator(one))
      {
        const std::string ext = e.path().extension().string(), name = e.path().filename().string();
        if (ext != ".csv" && ext != ".pvd" && ext != ".vtu")
          continue;
        ASSERT_TRUE(fs::exists(two / name)) << name << " missing after the restart";
        EXPECT_TRUE(without_date(e.path()) == without_date(two / name)) << name << " differs";
        ++compared;
      }
    EXPECT_GT(compared, 3u);
    for (const auto &e : fs::directory_iterator(two))
      EXPECT_TRUE(fs::exists(one / e.path().filename()) ||
                  e.path().filename().string().rfind("checkpoint", 0) == 0)
        << e.path().filename() << " only in the restarted run";
  }

  /// A short lab run into dir with checkpoints (in process); returns its case.
  floe::simulation::CaseParameters lab_case(const fs::path &dir,
                                            std::vector<std::pair<std::string, std::string>> more = {})
  {
    std::vector<std::pair<std::string, std::string>> o = {
      {"Specimen/Particle diameter", "0.04"}, {"Loading/Speed", "0.05"},
      {"Loading/Maximum displacement", "0.0005"}, {"Output/Directory", dir.string()},
      {"Output/Progress", "false"}, {"Checkpoint/Interval", "0.002"}};
    o.insert(o.end(), more.begin(), more.end());
    return floe::simulation::read_case(source_dir + "/cases/lab-uniaxial/case.prm", o);
  }

  /// The InputError restore_checkpoint throws for case c ("" if none).
  std::string restart_refusal(const floe::simulation::CaseParameters &c)
  {
    std::ostringstream           info;
    floe::simulation::Simulation sim(c, info);
    sim.setup();
    try
      {
        sim.restore_checkpoint();
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

// A bonded uniaxial specimen (D = 40 mm, 528 particles, 2537 bonds) crushed
// at 50 mm/s to 6 mm (0.12 s, 19,234 steps; its peak is at 0.03 s): one
// series row per step (so that the 512-row buffer reaches the file between
// checkpoints), killed at t >= 0.04 s, after the checkpoint of 0.035 s, which
// holds broken bonds and the tangential springs of touching fragments.
TEST(Restart, KilledLabRunRestartedIsBitIdentical)
{
  kill_and_restart(source_dir + "/cases/lab-uniaxial/case.prm",
                   {"Specimen/Particle diameter=0.04", "Loading/Speed=0.05",
                    "Loading/Stop fraction=0", "Output/Series interval=1e-6",
                    "Output/Snapshot interval=0.005", "Checkpoint/Interval=0.035"},
                   "particles_00008.vtu", "restart-lab");
}

// The ice block dropped onto the elastic cantilever (k = 10 substeps per
// structure step), shortened to 0.055 s: it lands at 0.032 s. A series row
// every 10 us (512 of them, one buffer, reach the file 5.1 ms after a
// checkpoint, before the kill). Killed after the
// snapshot of 0.045 s and restarted from the checkpoint of 0.0375 s: after
// the impact, the beam vibrating, in the middle of a coupling step.
// ice_load.csv and the structure's and surface's records are compared too.
TEST(Restart, KilledCoupledRunRestartedIsBitIdentical)
{
  kill_and_restart(source_dir + "/cases/block-on-cantilever/case.prm",
                   {"Time/End time=0.055", "Output/Series interval=1e-5",
                    "Output/Snapshot interval=0.005",
                    "Checkpoint/Interval=0.0125", "Coupling/Ice load CSV=true"},
                   "particles_00009.vtu", "restart-coupled");
}

// SPH water (the dam break, shortened to 0.06 s; 800 water and 10,680
// boundary particles): densities and the SPH neighbour list restored.
// Killed after the snapshot of 0.03 s, restarted from the checkpoint of
// 0.02 s. The series (a row every 2 ms, one per 13 steps) never fills its
// 512-row buffer between checkpoints, so only snapshots lie past it.
TEST(Restart, KilledSphRunRestartedIsBitIdentical)
{
  kill_and_restart(source_dir + "/cases/dam-break/case.prm",
                   {"Time/End time=0.06", "Output/Snapshot interval=0.005",
                    "Checkpoint/Interval=0.02"},
                   "particles_00006.vtu", "restart-sph", false);
}

// The ice block (420 particles, 1982 bonds) floating in hydrostatic water (its added mass changes the
// inverse masses every step), driven through the water by a velocity band
// (Loading/Driver = band: its reaction, displacement and work are state), to
// 1 s: killed after the snapshot of 0.4 s, restarted from the checkpoint of 0.3 s.
TEST(Restart, KilledFloatingRunRestartedIsBitIdentical)
{
  kill_and_restart(source_dir + "/cases/floating-block/case.prm",
                   {"Time/End time=1", "Output/Snapshot interval=0.05",
                    "Checkpoint/Interval=0.3", "Loading/Pusher velocity=0.2, 0, 0",
                    "Loading/Pusher ramp time=0.2", "Loading/Driver=band",
                    "Loading/Band depth=0.06"},
                   "particles_00008.vtu", "restart-floating", false);
}

// The same with the water's inertia under the block (Water/Plate added
// mass): the cells in the system, the factor's matrix and the last solution
// are state.
TEST(Restart, KilledPlateAddedMassRunRestartedIsBitIdentical)
{
  kill_and_restart(source_dir + "/cases/floating-block/case.prm",
                   {"Time/End time=1", "Output/Snapshot interval=0.05",
                    "Checkpoint/Interval=0.3", "Loading/Pusher velocity=0.2, 0, 0",
                    "Loading/Pusher ramp time=0.2", "Loading/Driver=band",
                    "Loading/Band depth=0.06", "Water/Added mass coefficient=0",
                    "Water/Plate added mass=true", "Water/Added mass cell size=0.1"},
                   "particles_00008.vtu", "restart-plate", false);
}

// Refused before the run, naming the case, Checkpoint/File and the
// checkpoint, and leaving the output as it was: no checkpoint, a truncated
// one, one of another case.
TEST(Restart, MissingTruncatedAndForeignCheckpointsAreRefused)
{
  TempDir dir("restart-refused");
  const auto c = lab_case(dir.path());
  const std::string ck = c.checkpoint_file;
  EXPECT_EQ(ck, (dir.path() / "checkpoint.h5").string());

  // None yet.
  std::string m = restart_refusal(c);
  EXPECT_NE(m.find("there is no checkpoint " + ck), std::string::npos) << m;
  EXPECT_NE(m.find(c.file), std::string::npos) << m;
  EXPECT_NE(m.find("Checkpoint/File"), std::string::npos) << m;

  {
    std::ostringstream           info;
    floe::simulation::Simulation sim(c, info);
    sim.setup();
    sim.run();
  }
  ASSERT_TRUE(fs::exists(ck));
  ASSERT_TRUE(fs::exists(floe::simulation::previous_checkpoint(ck)));
  const std::string series = read_text(dir.path() / "series.h5");

  // The same case takes it.
  EXPECT_EQ(restart_refusal(c), "");

  // Another case (one parameter changed with --set) does not.
  m = restart_refusal(lab_case(dir.path(), {{"Bonds/Normal strength", "0.5e6"}}));
  EXPECT_NE(m.find("was written by another case"), std::string::npos) << m;
  EXPECT_NE(m.find(ck), std::string::npos) << m;
  // The checkpoint settings and the thread count are not part of the case.
  EXPECT_EQ(restart_refusal(lab_case(dir.path(), {{"Checkpoint/Interval", "0.5"},
                                                  {"Scene/Threads", "3"}})),
            "");

  // Truncated to half its length.
  const auto size = fs::file_size(ck);
  fs::resize_file(ck, size / 2);
  m = restart_refusal(c);
  EXPECT_NE(m.find("the checkpoint " + ck + " is truncated or damaged"), std::string::npos) << m;
  EXPECT_NE(m.find(floe::simulation::previous_checkpoint(ck)), std::string::npos)
    << "the message should point to the previous checkpoint: " << m;
  EXPECT_EQ(read_text(dir.path() / "series.h5"), series) << "the output was touched";
  if (std::getenv("FLOE_TEST_VERBOSE"))
    std::printf("  [floe] %s\n", m.c_str());

  // Doing what it says (the previous checkpoint copied over it) is taken.
  fs::copy_file(floe::simulation::previous_checkpoint(ck), ck, fs::copy_options::overwrite_existing);
  EXPECT_EQ(restart_refusal(c), "");
  // Without the output it continues, it is refused.
  fs::rename(dir.path() / "series.h5", dir.path() / "series-moved.h5");
  m = restart_refusal(c);
  EXPECT_NE(m.find("cannot continue from the checkpoint " + ck), std::string::npos) << m;
  EXPECT_NE(m.find("series.h5 cannot be opened"), std::string::npos) << m;
}

// The temporary file + rename sequence: a second write keeps the first as
// .prev; a write that fails (its temporary path is taken by a directory, so
// HDF5 cannot create it: this holds for root too, unlike a read-only
// folder) throws, naming the file, and leaves both checkpoints as they were.
TEST(Restart, FailedCheckpointWriteKeepsTheLastOne)
{
  TempDir           dir("restart-atomic");
  const std::string file = (dir.path() / "checkpoint.h5").string();
  const std::string prev = floe::simulation::previous_checkpoint(file);
  EXPECT_EQ(prev, (dir.path() / "checkpoint.prev.h5").string());
  const auto write = [&](double x) {
    floe::simulation::write_checkpoint_file(file, [x](floe::particles::StateWriter &w) {
      w.put("value", std::vector<double>(1000, x));
    });
  };
  const auto value = [](const std::string &f) {
    std::string why;
    const auto  r = floe::simulation::open_checkpoint(f, why);
    EXPECT_TRUE(r) << why;
    std::vector<double> v;
    if (r)
      r->get("value", v, 1000);
    return v.empty() ? -1.0 : v[0];
  };
  write(1.0);
  EXPECT_EQ(value(file), 1.0);
  EXPECT_FALSE(fs::exists(prev));
  write(2.0);
  EXPECT_EQ(value(file), 2.0);
  EXPECT_EQ(value(prev), 1.0);
  EXPECT_FALSE(fs::exists(file + ".tmp"));

  fs::create_directory(file + ".tmp");
  std::string message;
  try
    {
      write(3.0);
    }
  catch (const std::runtime_error &e)
    {
      message = e.what();
    }
  EXPECT_NE(message.find("checkpoint " + file + " not written"), std::string::npos) << message;
  EXPECT_NE(message.find("the last checkpoint is kept"), std::string::npos) << message;
  EXPECT_EQ(value(file), 2.0);
  EXPECT_EQ(value(prev), 1.0);
  fs::remove(file + ".tmp");
  // A failure while the arrays are written (fill throws) also leaves no .tmp.
  try
    {
      floe::simulation::write_checkpoint_file(file, [](floe::particles::StateWriter &) {
        throw std::runtime_error("disk full");
      });
    }
  catch (const std::runtime_error &)
    {}
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  EXPECT_EQ(value(file), 2.0);
}
