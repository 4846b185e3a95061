// Read a finished run's series.h5 back (the file simulation/time_series
// writes: one 1-D dataset per column under /series, string attributes at the
// root), so a run can be analysed after it ended or after a restart.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace floe::analysis
{
  class SeriesFile
  {
  public:
    /// Open and read every column of `file`; throws std::runtime_error
    /// naming the file when it cannot be read.
    explicit SeriesFile(const std::string &file);

    bool has(const std::string &column) const { return columns_.count(column) > 0; }
    /// The column's values; throws std::runtime_error naming file and column.
    const std::vector<double> &column(const std::string &name) const;
    /// Every column name, sorted.
    std::vector<std::string> names() const;
    /// A root string attribute ("case", ...), empty if absent.
    std::string attribute(const std::string &name) const;

  private:
    std::string file_;
    std::map<std::string, std::vector<double>> columns_;
    std::map<std::string, std::string> attributes_;
  };
} // namespace floe::analysis
