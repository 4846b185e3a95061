# What an ice-load history says: its maximum, the mean of its load peaks,
# its dominant period (spectrum and peak-to-peak), the sheet's failure
# events ahead of the structure (from the bond-failure log), read back from a run's
# series.h5. Pure C++17 plus the HDF5 C library (docs/validation.md).
# The HDF5 is deal.II's MPI-parallel one, whose header includes mpi.h.
find_package(MPI REQUIRED COMPONENTS C)
add_library(floe_analysis ice_load_analysis.cc failure_events.cc dynamic_amplification.cc
  replica_statistics.cc
  series_file.cc)
target_include_directories(floe_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(floe_analysis PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(floe_analysis PRIVATE ${HDF5_C_LIBRARIES} MPI::MPI_C)
