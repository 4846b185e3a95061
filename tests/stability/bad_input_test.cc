// Bad input (issue "Hard cases stay numerically stable"): a table of
// malformed case files. Each is a valid case with one entry spoiled, written
// to a file of its own; each must stop before the run with one InputError
// whose message names that file and the entry, and must leave what an
// earlier run wrote in the output folder untouched.
#include "simulation/checkpoint.h"
#include "simulation/input_error.h"
#include "simulation/parameters.h"
#include "simulation/simulation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
  namespace fs = std::filesystem;
  using floe::simulation::InputError;

  struct BadInput
  {
    const char *what;    ///< the mistake
    const char *base;    ///< case it starts from (under cases/)
    const char *entry;   ///< Section/Entry or Section/Sub/Entry spoiled
    const char *value;   ///< the bad value
    const char *named = nullptr; ///< the name the message must hold (default: the entry's)
    bool restart = false;        ///< floe run --restart: the case continues a checkpoint
  };

  // Entries the issue names: unknown entry, wrong sign, out of range, missing
  // mesh, mesh without the named group, particles inside the structure, an
  // effect without its parameters, a truncated checkpoint.
  const std::vector<BadInput> table = {
    {"unknown entry", "lab-uniaxial", "Particles/Colour", "red"},
    {"unknown subsection", "lab-uniaxial", "Paint/Colour", "red", "Paint"},
    {"negative damping", "lab-uniaxial", "Particles/Normal damping", "-3"},
    {"negative diameter", "lab-uniaxial", "Specimen/Particle diameter", "-0.02"},
    {"a word for a number", "lab-uniaxial", "Particles/DEM density", "heavy"},
    {"Poisson's ratio 0.5", "lab-uniaxial", "Particles/Poisson's ratio", "0.5"},
    {"moment contribution above 1", "lab-uniaxial", "Bonds/Moment contribution", "2"},
    {"unknown failure criterion", "lab-uniaxial", "Bonds/Failure criterion", "magic"},
    {"zero loading speed", "lab-uniaxial", "Loading/Speed", "0"},
    {"zero safety factor", "lab-uniaxial", "Time/Safety factor", "0"},
    {"time step above the critical one", "lab-uniaxial", "Time/Time step", "1"},
    {"zero series interval", "lab-uniaxial", "Output/Series interval", "0"},
    {"unknown effect", "lab-uniaxial", "Scene/Effects", "bonds, magic"},
    {"unknown test", "lab-uniaxial", "Scene/Test", "tension"},
    {"span longer than the beam", "lab-bending", "Loading/Span", "2"},
    {"zero wall stiffness", "lab-bending", "Walls/Stiffness factor", "0"},
    {"zero water-wall stiffness", "lab-bending", "Walls/Water stiffness factor", "0"},
    {"water-wall stiffness past the stable step", "lab-bending", "Walls/Water stiffness factor", "100"},
    {"floating without water", "block-on-cantilever", "Specimen/Float", "true"},
    {"plate added mass without water", "block-on-cantilever", "Water/Plate added mass", "true"},
    {"zero coupling substeps", "block-on-cantilever", "Coupling/Substeps", "0"},
    {"missing mesh", "block-on-cantilever", "Structure/Mesh/File", "no-such-mesh.geo"},
    {"mesh without the named group", "block-on-cantilever", "Structure/Mesh/Contact groups", "deck"},
    {"negative steel modulus", "block-on-cantilever", "Structure/Material/Young's modulus", "-210e9"},
    {"Poisson's ratio of steel 0.6", "block-on-cantilever", "Structure/Material/Poisson's ratio", "0.6"},
    {"ice inside the structure", "block-on-cantilever", "Specimen/Position", "1.86, 0.02, 0.058"},
    {"hydrostatic water without gravity", "floating-block", "Scene/Effects", "bonds, hydrostatic water"},
    {"ice thickness between two layer counts", "floating-block", "Ice/Thickness", "0.075"},
    {"ISO reference without the structure's width", "floating-block", "Field reference/ISO 19906", "cone",
     "Waterline diameter"},
    {"unknown calibration method", "floating-block", "Ice/Calibration", "guess"},
    {"ice thickness in a lab test", "lab-uniaxial", "Ice/Thickness", "0.1"},
    {"driver band without its depth", "jz20-2-cone", "Loading/Driver", "band", "Loading/Band depth"},
    {"pusher without walls", "jz20-2-cone", "Scene/Effects",
     "bonds, contact, gravity, hydrostatic water, structure"},
    {"rubble clearing in a lab test", "lab-uniaxial", "Loading/Rubble clearing", "near structure"},
    {"rubble clearing without a structure", "floating-block", "Loading/Rubble clearing",
     "near structure"},
    {"zero clearing reach", "block-on-cantilever", "Loading/Clearing reach", "0"},
    // Written by the test below: a checkpoint cut to half its length.
    {"truncated checkpoint", "lab-uniaxial", "Checkpoint/File", "truncated-checkpoint.h5", nullptr, true},
  };

  /// The case text with `set Entry = value` appended in its subsections
  /// (a later set wins in a deal.II parameter file).
  std::string spoiled(const std::string &text, const std::string &path, const std::string &value)
  {
    std::vector<std::string> parts;
    std::stringstream        ss(path);
    for (std::string p; std::getline(ss, p, '/');)
      parts.push_back(p);
    std::ostringstream o;
    o << text << "\n";
    for (std::size_t k = 0; k + 1 < parts.size(); ++k)
      o << "subsection " << parts[k] << "\n";
    o << "  set " << parts.back() << " = " << value << "\n";
    for (std::size_t k = 0; k + 1 < parts.size(); ++k)
      o << "end\n";
    return o.str();
  }
} // namespace

TEST(BadInput, EveryMalformedCaseStopsWithFileAndEntryAndKeepsEarlierResults)
{
  const fs::path dir = fs::temp_directory_path() / ("floe-bad-input-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "output");
  // What an earlier run left in the output folder.
  const std::string earlier = "results of an earlier run\n";
  std::ofstream(dir / "output" / "series.h5") << earlier;
  {
    // A checkpoint (of any content) truncated as a full disk or a killed
    // copy leaves it.
    const std::string ck = (dir / "output" / "truncated-checkpoint.h5").string();
    floe::simulation::write_checkpoint_file(ck, [](floe::particles::StateWriter &w) {
      w.put("particles/position", std::vector<floe::particles::Vec3>(5000));
    });
    fs::resize_file(ck, fs::file_size(ck) / 2);
  }
  ASSERT_GE(table.size(), 20u);
  for (const BadInput &b : table)
    {
      const fs::path case_dir = fs::path(FLOE_SOURCE_DIR) / "cases" / b.base;
      std::ifstream  in(case_dir / "case.prm");
      std::stringstream text;
      text << in.rdbuf();
      // In a folder of its own; a structure case's mesh path made absolute
      // first (the spoiled entry comes after it and wins).
      std::string base = text.str();
      if (base.find("subsection Structure") != std::string::npos)
        base += "\nsubsection Structure\n  subsection Mesh\n    set File = " +
                (fs::path(FLOE_SOURCE_DIR) / "meshes" / "cantilever.geo").string() + "\n  end\nend\n";
      const fs::path file = dir / (std::string(b.base) + "-bad.prm");
      std::ofstream(file) << spoiled(base, b.entry, b.value)
                          << "subsection Output\n  set Directory = " << (dir / "output").string()
                          << "\n  set Progress = false\nend\n";
      std::string message;
      try
        {
          auto c = floe::simulation::read_case(file.string());
          c.structure.mesh_directory = (dir / "meshes").string();
          std::ostringstream info;
          floe::simulation::Simulation sim(c, info);
          sim.setup();
          if (b.restart)
            sim.restore_checkpoint();
        }
      catch (const InputError &e)
        {
          message = e.what();
        }
      catch (const std::exception &e)
        {
          message = std::string("NOT an InputError: ") + e.what();
        }
      fs::remove(file);
      SCOPED_TRACE(std::string(b.what) + " (" + b.entry + " = " + b.value + ")");
      ASSERT_FALSE(message.empty()) << "accepted";
      EXPECT_EQ(message.rfind("NOT an InputError", 0), std::string::npos) << message;
      EXPECT_NE(message.find(file.string()), std::string::npos) << "file not named: " << message;
      // the entry's own name (the last part of its path) appears in the message
      const std::string path = b.entry,
                        name = b.named ? b.named : path.substr(path.rfind('/') + 1);
      EXPECT_NE(message.find(name), std::string::npos) << "entry not named: " << message;
      if (std::getenv("FLOE_TEST_VERBOSE"))
        std::printf("  [floe] %-34s %s\n", b.what, message.substr(0, message.find('\n')).c_str());
      std::ifstream kept(dir / "output" / "series.h5");
      std::stringstream k;
      k << kept.rdbuf();
      EXPECT_EQ(k.str(), earlier) << "the earlier result was touched";
    }
  fs::remove_all(dir);
}
