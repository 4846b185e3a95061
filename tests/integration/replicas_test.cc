// floe replicas (docs/validation.md, "The width test's runs"): the binary
// as a user runs it, on groups given as run directories (their
// ice_load_analysis.json) and as numbers in kN. Checked against closed
// forms: two runs per group with the same spread give Welch's test exactly
// 2 degrees of freedom, where the two-sided p is 1 - |t| / sqrt(2 + t^2),
// and with two groups of equal size the analysis of variance's F is t^2 on
// (1, 2) degrees of freedom with the same p. Bad items are refused with
// one message naming them, and nothing is written.
#include "floe_process.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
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


  /// A run directory as floe analyse leaves it, as far as floe replicas reads it.
  fs::path fake_run(const fs::path &root, const std::string &name, double max_N, double held_N)
  {
    const fs::path d = root / name;
    fs::create_directories(d);
    std::ofstream(d / "ice_load_analysis.json")
      << "{\"case\": \"cases/jz20-2-cone/case.prm\", \"max_load_N\": " << max_N
      << ", \"held_max_N\": " << held_N << ", \"monitors\": {}}\n";
    return d;
  }
} // namespace

TEST(Replicas, GroupsFromRunsAndNumbersGiveTheClosedFormTests)
{
  TempDir t("replicas");
  // Group "a": two runs of 100 and 102 kN; group "b": the numbers 103, 105.
  // Means 101 and 104, each se 1: t = 3 / sqrt 2 = 2.12 on 2 dof, p 0.168.
  const auto r1 = fake_run(t.path, "run1", 100e3, 90e3), r2 = fake_run(t.path, "run2", 102e3, 94e3);
  const fs::path out = t.path / "replicas.md";
  ASSERT_EQ(run_floe({"replicas", "--group", "a", r1.string(), r2.string(), "--group", "b",
                      "103,105", "--band", "101.5,110", "--out", out.string()},
                     t.path / "log", t.path),
            0)
    << read_text(t.path / "log");
  const std::string md = read_text(out);
  EXPECT_EQ(md, read_text(t.path / "log")) << "stdout and --out differ";
  const double tt = 3 / std::sqrt(2.0), p = 1 - tt / std::sqrt(2 + tt * tt);
  char         p_text[16];
  std::snprintf(p_text, sizeof p_text, "%.3f", p);
  EXPECT_NE(md.find("| a | 2 | 101.00 | 1.41 | 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 2 | 104.00 | 1.41 | 1.00 |"), std::string::npos) << md;
  // 95% interval on 1 dof: t = 12.706 (every table), 101 -/+ 12.71.
  EXPECT_NE(md.find("88.29–113.71 (t 12.706)"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | b | +3.00 | +3.0% | 1.41 | +2.12 | 2.0 | " + std::string(p_text) + " |"),
            std::string::npos)
    << md << "\nexpected p " << p_text;
  // Two groups of equal size and spread: F = t^2 = 4.5 on (1, 2), same p.
  EXPECT_NE(md.find("F = 4.500 on (1, 2) degrees of freedom, p = " + std::string(p_text)),
            std::string::npos)
    << md;
  // The band 101.5..110 holds 102 of group a and both of b.
  EXPECT_NE(md.find("1 of 2; mean outside"), std::string::npos) << md;
  EXPECT_NE(md.find("2 of 2; mean inside"), std::string::npos) << md;

  // --quantity held reads held_max_N: 90 and 94 kN.
  ASSERT_EQ(run_floe({"replicas", "--group", "a", r1.string(), r2.string(), "--quantity", "held"},
                     t.path / "log2", t.path),
            0);
  EXPECT_NE(read_text(t.path / "log2").find("| a | 2 | 92.00 | 2.83 | 2.00 |"), std::string::npos)
    << read_text(t.path / "log2");
}

TEST(Replicas, BadItemsAreNamedAndNothingIsWritten)
{
  TempDir        t("replicas-bad");
  const fs::path out = t.path / "replicas.md";
  const auto     r1  = fake_run(t.path, "run1", 100e3, 90e3);
  // A directory without the analysis: named, with the command that writes it.
  fs::create_directories(t.path / "unfinished");
  EXPECT_EQ(run_floe({"replicas", "--group", "a", r1.string(), (t.path / "unfinished").string(),
                      "--out", out.string()},
                     t.path / "log", t.path),
            2);
  const std::string log = read_text(t.path / "log");
  EXPECT_NE(log.find("unfinished/ice_load_analysis.json does not exist"), std::string::npos) << log;
  EXPECT_NE(log.find("floe analyse"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  // An analysis without the asked number.
  fs::create_directories(t.path / "old");
  std::ofstream(t.path / "old" / "ice_load_analysis.json") << "{\"max_load_N\": 1e5}\n";
  EXPECT_EQ(run_floe({"replicas", "--group", "a", (t.path / "old").string(), "--quantity", "held"},
                     t.path / "log2", t.path),
            2);
  EXPECT_NE(read_text(t.path / "log2").find("no number 'held_max_N'"), std::string::npos)
    << read_text(t.path / "log2");
  // Numbers before any group, a bad band, an unknown quantity.
  EXPECT_EQ(run_floe({"replicas", "1,2"}, t.path / "log3", t.path), 2);
  EXPECT_NE(read_text(t.path / "log3").find("comes before any --group"), std::string::npos);
  EXPECT_EQ(run_floe({"replicas", "--group", "a", "1,2", "--band", "5,1"}, t.path / "log4", t.path),
            2);
  EXPECT_NE(read_text(t.path / "log4").find("LO < HI"), std::string::npos);
  EXPECT_EQ(run_floe({"replicas", "--group", "a", "1,2", "--quantity", "period"}, t.path / "log5",
                     t.path),
            2);
  EXPECT_NE(read_text(t.path / "log5").find("max, held or mean-peak"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}
