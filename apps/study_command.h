// floe study: what accuracy costs in time (paper Tables 5-6). Runs one field
// case at several particle diameters (each recalibrated through subsection
// Ice, as Table 5 does) or several values of any entry (the water model,
// the structure model, the sheet width), and writes one table: the run's
// size and cost beside its maximum load, period and their errors against
// the measurement.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace floe::apps
{
  struct StudyOptions
  {
    std::string file;                                          ///< the case
    std::vector<std::pair<std::string, std::string>> overrides; ///< --set, every run
    std::string entry;                 ///< the varied entry ("Specimen/Particle diameter")
    std::vector<std::string> values;   ///< its values, one run each
    std::string directory;             ///< where the runs and the table go
    int threads = -1;
  };

  /// Run the study; prints progress and the table, writes DIR/study.csv and
  /// DIR/study.md. Returns the process exit code.
  int study_command(const StudyOptions &o, int argc, char **argv);
} // namespace floe::apps
