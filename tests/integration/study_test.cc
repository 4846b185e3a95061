// floe study --seeds (docs/validation.md, "The width of the random sheet
// with the water's inertia"): a field case replicated over its packing's
// seed. The binary runs as a user runs it, in a child process, on a 1.2 m
// square random sheet driven into the JZ20-2 cone for 40 ms, so that each
// replica carries a load. Each seed must build its own packing, and the
// table of means must hold the runs' mean and sample deviation (for two
// runs a and b: (a + b) / 2 and |a - b| / sqrt 2). A lattice without a seed
// and bad seed lists are refused before anything runs. A study that stops
// keeps the rows of the runs it finished.
#include "floe_process.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace
{
  namespace fs = std::filesystem;
  using floe::test::read_text;
  using floe::test::run_floe;
  using floe::test::spawn_floe;

  const std::string source_dir = FLOE_SOURCE_DIR;
  const std::string cone_case  = source_dir + "/cases/jz20-2-cone/case.prm";

  struct TempDir
  {
    fs::path path;
    explicit TempDir(const std::string &tag)
      : path(fs::temp_directory_path() / ("floe-" + tag + "-" + std::to_string(::getpid())))
    {
      fs::remove_all(path);
      fs::create_directories(path);
    }
    ~TempDir()
    {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };


  /// A CSV file as rows of named fields (no quoted commas in these files'
  /// numbers; the quoted value column is kept with its quotes stripped).
  std::vector<std::map<std::string, std::string>> read_csv(const fs::path &file)
  {
    std::ifstream in(file);
    std::string   line;
    std::vector<std::string> names;
    std::vector<std::map<std::string, std::string>> rows;
    auto split = [](const std::string &l) {
      std::vector<std::string> f;
      std::string              cur;
      bool                     quoted = false;
      for (char ch : l)
        if (ch == '"')
          quoted = !quoted;
        else if (ch == ',' && !quoted)
          f.push_back(cur), cur.clear();
        else
          cur += ch;
      f.push_back(cur);
      return f;
    };
    if (std::getline(in, line))
      names = split(line);
    while (std::getline(in, line))
      {
        const auto f = split(line);
        std::map<std::string, std::string> row;
        for (std::size_t k = 0; k < names.size() && k < f.size(); ++k)
          row[names[k]] = f[k];
        rows.push_back(row);
      }
    return rows;
  }

  /// The small random sheet meeting the cone: its front 1 cm from the
  /// cone's waterline as in the case, pushed at 1 m/s after a 5 ms ramp.
  std::vector<std::string> small_sheet(const std::string &lattice)
  {
    // A packing fraction of 0.5: a box this small cannot hold the field
    // sheets' 0.55 against its walls.
    return {"--set", "Specimen/Lattice=" + lattice, "--set", "Ice/Calibration=none",
            "--set", "Specimen/Packing fraction=0.5",
            "--set", "Specimen/Size=1.2, 1.2, 0.1986", "--set",
            "Specimen/Position=-2.813, -0.6, 15.35", "--set", "Loading/Pusher velocity=1, 0, 0",
            "--set", "Loading/Pusher ramp time=0.005", "--set", "Time/End time=0.04",
            "--set", "Output/Snapshot interval=0", "--set", "Field reference/Hold time=0.005",
            "--threads", "1"};
  }
} // namespace

TEST(StudyReplicas, EachSeedBuildsItsOwnPackingAndTheMeansAreTheRuns)
{
  TempDir dir("study-seeds");
  std::vector<std::string> args = {"study", cone_case, "--seeds", "1,2", "--out",
                                   (dir.path / "study").string()};
  for (const auto &a : small_sheet("random"))
    args.push_back(a);
  const int rc = run_floe(args, dir.path / "study.log", dir.path);
  ASSERT_EQ(rc, 0) << read_text(dir.path / "study.log");
  const auto runs = read_csv(dir.path / "study" / "study.csv");
  ASSERT_EQ(runs.size(), 2u) << read_text(dir.path / "study" / "study.md");
  EXPECT_EQ(runs[0].at("seed"), "1");
  EXPECT_EQ(runs[1].at("seed"), "2");
  EXPECT_TRUE(fs::exists(dir.path / "study" / "case-seed1" / "series.h5"));
  EXPECT_TRUE(fs::exists(dir.path / "study" / "case-seed2" / "series.h5"));
  // Both sheets loaded the cone, and two packings of the same box meet it
  // with different spheres, so their maxima differ (the same seed twice
  // repeats a run bit for bit: tests/stability/determinism_test.cc).
  const double a = std::stod(runs[0].at("max_load_N")), b = std::stod(runs[1].at("max_load_N"));
  EXPECT_GT(a, 0);
  EXPECT_GT(b, 0);
  EXPECT_NE(a, b);
  const auto means = read_csv(dir.path / "study" / "study_means.csv");
  ASSERT_EQ(means.size(), 1u);
  EXPECT_EQ(means[0].at("runs"), "2");
  EXPECT_NEAR(std::stod(means[0].at("max_mean_N")), (a + b) / 2, 1e-6 * (a + b));
  EXPECT_NEAR(std::stod(means[0].at("max_sd_N")), std::abs(a - b) / std::sqrt(2.0),
              1e-6 * (a + b));
  EXPECT_NEAR(std::stod(means[0].at("max_se_N")), std::abs(a - b) / 2, 1e-6 * (a + b));
}

TEST(StudyReplicas, LatticeWithoutASeedAndBadSeedListsAreRefusedBeforeAnyRun)
{
  TempDir dir("study-refused");
  struct Refusal
  {
    std::string seeds, lattice, named;
  };
  for (const Refusal &r : {Refusal{"1,2", "hcp", "Specimen/Lattice"},
                           Refusal{"0,1", "random", "positive integers"},
                           Refusal{"1,x", "random", "positive integers"},
                           Refusal{"2,2", "random", "given twice"}})
    {
      const fs::path out = dir.path / ("out-" + r.lattice + "-" + std::to_string(r.seeds.size()) +
                                       r.named.substr(0, 3));
      std::vector<std::string> args = {"study", cone_case, "--seeds", r.seeds, "--out",
                                       out.string()};
      for (const auto &a : small_sheet(r.lattice))
        args.push_back(a);
      const fs::path log = dir.path / "refused.log";
      EXPECT_NE(run_floe(args, log, dir.path), 0) << r.seeds << " on " << r.lattice;
      const std::string text = read_text(log);
      EXPECT_NE(text.find(r.named), std::string::npos) << text;
      if (r.lattice == "hcp")
        {
          EXPECT_NE(text.find("case.prm"), std::string::npos) << text;
        }
      // Nothing ran: no run's folder and no table.
      EXPECT_FALSE(fs::exists(out / "case-seed1")) << text;
      EXPECT_FALSE(fs::exists(out / "study.csv")) << text;
    }
}

// A study keeps the rows of the runs it finished: its tables are written
// after every run. Here the second replica cannot create its directory (a
// file stands in its place), so the study stops there with an input error
// naming Output/Directory; the first replica's row must be in study.csv and
// study.md must say that it holds one of two planned runs.
TEST(StudyReplicas, AStudyThatStopsKeepsTheRowsOfItsFinishedRuns)
{
  TempDir dir("study-stopped");
  fs::create_directories(dir.path / "study");
  std::ofstream(dir.path / "study" / "case-seed2") << "not a directory\n";
  std::vector<std::string> args = {"study", cone_case, "--seeds", "1,2", "--out",
                                   (dir.path / "study").string()};
  for (const auto &a : small_sheet("random"))
    args.push_back(a);
  const int rc = run_floe(args, dir.path / "study.log", dir.path);
  const std::string log = read_text(dir.path / "study.log");
  EXPECT_NE(rc, 0) << log;
  EXPECT_NE(log.find("case-seed2' exists and is not a directory"), std::string::npos) << log;
  EXPECT_NE(log.find("Output/Directory"), std::string::npos) << log;
  const auto runs = read_csv(dir.path / "study" / "study.csv");
  ASSERT_EQ(runs.size(), 1u) << log;
  EXPECT_EQ(runs[0].at("seed"), "1");
  EXPECT_GT(std::stod(runs[0].at("max_load_N")), 0);
  const std::string md = read_text(dir.path / "study" / "study.md");
  EXPECT_NE(md.find("holds 1 of the study's 2 planned runs"), std::string::npos) << md;
  EXPECT_EQ(read_csv(dir.path / "study" / "study_means.csv").size(), 1u);
}

// Two values, two packings each: study.md tests the values' maxima against
// each other. The test recomputes Welch's t from study.csv's maxima by the
// textbook formula, (mean_b - mean_a) / sqrt(s_a^2/2 + s_b^2/2), and with
// two runs per value the analysis of variance's F is that t squared (equal
// sizes: the pooled and Welch standard errors agree).
TEST(StudyReplicas, TwoValuesAreTestedAgainstEachOther)
{
  TempDir dir("study-tests");
  std::vector<std::string> args = {"study", cone_case, "--seeds", "1,2", "--vary",
                                   "Loading/Pusher velocity=1, 0, 0; 1.5, 0, 0", "--out",
                                   (dir.path / "study").string()};
  for (const auto &a : small_sheet("random"))
    args.push_back(a);
  ASSERT_EQ(run_floe(args, dir.path / "study.log", dir.path), 0)
    << read_text(dir.path / "study.log");
  const auto runs = read_csv(dir.path / "study" / "study.csv");
  ASSERT_EQ(runs.size(), 4u);
  std::map<std::string, std::vector<double>> maxima;
  for (const auto &r : runs)
    maxima[r.at("value")].push_back(std::stod(r.at("max_load_N")));
  ASSERT_EQ(maxima.size(), 2u);
  auto mean_var = [](const std::vector<double> &x) {
    const double m = (x[0] + x[1]) / 2;
    return std::make_pair(m, (x[0] - m) * (x[0] - m) + (x[1] - m) * (x[1] - m));
  };
  const auto [ma, va] = mean_var(maxima.at("1, 0, 0"));
  const auto [mb, vb] = mean_var(maxima.at("1.5, 0, 0"));
  const double t = (mb - ma) / std::sqrt(va / 2 + vb / 2);
  const std::string md = read_text(dir.path / "study" / "study.md");
  const auto welch = md.find("Welch's t = ");
  ASSERT_NE(welch, std::string::npos) << md;
  EXPECT_NEAR(std::stod(md.substr(welch + 12)), t, 0.005 + 1e-9 * std::abs(t)) << md;
  const auto f = md.find("F = ");
  ASSERT_NE(f, std::string::npos) << md;
  EXPECT_NEAR(std::stod(md.substr(f + 4)), t * t, 0.0005 + 1e-6 * t * t) << md;
  EXPECT_NE(md.find("on (1, 2) degrees of freedom"), std::string::npos) << md;
}
