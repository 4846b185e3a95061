# floe test suite (GoogleTest). Labels: unit, integration, slow.
# CI runs `ctest -LE slow`; the whole non-slow suite stays well inside a few
# minutes on 2 cores.
include(GoogleTest)

# Particle and contact tests: no deal.II, fast to compile. They run on one
# OpenMP thread: the systems are tiny (the fork/join of a second thread
# costs more than it gains) and ctest may run several tests at once.
function(floe_particle_test name label)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE floe_contact floe_particles GTest::gtest_main)
  # deal.II empties CMAKE_CXX_FLAGS_RELEASE; the templated pair loops are
  # instantiated here, so compile them as the engine is compiled.
  target_compile_options(${name} PRIVATE ${FLOE_FAST_FLAGS})
  # FLOE_PARTICLE_TEST_TIMEOUT (s), set around a call, for the long ones.
  set(timeout 300)
  if(DEFINED FLOE_PARTICLE_TEST_TIMEOUT)
    set(timeout ${FLOE_PARTICLE_TEST_TIMEOUT})
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${label}" ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT ${timeout})
endfunction()

# Tests of simulation/ (parameters, Simulation): deal.II through
# floe_simulation. deal_ii_setup_target needs the plain (keyword-less)
# target_link_libraries signature on the target.
function(floe_simulation_test name label threads timeout)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE FLOE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} floe_simulation GTest::gtest_main)
  deal_ii_setup_target(${name})
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${label}" ENVIRONMENT "OMP_NUM_THREADS=${threads}" TIMEOUT ${timeout})
endfunction()

# Structure tests (deal.II FE, Trilinos, ARPACK, gmsh): their own main
# initialises MPI for the Trilinos matrices. One thread each.
function(floe_structure_test name label timeout)
  add_executable(${name} support/mpi_main.cc ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE FLOE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} floe_structure GTest::gtest)
  deal_ii_setup_target(${name})
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${label}" ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT ${timeout})
endfunction()

floe_particle_test(floe_contact_law_tests unit unit/contact_law_test.cc)
floe_particle_test(floe_bond_tests unit unit/bond_test.cc)
floe_particle_test(floe_bond_damping_tests unit unit/bond_damping_test.cc)
floe_particle_test(floe_symmetry_tests unit unit/symmetry_test.cc)
floe_particle_test(floe_conservation_tests unit unit/conservation_test.cc)
floe_particle_test(floe_neighbor_list_tests unit unit/neighbor_list_test.cc)
floe_particle_test(floe_hcp_lattice_tests unit unit/hcp_lattice_test.cc)
floe_particle_test(floe_random_packing_tests unit unit/random_packing_test.cc)
floe_particle_test(floe_critical_time_step_tests unit unit/critical_time_step_test.cc)
floe_particle_test(floe_calibration_formulas_tests unit unit/calibration_formulas_test.cc)
floe_particle_test(floe_surface_contact_tests unit unit/surface_contact_test.cc)
floe_particle_test(floe_fnv1a_tests unit unit/fnv1a_test.cc)
floe_simulation_test(floe_input_error_tests unit 1 300 unit/input_error_test.cc)

# floe's own calibration (calibration/): fitted formulas against the stored
# lab points, the cache; and the iterated calibration end to end (slow).
function(floe_calibration_test name label threads timeout)
  floe_simulation_test(${name} ${label} ${threads} ${timeout} ${ARGN})
  target_link_libraries(${name} floe_calibration)
endfunction()
floe_calibration_test(floe_calibration_fit_tests unit 1 120 unit/calibration_fit_test.cc)
floe_calibration_test(floe_calibration_slow_tests slow 2 7200 integration/calibration_slow_test.cc)
# The calibration's lab specimens with and without the SPH parts' forces.
floe_calibration_test(floe_lab_sph_tests integration 1 120 integration/lab_sph_test.cc)
# The calibration's bending specimen on the sheet's own section.
floe_calibration_test(floe_calibration_sheet_section_tests integration 1 120
                      integration/calibration_sheet_section_test.cc)

# Stability suite (label 'stability'; the heaviest also 'slow'): each case
# states the physical bound it asserts (docs/reliability.md).
floe_particle_test(floe_stability_lattice_tests stability stability/lattice_energy_drift_test.cc)
floe_simulation_test(floe_stability_lab_tests stability 1 600 stability/fracture_energy_test.cc)
floe_simulation_test(floe_determinism_tests stability 2 600 stability/determinism_test.cc)
floe_simulation_test(floe_adaptive_step_tests stability 2 600 stability/adaptive_step_test.cc)
target_link_libraries(floe_adaptive_step_tests floe_analysis)

# Checkpoint and restart: the floe binary killed with SIGKILL and restarted
# (in child processes, so the test itself needs no MPI), refusals, the
# atomic write.
floe_simulation_test(floe_restart_tests stability 1 300 stability/restart_test.cc)
target_compile_definitions(floe_restart_tests PRIVATE FLOE_BINARY="$<TARGET_FILE:floe>")
add_dependencies(floe_restart_tests floe)

# floe study --seeds: replicas of a field case over its packing's seed, in
# child processes (a 1.2 m sheet against the cone for 40 ms, twice).
floe_simulation_test(floe_study_tests integration 1 300 integration/study_test.cc)
target_compile_definitions(floe_study_tests PRIVATE FLOE_BINARY="$<TARGET_FILE:floe>")
add_dependencies(floe_study_tests floe)

# floe replicas: statistics over replica runs (run directories or numbers),
# in child processes; milliseconds.
add_executable(floe_replicas_tests integration/replicas_test.cc)
target_include_directories(floe_replicas_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(floe_replicas_tests PRIVATE FLOE_BINARY="$<TARGET_FILE:floe>")
target_link_libraries(floe_replicas_tests PRIVATE GTest::gtest_main)
add_dependencies(floe_replicas_tests floe)
gtest_discover_tests(floe_replicas_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "integration" TIMEOUT 60)

# Free scenes with the field-case drivers (floating start, pusher).
floe_simulation_test(floe_free_scene_tests integration 1 300 integration/free_scene_test.cc)
target_link_libraries(floe_free_scene_tests floe_analysis)

# End-to-end lab runs (coarse specimens, each well under 30 s on one core).
floe_simulation_test(floe_lab_integration_tests integration 1 240 integration/lab_test.cc)
floe_simulation_test(floe_lab_tension_tests integration 1 120 integration/lab_tension_test.cc)

# The paper's resolution: minutes on one core (label 'slow', not in CI).
# One thread as well: on a shared machine a spinning second OpenMP thread
# can cost more than it gains.
floe_simulation_test(floe_lab_slow_tests slow 1 3000 integration/lab_slow_test.cc)

# The structure: mesh, surfaces and input checks (seconds), and the
# cantilever against beam theory (tens of seconds on one core).
floe_structure_test(floe_structure_tests unit 300 unit/structure_test.cc)
floe_structure_test(floe_structure_beam_tests integration 600
                    integration/structure_cantilever_test.cc)
# The table of malformed inputs (MPI main: some build the structure).
floe_structure_test(floe_bad_input_tests stability 300 stability/bad_input_test.cc)
target_link_libraries(floe_bad_input_tests floe_simulation)
# The periodic bending failure on a ramp against the breaking length
# measured by a virtual bending test (cases/ramp-tall at three placements,
# about 40 minutes on one core, DISABLED: not met; and the pre-registered
# failure statistics over six more placements, two runs at a time).
floe_structure_test(floe_ramp_period_tests slow 7200 integration/ramp_failure_period_test.cc)
target_link_libraries(floe_ramp_period_tests floe_simulation floe_analysis)
# The statistics test runs its placements as `floe run` processes.
target_compile_definitions(floe_ramp_period_tests PRIVATE FLOE_BINARY="$<TARGET_FILE:floe>")
add_dependencies(floe_ramp_period_tests floe)
# Particles coupled to the structure (contact/surface_coupling.h).
floe_structure_test(floe_coupling_tests integration 600 integration/coupling_test.cc)
target_link_libraries(floe_coupling_tests floe_simulation floe_contact floe_analysis)
floe_structure_test(floe_rubble_clearing_tests integration 300 integration/rubble_clearing_test.cc)
target_link_libraries(floe_rubble_clearing_tests floe_simulation floe_contact floe_analysis)
# The ice sheet against the cone at 5 x the ice speed (stability suite).
floe_structure_test(floe_stability_impact_tests stability 600 stability/sheet_impact_test.cc)
target_link_libraries(floe_stability_impact_tests floe_simulation floe_analysis floe_calibration)
# The block dropped onto the elastic cantilever (stability suite).
floe_structure_test(floe_stability_drop_tests stability 600 stability/block_drop_test.cc)
target_link_libraries(floe_stability_drop_tests floe_simulation floe_analysis)

# Water (issue 4): SPH kernels/EOS, hydrostatic model, SPH water scenes.
floe_particle_test(floe_sph_tests unit unit/sph_test.cc)
floe_particle_test(floe_sph_density_diffusion_tests unit unit/sph_density_diffusion_test.cc)
floe_particle_test(floe_hydrostatic_water_tests unit unit/hydrostatic_water_test.cc)
floe_particle_test(floe_plate_added_mass_tests unit unit/plate_added_mass_test.cc)
floe_particle_test(floe_even_kernel_convolution_tests unit unit/even_kernel_convolution_test.cc)
# The water scenes at a coarse resolution (integration) and at twice it
# (slow): one source each, FLOE_SLOW picks the resolution's tests.
floe_particle_test(floe_water_column_tests integration integration/water_column_test.cc)
floe_particle_test(floe_dam_break_tests integration integration/dam_break_test.cc)
floe_particle_test(floe_water_column_slow_tests slow integration/water_column_test.cc)
floe_particle_test(floe_dam_break_slow_tests slow integration/dam_break_test.cc)
target_compile_definitions(floe_water_column_slow_tests PRIVATE FLOE_SLOW)
target_compile_definitions(floe_dam_break_slow_tests PRIVATE FLOE_SLOW)
# The floating block in SPH water: 6 s of a 4,000-node tank, ~3 min on one
# core here.
set(FLOE_PARTICLE_TEST_TIMEOUT 900)
floe_particle_test(floe_floating_block_sph_tests integration integration/floating_block_sph_test.cc)
unset(FLOE_PARTICLE_TEST_TIMEOUT)

# ISO 19906 ice actions (iso/): closed-form loads, no deal.II; milliseconds.
add_executable(floe_iso_tests unit/iso_test.cc)
target_link_libraries(floe_iso_tests PRIVATE floe_iso GTest::gtest_main)
gtest_discover_tests(floe_iso_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "unit" TIMEOUT 60)

# Ice-load history analysis (analysis/): maximum, peaks, period, failure
# events; milliseconds.
add_executable(floe_analysis_tests unit/ice_load_analysis_test.cc unit/failure_events_test.cc
  unit/dynamic_amplification_test.cc unit/replica_statistics_test.cc)
target_link_libraries(floe_analysis_tests PRIVATE floe_analysis GTest::gtest_main)
gtest_discover_tests(floe_analysis_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "unit" TIMEOUT 60)
