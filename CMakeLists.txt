# floe — bonded DEM-SPH sea ice against deal.II structures.
cmake_minimum_required(VERSION 3.16)

# deal.II must be found before project() so that its compiler is used.
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
deal_ii_initialize_cached_variables()

project(floe VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# deal.II links the MPI-parallel HDF5; use the same one so one libhdf5 is loaded.
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GTest REQUIRED)

# Flags for floe's own hot code (particles, contact): no deal.II flags there.
set(FLOE_FAST_FLAGS -O3 -march=x86-64-v2 -fno-math-errno)

add_subdirectory(particles)
add_subdirectory(structure)
add_subdirectory(contact)
add_subdirectory(simulation)
add_subdirectory(calibration)
add_subdirectory(iso)
add_subdirectory(analysis)
add_subdirectory(apps)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
