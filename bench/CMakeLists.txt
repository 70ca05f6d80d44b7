find_package(benchmark REQUIRED)

set(PEBBLE_BENCH_CACHE_DIR "${CMAKE_CURRENT_BINARY_DIR}/beds" CACHE PATH "Where settled benchmark beds are cached")

# Settled bed: the baseline and one translation unit per simulator.
pebble_add_benchmark(bench_bed SOURCES bed_baseline.cpp)
function(pebble_bed_unit name)
  add_library(bench_bed_${name} OBJECT bed_composed.cpp)
  target_compile_definitions(bench_bed_${name} PRIVATE ${ARGN})
  target_link_libraries(bench_bed_${name} PRIVATE pebble::pebble benchmark::benchmark)
  pebble_strict_warnings(bench_bed_${name})
  target_sources(bench_bed PRIVATE $<TARGET_OBJECTS:bench_bed_${name}>)
endfunction()
foreach(contact hookean hertz_mindlin)
  foreach(rolling none constant_torque rvd viscous)
    pebble_bed_unit(${contact}_${rolling} PEBBLE_BENCH_CONTACT=${contact} PEBBLE_BENCH_ROLLING=${rolling})
    pebble_bed_unit(${contact}_${rolling}_lanes PEBBLE_BENCH_CONTACT=${contact}
                    PEBBLE_BENCH_ROLLING=${rolling} PEBBLE_BENCH_LANES=true)
  endforeach()
endforeach()
# The richer variants of the default: what the other integrator and the energy ledger cost.
pebble_bed_unit(hertz_mindlin_none_euler PEBBLE_BENCH_CONTACT=hertz_mindlin PEBBLE_BENCH_ROLLING=none
                PEBBLE_BENCH_INTEGRATOR=symplectic_euler)
pebble_bed_unit(hertz_mindlin_none_ledger PEBBLE_BENCH_CONTACT=hertz_mindlin PEBBLE_BENCH_ROLLING=none
                PEBBLE_BENCH_LEDGER=true)
# Run time against error of every simulator (docs/accuracy.md; bench/accuracy/run.sh).
pebble_add_benchmark(bench_accuracy SOURCES accuracy/main.cpp)
# The scene run side by side with LAMMPS (bench/lammps/compare.sh).
pebble_add_benchmark(bench_lammps_scene SOURCES lammps/scene.cpp)
pebble_add_benchmark(bench_lammps_scene_lanes SOURCES lammps/scene.cpp)
target_compile_definitions(bench_lammps_scene_lanes PRIVATE PEBBLE_BENCH_LANES=true)
# One thread against two on the settled beds.
pebble_add_benchmark(bench_threads SOURCES threads.cpp)
# The sphere body pass on arrays of 3-vectors against component arrays, scalar and in lanes.
pebble_add_benchmark(bench_body_layout SOURCES body_layout.cpp)
# Operations and bytes of a particle-step of the settled bed, and the rates both paths reach.
pebble_add_benchmark(bench_operation_count SOURCES operation_count.cpp)
# Spheres against clumps at the same bulk volume of material.
pebble_add_benchmark(bench_cost_table SOURCES cost_table.cpp)
get_property(bed_units DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(target IN LISTS bed_units)
  if(target MATCHES "^bench_")
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/bench ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${target} PRIVATE PEBBLE_BENCH_CACHE_DIR="${PEBBLE_BENCH_CACHE_DIR}")
  endif()
endforeach()

# Instruction-count and alternating wall-time comparison of the baseline and the composed
# simulator (bench/overhead.sh).
pebble_add_benchmark(bench_step_probe SOURCES step_probe.cpp)
target_include_directories(bench_step_probe PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_step_probe PRIVATE PEBBLE_BENCH_CACHE_DIR="${PEBBLE_BENCH_CACHE_DIR}")

# Spheres against clumps in the same settled bed.
pebble_add_benchmark(bench_clump_bed SOURCES clump_bed.cpp)
target_include_directories(bench_clump_bed PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_clump_bed PRIVATE PEBBLE_BENCH_CACHE_DIR="${PEBBLE_BENCH_CACHE_DIR}")

# One orientation update and one fused advance per body (rotation schemes, body state).
pebble_add_benchmark(bench_body_update SOURCES body_update.cpp)

# The settled bed in a box of planes against the same box as a triangle mesh.
pebble_add_benchmark(bench_mesh_bed SOURCES mesh_bed.cpp)
target_include_directories(bench_mesh_bed PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_mesh_bed PRIVATE PEBBLE_BENCH_CACHE_DIR="${PEBBLE_BENCH_CACHE_DIR}")

# The machine's memory bandwidth and peak double-precision rate (docs/benchmarks.md): once as
# the portable build targets the machine, once for this machine's own instructions.
pebble_add_benchmark(bench_machine_limits SOURCES machine_limits.cpp)
target_compile_options(bench_machine_limits PRIVATE -march=x86-64)
pebble_add_benchmark(bench_machine_limits_native SOURCES machine_limits.cpp)
target_compile_options(bench_machine_limits_native PRIVATE -march=native)

# The SIMD layers compared on a contact's arithmetic (docs/benchmarks.md): portable, x86-64-v3
# (AVX2, FMA) and this machine's own instructions.
# xsimd is header-only; Debian's CMake target names xtl as a dependency, which is not needed
# (nor installed) for it, so only its headers are looked up.
find_path(PEBBLE_XSIMD_INCLUDE xsimd/xsimd.hpp)
if(PEBBLE_XSIMD_INCLUDE)
  foreach(arch portable x86-64-v3 native)
    pebble_add_benchmark(bench_lane_layers_${arch} SOURCES lane_layers.cpp)
    target_include_directories(bench_lane_layers_${arch} SYSTEM PRIVATE ${PEBBLE_XSIMD_INCLUDE})
    # each variant names its -march, whatever PEBBLE_ARCH says (x86-64: the portable default)
    if(arch STREQUAL "portable")
      target_compile_options(bench_lane_layers_${arch} PRIVATE -march=x86-64)
    else()
      target_compile_options(bench_lane_layers_${arch} PRIVATE -march=${arch})
    endif()
    if(arch STREQUAL "native")
      # as pebble_strict_warnings does for PEBBLE_ARCH: GCC 12's AVX-512 headers
      target_compile_options(bench_lane_layers_${arch} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endforeach()
else()
  message(STATUS "pebble: xsimd not found (Debian: libxsimd-dev); bench_lane_layers_* not built")
endif()

# What a bounding-sphere test of body pairs could skip in the settled clump beds.
pebble_add_benchmark(bench_clump_candidates SOURCES clump_candidates.cpp)
target_include_directories(bench_clump_candidates PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_clump_candidates PRIVATE PEBBLE_BENCH_CACHE_DIR="${PEBBLE_BENCH_CACHE_DIR}")
