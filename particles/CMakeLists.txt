add_library(floe_particles
  hcp_lattice.cc
  random_packing.cc
  neighbor_list.cc
  bond_list.cc
  pair_contacts.cc
  critical_time_step.cc
  integrator.cc
  calibration_formulas.cc
  sph.cc
  water_tank.cc
  hydrostatic_water.cc
  velocity_band.cc
  even_kernel_convolution.cc
  plate_added_mass.cc)
target_include_directories(floe_particles PUBLIC ${PROJECT_SOURCE_DIR})
# FFTW: the plate added mass's products on its grid (even_kernel_convolution.cc).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(floe_particles PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE PkgConfig::FFTW3)
target_compile_options(floe_particles PRIVATE ${FLOE_FAST_FLAGS} -Wall -Wextra)
