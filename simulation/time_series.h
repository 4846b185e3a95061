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
    /// Continue file after a restart: open it, find these columns and cut
    /// every series to n_rows rows and the bond breaks to n_breaks, which
    /// drops what a killed run wrote past its last checkpoint.
    void resume(const std::string &file, const std::vector<std::string> &columns,
                std::size_t n_rows, std::size_t n_breaks);
    /// Why file cannot be resumed at (n_rows, n_breaks), or "" if it can:
    /// it must open and hold at least that many rows and breaks.
    static std::string why_not_resumable(const std::string &file, std::size_t n_rows,
                                         std::size_t n_breaks);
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

    std::size_t n_breaks() const { return n_breaks_ + break_buffer_.size(); }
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
