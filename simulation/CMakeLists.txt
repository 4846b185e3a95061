add_library(floe_simulation
  parameters.cc
  time_series.cc
  particle_output.cc
  surface_output.cc
  lab_analysis.cc
  ice_packing.cc
  virtual_lab.cc
  rubble_clearing.cc
  simulation.cc
  checkpoint.cc)
target_include_directories(floe_simulation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(floe_simulation floe_structure floe_contact floe_particles ${HDF5_C_LIBRARIES})
target_include_directories(floe_simulation PUBLIC ${HDF5_C_INCLUDE_DIRS})
deal_ii_setup_target(floe_simulation)
