// HDF5 prints its error stack to stderr by default. Where floe probes a file
// (is it there, can it be read) and says itself what went wrong, the stack
// is switched off for the scope of a QuietHdf5 and restored after.
#pragma once

#include <hdf5.h>

namespace floe::simulation
{
  struct QuietHdf5
  {
    H5E_auto2_t func = nullptr;
    void       *data = nullptr;
    QuietHdf5()
    {
      H5Eget_auto2(H5E_DEFAULT, &func, &data);
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func, data); }
    QuietHdf5(const QuietHdf5 &) = delete;
    QuietHdf5 &operator=(const QuietHdf5 &) = delete;
  };
} // namespace floe::simulation
