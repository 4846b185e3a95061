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
    /// The varied entry ("Specimen/Particle diameter"), or several joined by
    /// '&' that change together ("Specimen/Size & Specimen/Position").
    std::string entry;
    std::vector<std::string> values;   ///< its values (parts joined by '&'), one run each
    std::string directory;             ///< where the runs and the table go
    int threads = -1;
    /// Replicas: every value is run once per seed of the sheet's packing
    /// (Specimen/Packing seed, or Grain seed for HCP grains), and the table
    /// of means gives each value's mean, deviation and standard error and
    /// the change between consecutive values in standard errors. Empty: one
    /// run per value. With seeds and no values, the case itself is replicated.
    std::vector<unsigned> seeds;
  };

  /// Run the study; prints progress and the table, writes DIR/study.csv and
  /// DIR/study.md (with seeds also the table of means, DIR/study_means.csv).
  /// Returns the process exit code.
  int study_command(const StudyOptions &o, int argc, char **argv);
} // namespace floe::apps
