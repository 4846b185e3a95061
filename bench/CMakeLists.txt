# Benchmarks (not ctest tests): build with
#   cmake --build BUILD --target floe_bench_throughput
# and run bench/run_peers.sh (see docs/performance.md).
add_executable(floe_bench_throughput throughput.cc)
target_link_libraries(floe_bench_throughput floe_particles floe_contact)
target_compile_options(floe_bench_throughput PRIVATE -O3 ${FLOE_FAST_FLAGS} -Wall -Wextra)

# Particle-surface contact against particle-particle contact (docs/performance.md).
add_executable(floe_bench_surface_contact surface_contact.cc)
target_link_libraries(floe_bench_surface_contact floe_particles floe_contact)
target_compile_options(floe_bench_surface_contact PRIVATE -O3 ${FLOE_FAST_FLAGS} -Wall -Wextra)

# Structure step cost (deal.II): cmake --build BUILD --target floe_bench_structure
# then BUILD/bench/floe_bench_structure (docs/performance.md, "Structure").
add_executable(floe_bench_structure structure_step.cc)
target_compile_definitions(floe_bench_structure PRIVATE FLOE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(floe_bench_structure floe_structure)
deal_ii_setup_target(floe_bench_structure)

# SPH throughput (docs/performance.md, "SPH"):
#   cmake --build BUILD --target floe_bench_sph_throughput
#   OMP_WAIT_POLICY=passive BUILD/bench/floe_bench_sph_throughput 1 (then 2)
add_executable(floe_bench_sph_throughput sph_throughput.cc)
target_link_libraries(floe_bench_sph_throughput floe_particles)
target_compile_options(floe_bench_sph_throughput PRIVATE -O3 ${FLOE_FAST_FLAGS} -Wall -Wextra)

# The plate added mass against the bond forces on the JZ20-2 field sheet
# (docs/performance.md, "Plate added mass"):
#   cmake --build BUILD --target floe_bench_plate_added_mass
#   OMP_WAIT_POLICY=passive BUILD/bench/floe_bench_plate_added_mass 1 (then 2)
add_executable(floe_bench_plate_added_mass plate_added_mass.cc)
target_link_libraries(floe_bench_plate_added_mass floe_particles)
target_compile_options(floe_bench_plate_added_mass PRIVATE -O3 ${FLOE_FAST_FLAGS} -Wall -Wextra)

# The random packing's setup cost (docs/performance.md, "Random packing"):
#   cmake --build BUILD --target floe_bench_random_packing
#   BUILD/bench/floe_bench_random_packing
add_executable(floe_bench_random_packing random_packing.cc)
target_link_libraries(floe_bench_random_packing floe_particles)
target_compile_options(floe_bench_random_packing PRIVATE -O3 ${FLOE_FAST_FLAGS} -Wall -Wextra)
