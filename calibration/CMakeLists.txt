# floe's own calibration: its virtual lab as a forward model, the fitted
# formulas and the iterated inversion (deal.II through floe_simulation).
add_library(floe_calibration
  lab_measurement.cc
  fitted_formulas.cc
  calibration_cache.cc
  lab_calibration.cc
  case_calibration.cc)
target_include_directories(floe_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(floe_calibration PRIVATE
  FLOE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLOE_VERSION="${PROJECT_VERSION}")
target_link_libraries(floe_calibration floe_simulation Eigen3::Eigen)
deal_ii_setup_target(floe_calibration)
