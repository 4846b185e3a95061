// Bad input stops with one clear simulation::InputError naming the file
// (and the entry where there is one), never a crash or a silent default
// (DESIGN.md, engineering rules): malformed .prm files written here to a
// temporary folder, bad --set overrides, and a time step above the
// critical one.
#include "simulation/input_error.h"
#include "simulation/parameters.h"
#include "simulation/simulation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <unistd.h>

namespace
{
  namespace fs = std::filesystem;
  using floe::simulation::InputError;
  using floe::simulation::read_case;
  using Overrides = std::vector<std::pair<std::string, std::string>>;

  const std::string uniaxial_case = std::string(FLOE_SOURCE_DIR) + "/cases/lab-uniaxial/case.prm";

  /// A private temporary folder, removed at the end of the test.
  class TempDir
  {
  public:
    TempDir()
    {
      static int counter = 0;
      path_ = fs::temp_directory_path() /
              ("floe-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
      fs::create_directories(path_);
    }
    ~TempDir()
    {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
    std::string write(const std::string &name, const std::string &text) const
    {
      const fs::path f = path_ / name;
      std::ofstream(f) << text;
      return f.string();
    }
    std::string path() const { return path_.string(); }

  private:
    fs::path path_;
  };

  /// A small valid case; `extra` goes into the Specimen subsection.
  std::string case_text(const std::string &specimen_extra = "",
                        const std::string &particles_extra = "",
                        const std::string &effects = "bonds, contact, walls")
  {
    return "subsection Scene\n  set Effects = " + effects +
           "\n  set Test = uniaxial compression\nend\n"
           "subsection Specimen\n  set Size = 0.2, 0.2, 0.5\n  set Particle diameter = 0.04\n" +
           specimen_extra + "end\nsubsection Particles\n  set Normal damping = 0.7\n" +
           particles_extra + "end\n";
  }

  /// Run f, expect an InputError, and return it.
  template <class F>
  InputError expect_input_error(F &&f)
  {
    try
      {
        f();
      }
    catch (const InputError &e)
      {
        if (std::getenv("FLOE_TEST_VERBOSE"))
          std::printf("  [floe] InputError: %s\n", e.what());
        return e;
      }
    catch (const std::exception &e)
      {
        ADD_FAILURE() << "expected an InputError, got: " << e.what();
        return InputError("", "", "");
      }
    ADD_FAILURE() << "expected an InputError, nothing was thrown";
    return InputError("", "", "");
  }

  bool contains(const std::string &s, const std::string &part)
  {
    return s.find(part) != std::string::npos;
  }

  TEST(InputErrors, ValidSmallCaseReads)
  {
    TempDir dir;
    const std::string f = dir.write("ok.prm", case_text());
    const auto c = read_case(f);
    EXPECT_EQ(c.file, f);
    EXPECT_DOUBLE_EQ(c.diameter, 0.04);
  }

  TEST(InputErrors, UnknownEntryNamesFileAndEntry)
  {
    TempDir dir;
    const std::string f = dir.write("typo.prm", case_text("  set Particle diametre = 0.02\n"));
    const InputError e = expect_input_error([&] { read_case(f); });
    EXPECT_EQ(e.file(), f);
    EXPECT_TRUE(contains(e.what(), f)) << e.what();
    EXPECT_TRUE(contains(e.what(), "Particle diametre")) << e.what();
  }

  TEST(InputErrors, UnknownSubsectionNamesFile)
  {
    TempDir dir;
    const std::string f =
      dir.write("section.prm", case_text() + "subsection Spesimen\n  set Size = 1, 1, 1\nend\n");
    const InputError e = expect_input_error([&] { read_case(f); });
    EXPECT_TRUE(contains(e.what(), f)) << e.what();
  }

  TEST(InputErrors, BadValueNamesFileAndEntry)
  {
    TempDir dir;
    // Not a number.
    {
      const std::string f = dir.write("nan.prm", case_text("", "  set Friction = lots\n"));
      const InputError e = expect_input_error([&] { read_case(f); });
      EXPECT_TRUE(contains(e.what(), f)) << e.what();
      EXPECT_TRUE(contains(e.what(), "Friction")) << e.what();
    }
    // Outside its range: a damping ratio above critical (Double(0, 1)).
    {
      const std::string f = dir.write("range.prm", case_text("", "  set Tangential damping = 1.5\n"));
      const InputError e = expect_input_error([&] { read_case(f); });
      EXPECT_TRUE(contains(e.what(), f)) << e.what();
      EXPECT_TRUE(contains(e.what(), "Tangential damping")) << e.what();
    }
    // A list of the wrong length.
    {
      const std::string f = dir.write("list.prm", "subsection Specimen\n  set Size = 0.2, 0.2\nend\n");
      const InputError e = expect_input_error([&] { read_case(f); });
      EXPECT_TRUE(contains(e.what(), f)) << e.what();
      EXPECT_TRUE(contains(e.what(), "Size")) << e.what();
    }
  }

  TEST(InputErrors, OutputDirectoryBlockedByAFileIsNamedBeforeTheRun)
  {
    TempDir dir;
    const std::string f = dir.write("ok.prm", case_text());
    const std::string blocker = dir.write("results", "a file, not a directory\n");
    // The directory itself, or one of its parents, is a file.
    for (const std::string &out : {blocker, blocker + "/run-1"})
      {
        const InputError e =
          expect_input_error([&] { read_case(f, Overrides{{"Output/Directory", out}}); });
        EXPECT_TRUE(contains(e.what(), "Output/Directory")) << e.what();
        EXPECT_TRUE(contains(e.what(), "'" + blocker + "' exists and is not a directory"))
          << e.what();
      }
    // A directory that does not exist yet, under one that does, is fine:
    // the run creates it.
    EXPECT_NO_THROW(read_case(f, Overrides{{"Output/Directory", dir.path() + "/new/run-1"}}));
    // The file is left as it was.
    std::ifstream in(blocker);
    std::string   line;
    std::getline(in, line);
    EXPECT_EQ(line, "a file, not a directory");
  }

  TEST(InputErrors, PhysicallyInconsistentValuesNameFileAndEntry)
  {
    TempDir dir;
    {
      // A side shorter than one particle.
      const std::string f = dir.write("small.prm", "subsection Specimen\n  set Size = 0.01, 0.2, 0.5\n"
                                                   "  set Particle diameter = 0.02\nend\n");
      const InputError e = expect_input_error([&] { read_case(f); });
      EXPECT_EQ(e.file(), f);
      EXPECT_EQ(e.entry(), "Specimen/Size");
      EXPECT_TRUE(contains(e.what(), f)) << e.what();
    }
    {
      // A lab test without the walls that load it.
      const std::string f = dir.write("nowalls.prm", case_text("", "", "bonds, contact"));
      const InputError e = expect_input_error([&] { read_case(f); });
      EXPECT_EQ(e.entry(), "Scene/Effects");
      EXPECT_TRUE(contains(e.what(), f)) << e.what();
    }
    {
      // A random packing with a calibration made on HCP specimens.
      const std::string cone = std::string(FLOE_SOURCE_DIR) + "/cases/jz20-2-cone/case.prm";
      const InputError e = expect_input_error(
        [&] { read_case(cone, {{"Specimen/Lattice", "random"}}); });
      EXPECT_EQ(e.file(), cone);
      EXPECT_EQ(e.entry(), "Ice/Calibration");
      EXPECT_TRUE(contains(e.what(), "calibrate_random_sheet")) << e.what();
    }
    {
      // A random packing too dense for its box stops at setup, naming the
      // case and the entry.
      const std::string tension = std::string(FLOE_SOURCE_DIR) + "/cases/lab-tension/case.prm";
      const floe::simulation::CaseParameters c =
        read_case(tension, {{"Specimen/Lattice", "random"}, {"Specimen/Packing fraction", "0.7"},
                            {"Specimen/Particle diameter", "0.05"}});
      const InputError e = expect_input_error([&] {
        std::ostringstream quiet;
        floe::simulation::Simulation sim(c, quiet);
        sim.setup();
      });
      EXPECT_EQ(e.file(), tension);
      EXPECT_EQ(e.entry(), "Specimen/Packing fraction");
    }
    {
      // A tension test whose grips leave no specimen between them, and one
      // whose grips hold less than the end's layer of spheres.
      const std::string tension = std::string(FLOE_SOURCE_DIR) + "/cases/lab-tension/case.prm";
      for (const char *depth : {"12", "0.3"})
        {
          const InputError e = expect_input_error(
            [&] { read_case(tension, {{"Loading/Grip depth", depth}}); });
          EXPECT_EQ(e.file(), tension);
          EXPECT_EQ(e.entry(), "Loading/Grip depth");
        }
    }
  }

  TEST(InputErrors, MissingFileAndBadOverride)
  {
    TempDir dir;
    const std::string missing = dir.path() + "/no-such-case.prm";
    const InputError e = expect_input_error([&] { read_case(missing); });
    EXPECT_TRUE(contains(e.what(), missing)) << e.what();

    const std::string f = dir.write("ok.prm", case_text());
    const InputError e2 =
      expect_input_error([&] { read_case(f, {{"Particles/Normal damping", "-3"}}); });
    EXPECT_TRUE(contains(e2.what(), "Particles/Normal damping")) << e2.what();
    const InputError e3 = expect_input_error([&] { read_case(f, {{"Particles/Colour", "red"}}); });
    EXPECT_TRUE(contains(e3.what(), "Particles/Colour")) << e3.what();
  }

  /// The coarse uniaxial specimen (528 particles) with a given time step.
  Overrides coarse(const std::string &time_step, const std::string &out)
  {
    return {{"Specimen/Particle diameter", "0.04"},
            {"Time/Time step", time_step},
            {"Output/Directory", out},
            {"Output/Progress", "false"}};
  }

  TEST(InputErrors, TimeStepAboveCriticalIsRefused)
  {
    TempDir dir;
    std::ostringstream info;
    // The critical step of this scene, from a run that chooses its own.
    double critical = 0.0;
    {
      floe::simulation::Simulation sim(read_case(uniaxial_case, coarse("0", dir.path())), info);
      sim.setup();
      critical = sim.report().critical.critical;
      EXPECT_LT(sim.report().time_step, critical);
    }
    ASSERT_GT(critical, 0.0);
    std::ostringstream crit_text;
    crit_text << std::setprecision(4) << critical;

    for (double factor : {1.01, 10.0})
      {
        std::ostringstream dt;
        dt << std::setprecision(17) << factor * critical;
        const auto c = read_case(uniaxial_case, coarse(dt.str(), dir.path()));
        floe::simulation::Simulation sim(c, info);
        const InputError e = expect_input_error([&] { sim.setup(); });
        EXPECT_EQ(e.entry(), "Time/Time step");
        EXPECT_EQ(e.file(), uniaxial_case);
        EXPECT_TRUE(contains(e.what(), "Time/Time step")) << e.what();
        EXPECT_TRUE(contains(e.what(), crit_text.str())) << e.what() << " lacks " << crit_text.str();
        EXPECT_TRUE(contains(e.what(), uniaxial_case)) << e.what();
      }
    // Just below the critical step is accepted as given.
    {
      std::ostringstream dt;
      dt << std::setprecision(17) << 0.99 * critical;
      floe::simulation::Simulation sim(read_case(uniaxial_case, coarse(dt.str(), dir.path())), info);
      EXPECT_NO_THROW(sim.setup());
      EXPECT_DOUBLE_EQ(sim.report().time_step, 0.99 * critical);
    }
  }

  // Water effects (issue 4): each inconsistency names its entry.
  TEST(InputErrors, WaterEffectsNameTheirEntry)
  {
    TempDir dir;
    {
      // 'sph' without an SPH part on the particles.
      const std::string f = dir.write("sph.prm", case_text("", "", "bonds, contact, walls, sph"));
      const InputError e = expect_input_error([&] { read_case(f); });
      EXPECT_EQ(e.entry(), "Particles/SPH density");
    }
    {
      // Two water models at once.
      const std::string f =
        dir.write("two.prm", case_text("", "", "bonds, walls, gravity, hydrostatic water, sph water"));
      const InputError e = expect_input_error([&] { read_case(f); });
      EXPECT_EQ(e.entry(), "Scene/Effects");
    }
    {
      // Buoyancy without gravity.
      const std::string f = dir.write("nog.prm", case_text("", "", "bonds, walls, hydrostatic water"));
      const InputError e = expect_input_error([&] { read_case(f); });
      EXPECT_EQ(e.entry(), "Scene/Effects");
    }
    {
      // SPH water with an empty block.
      const std::string f = dir.write("blk.prm", case_text("", "", "bonds, walls, gravity, sph water"));
      const InputError e = expect_input_error([&] { read_case(f); });
      EXPECT_EQ(e.entry(), "Water/Block upper");
    }
  }
} // namespace
