// HDF5 time series (h5py-readable): one extendable 1-D dataset per column
// under /series, bond breaks under /bond_breaks. Rows are buffered and
// appended in blocks so the step loop never touches the file.
#pragma once

#include "particles/bond_list.h"

#include <string>
#include <vector>

namespace floe::simulation
{
  class TimeSeriesWriter
  {
  public:
    TimeSeriesWriter() = default;
    ~TimeSeriesWriter();
    TimeSeriesWriter(const TimeSeriesWriter &) = delete;
    TimeSeriesWriter &operator=(const TimeSeriesWriter &) = delete;

    /// Create (truncate) the file with these column names and units.
    void open(const std::string &file, const std::vector<std::string> &columns,
              const std::vector<std::string> &units);
    void append(const std::vector<double> &row);
    /// Append bond failures [from, events.size()) of the log.
    void append_breaks(const std::vector<particles::BreakEvent> &events, std::size_t from);
    /// Write buffered rows and flush the file to disk.
    void flush();
    void close();
    /// Write a string attribute at the root (case file, version, ...).
    void set_attribute(const std::string &name, const std::string &value);
    /// Write a 1-D array at /group/name (e.g. the final particle state).
    void write_array(const std::string &group, const std::string &name,
                     const std::vector<double> &values);
    /// Write a named scalar result at the root (E_c, sigma_c, ...).
    void set_result(const std::string &name, double value);

    std::size_t n_rows() const { return n_written_ + buffer_.size() / std::max<std::size_t>(1, columns_.size()); }

  private:
    long long file_ = -1, series_group_ = -1, breaks_group_ = -1;
    std::vector<std::string> columns_;
    std::vector<long long>   datasets_;
    std::vector<double>      buffer_;
    std::size_t              n_written_ = 0, n_breaks_ = 0;
    std::vector<particles::BreakEvent> break_buffer_;
    void flush_breaks();
  };
} // namespace floe::simulation
