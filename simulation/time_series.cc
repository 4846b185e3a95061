#include "simulation/time_series.h"

#include "simulation/quiet_hdf5.h"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>

namespace floe::simulation
{
  namespace
  {
    hid_t make_extendable(hid_t group, const std::string &name, hid_t type)
    {
      hsize_t dims[1] = {0}, maxdims[1] = {H5S_UNLIMITED}, chunk[1] = {1024};
      hid_t   space = H5Screate_simple(1, dims, maxdims);
      hid_t   plist = H5Pcreate(H5P_DATASET_CREATE);
      H5Pset_chunk(plist, 1, chunk);
      hid_t ds = H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, plist, H5P_DEFAULT);
      H5Pclose(plist);
      H5Sclose(space);
      if (ds < 0)
        throw std::runtime_error("HDF5: cannot create dataset " + name);
      return ds;
    }

    void append_1d(hid_t ds, hid_t type, const void *data, hsize_t offset, hsize_t count)
    {
      hsize_t new_size[1] = {offset + count};
      H5Dset_extent(ds, new_size);
      hid_t   file_space = H5Dget_space(ds);
      hsize_t start[1] = {offset}, cnt[1] = {count};
      H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, cnt, nullptr);
      hid_t mem_space = H5Screate_simple(1, cnt, nullptr);
      H5Dwrite(ds, type, mem_space, file_space, H5P_DEFAULT, data);
      H5Sclose(mem_space);
      H5Sclose(file_space);
    }

    void string_attribute(hid_t obj, const std::string &name, const std::string &value)
    {
      hid_t type = H5Tcopy(H5T_C_S1);
      H5Tset_size(type, value.size() + 1);
      hid_t space = H5Screate(H5S_SCALAR);
      if (H5Aexists(obj, name.c_str()) > 0)
        H5Adelete(obj, name.c_str());
      hid_t attr = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
      H5Awrite(attr, type, value.c_str());
      H5Aclose(attr);
      H5Sclose(space);
      H5Tclose(type);
    }
  } // namespace

  TimeSeriesWriter::~TimeSeriesWriter() { close(); }

  void TimeSeriesWriter::open(const std::string &file,
                              const std::vector<std::string> &columns,
                              const std::vector<std::string> &units)
  {
    close();
    file_ = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0)
      throw std::runtime_error("cannot create HDF5 file " + file);
    series_group_ = H5Gcreate2(file_, "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    breaks_group_ = H5Gcreate2(file_, "bond_breaks", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    columns_ = columns;
    datasets_.clear();
    for (std::size_t c = 0; c < columns.size(); ++c)
      {
        hid_t ds = make_extendable(series_group_, columns[c], H5T_NATIVE_DOUBLE);
        if (c < units.size())
          string_attribute(ds, "unit", units[c]);
        datasets_.push_back(ds);
      }
    for (const char *name : {"time", "x", "y", "z", "sigma", "tau"})
      H5Dclose(make_extendable(breaks_group_, name, H5T_NATIVE_DOUBLE));
    for (const char *name : {"i", "j", "mode"})
      H5Dclose(make_extendable(breaks_group_, name, H5T_NATIVE_INT));
    string_attribute(breaks_group_, "mode", "1: tension, 2: shear");
    n_written_ = 0;
    n_breaks_  = 0;
    buffer_.clear();
  }

  namespace
  {
    /// Length of the 1-D dataset group/name, or -1 if it cannot be read.
    long long dataset_length(hid_t file, const std::string &path)
    {
      if (H5Lexists(file, path.substr(0, path.find('/')).c_str(), H5P_DEFAULT) <= 0 ||
          H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0)
        return -1;
      hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
      if (ds < 0)
        return -1;
      hid_t   space = H5Dget_space(ds);
      hsize_t dims[1] = {0};
      const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
      H5Sclose(space);
      H5Dclose(ds);
      return rank == 1 ? (long long)dims[0] : -1;
    }

    void cut_1d(hid_t ds, hsize_t n)
    {
      hsize_t size[1] = {n};
      if (H5Dset_extent(ds, size) < 0)
        throw std::runtime_error("HDF5: cannot cut a dataset back to the checkpoint's rows");
    }
  } // namespace

  std::string TimeSeriesWriter::why_not_resumable(const std::string &file, std::size_t n_rows,
                                                  std::size_t n_breaks)
  {
    QuietHdf5 quiet;
    hid_t     f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0)
      return "the time series " + file + " cannot be opened (missing or damaged)";
    const long long rows   = dataset_length(f, "series/time");
    const long long breaks = dataset_length(f, "bond_breaks/time");
    H5Fclose(f);
    if (rows < (long long)n_rows || breaks < (long long)n_breaks)
      return "the time series " + file + " holds " + std::to_string(std::max(rows, 0LL)) +
             " rows and " + std::to_string(std::max(breaks, 0LL)) +
             " bond breaks, fewer than the checkpoint's " + std::to_string(n_rows) + " and " +
             std::to_string(n_breaks) + ": it is not the output this checkpoint continues";
    return "";
  }

  void TimeSeriesWriter::resume(const std::string &file, const std::vector<std::string> &columns,
                                std::size_t n_rows, std::size_t n_breaks)
  {
    close();
    const std::string why = why_not_resumable(file, n_rows, n_breaks);
    if (!why.empty())
      throw std::runtime_error(why);
    file_ = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file_ < 0)
      throw std::runtime_error("cannot open HDF5 file " + file + " for writing");
    series_group_ = H5Gopen2(file_, "series", H5P_DEFAULT);
    breaks_group_ = H5Gopen2(file_, "bond_breaks", H5P_DEFAULT);
    columns_ = columns;
    datasets_.clear();
    for (const std::string &c : columns)
      {
        if (H5Lexists(series_group_, c.c_str(), H5P_DEFAULT) <= 0)
          throw std::runtime_error("the time series " + file + " has no column '" + c +
                                   "': it was written by another case");
        hid_t ds = H5Dopen2(series_group_, c.c_str(), H5P_DEFAULT);
        cut_1d(ds, n_rows);
        datasets_.push_back(ds);
      }
    for (const char *name : {"time", "x", "y", "z", "sigma", "tau", "i", "j", "mode"})
      {
        hid_t ds = H5Dopen2(breaks_group_, name, H5P_DEFAULT);
        if (ds < 0)
          throw std::runtime_error("the time series " + file + " has no bond_breaks/" + name);
        cut_1d(ds, n_breaks);
        H5Dclose(ds);
      }
    n_written_ = n_rows;
    n_breaks_  = n_breaks;
    buffer_.clear();
    break_buffer_.clear();
    H5Fflush(file_, H5F_SCOPE_GLOBAL);
  }

  void TimeSeriesWriter::append(const std::vector<double> &row)
  {
    if (row.size() != columns_.size())
      throw std::logic_error("time series row has the wrong number of columns");
    buffer_.insert(buffer_.end(), row.begin(), row.end());
    if (buffer_.size() >= 512 * columns_.size())
      flush();
  }

  void TimeSeriesWriter::append_breaks(const std::vector<particles::BreakEvent> &events,
                                       std::size_t from)
  {
    break_buffer_.insert(break_buffer_.end(), events.begin() + from, events.end());
  }

  void TimeSeriesWriter::flush_breaks()
  {
    const hsize_t n = break_buffer_.size();
    if (n == 0)
      return;
    std::vector<double> v(n);
    std::vector<int>    k(n);
    auto put_d = [&](const char *name, auto get) {
      for (hsize_t e = 0; e < n; ++e)
        v[e] = get(break_buffer_[e]);
      hid_t ds = H5Dopen2(breaks_group_, name, H5P_DEFAULT);
      append_1d(ds, H5T_NATIVE_DOUBLE, v.data(), n_breaks_, n);
      H5Dclose(ds);
    };
    auto put_i = [&](const char *name, auto get) {
      for (hsize_t e = 0; e < n; ++e)
        k[e] = get(break_buffer_[e]);
      hid_t ds = H5Dopen2(breaks_group_, name, H5P_DEFAULT);
      append_1d(ds, H5T_NATIVE_INT, k.data(), n_breaks_, n);
      H5Dclose(ds);
    };
    using E = particles::BreakEvent;
    put_d("time", [](const E &e) { return e.time; });
    put_d("x", [](const E &e) { return e.position.x(); });
    put_d("y", [](const E &e) { return e.position.y(); });
    put_d("z", [](const E &e) { return e.position.z(); });
    put_d("sigma", [](const E &e) { return e.sigma; });
    put_d("tau", [](const E &e) { return e.tau; });
    put_i("i", [](const E &e) { return int(e.i); });
    put_i("j", [](const E &e) { return int(e.j); });
    put_i("mode", [](const E &e) { return int(e.mode); });
    n_breaks_ += n;
    break_buffer_.clear();
  }

  void TimeSeriesWriter::flush()
  {
    if (file_ < 0)
      return;
    const std::size_t nc = columns_.size();
    const std::size_t nr = nc ? buffer_.size() / nc : 0;
    if (nr > 0)
      {
        std::vector<double> col(nr);
        for (std::size_t c = 0; c < nc; ++c)
          {
            for (std::size_t r = 0; r < nr; ++r)
              col[r] = buffer_[r * nc + c];
            append_1d(datasets_[c], H5T_NATIVE_DOUBLE, col.data(), n_written_, nr);
          }
        n_written_ += nr;
        buffer_.clear();
      }
    flush_breaks();
    H5Fflush(file_, H5F_SCOPE_GLOBAL);
  }

  void TimeSeriesWriter::set_attribute(const std::string &name, const std::string &value)
  {
    if (file_ >= 0)
      string_attribute(file_, name, value);
  }

  void TimeSeriesWriter::set_result(const std::string &name, double value)
  {
    if (file_ < 0)
      return;
    if (H5Lexists(file_, "results", H5P_DEFAULT) <= 0)
      H5Gclose(H5Gcreate2(file_, "results", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    hid_t g = H5Gopen2(file_, "results", H5P_DEFAULT);
    if (H5Lexists(g, name.c_str(), H5P_DEFAULT) > 0)
      H5Ldelete(g, name.c_str(), H5P_DEFAULT);
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t ds = H5Dcreate2(g, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value);
    H5Dclose(ds);
    H5Sclose(space);
    H5Gclose(g);
  }

  void TimeSeriesWriter::write_array(const std::string &group, const std::string &name,
                                     const std::vector<double> &values)
  {
    if (file_ < 0)
      return;
    if (H5Lexists(file_, group.c_str(), H5P_DEFAULT) <= 0)
      H5Gclose(H5Gcreate2(file_, group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    hid_t g = H5Gopen2(file_, group.c_str(), H5P_DEFAULT);
    if (H5Lexists(g, name.c_str(), H5P_DEFAULT) > 0)
      H5Ldelete(g, name.c_str(), H5P_DEFAULT);
    hsize_t dims[1] = {values.size()};
    hid_t   space   = H5Screate_simple(1, dims, nullptr);
    hid_t   ds = H5Dcreate2(g, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(ds);
    H5Sclose(space);
    H5Gclose(g);
  }

  void TimeSeriesWriter::close()
  {
    if (file_ < 0)
      return;
    flush();
    for (long long ds : datasets_)
      H5Dclose(ds);
    datasets_.clear();
    H5Gclose(series_group_);
    H5Gclose(breaks_group_);
    H5Fclose(file_);
    file_ = -1;
  }
} // namespace floe::simulation
