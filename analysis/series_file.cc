#include "analysis/series_file.h"

#include "simulation/quiet_hdf5.h"

#include <hdf5.h>

#include <stdexcept>

namespace floe::analysis
{
  namespace
  {
    herr_t collect_name(hid_t, const char *name, const H5L_info_t *, void *data)
    {
      static_cast<std::vector<std::string> *>(data)->push_back(name);
      return 0;
    }

    herr_t collect_attribute(hid_t obj, const char *name, const H5A_info_t *, void *data)
    {
      auto &out = *static_cast<std::map<std::string, std::string> *>(data);
      const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
      const hid_t type = H5Aget_type(a);
      if (H5Tget_class(type) == H5T_STRING && !H5Tis_variable_str(type))
        {
          std::string value(H5Tget_size(type), '\0');
          const hid_t mem = H5Tcopy(type);
          if (H5Aread(a, mem, value.data()) >= 0)
            out[name] = value.c_str();
          H5Tclose(mem);
        }
      H5Tclose(type);
      H5Aclose(a);
      return 0;
    }
  } // namespace

  SeriesFile::SeriesFile(const std::string &file)
    : file_(file)
  {
    hid_t f;
    {
      const simulation::QuietHdf5 quiet; // our own message instead of HDF5's stack
      f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    }
    if (f < 0)
      throw std::runtime_error(file + ": cannot open it as HDF5 (is the run's output there?)");
    const hid_t g = H5Gopen2(f, "series", H5P_DEFAULT);
    if (g < 0)
      {
        H5Fclose(f);
        throw std::runtime_error(file + ": no /series group (not a floe series file)");
      }
    std::vector<std::string> names;
    H5Literate(g, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_name, &names);
    for (const auto &name : names)
      {
        const hid_t ds = H5Dopen2(g, name.c_str(), H5P_DEFAULT);
        const hid_t space = H5Dget_space(ds);
        hsize_t     dims[1] = {0};
        if (H5Sget_simple_extent_ndims(space) == 1)
          {
            H5Sget_simple_extent_dims(space, dims, nullptr);
            std::vector<double> v(dims[0]);
            if (dims[0] == 0 ||
                H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0)
              columns_[name] = std::move(v);
          }
        H5Sclose(space);
        H5Dclose(ds);
      }
    H5Gclose(g);
    H5Aiterate2(f, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_attribute, &attributes_);
    H5Fclose(f);
  }

  const std::vector<double> &SeriesFile::column(const std::string &name) const
  {
    const auto it = columns_.find(name);
    if (it == columns_.end())
      throw std::runtime_error(file_ + ": no column '" + name + "' in /series");
    return it->second;
  }

  std::vector<std::string> SeriesFile::names() const
  {
    std::vector<std::string> n;
    for (const auto &[k, v] : columns_)
      n.push_back(k);
    return n;
  }

  std::string SeriesFile::attribute(const std::string &name) const
  {
    const auto it = attributes_.find(name);
    return it == attributes_.end() ? std::string() : it->second;
  }
} // namespace floe::analysis
