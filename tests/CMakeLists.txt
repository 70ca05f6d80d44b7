find_package(doctest REQUIRED)

add_library(pebble_test_main STATIC support/main.cpp)
target_link_libraries(pebble_test_main PUBLIC pebble::pebble doctest::doctest)
target_include_directories(pebble_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Product tests: contact x rolling x integrator, one translation unit per contact law.
foreach(law hookean hertz_mindlin)
  foreach(suite invariance ledger)
    pebble_add_test(test_${suite}_${law} SOURCES laws/${suite}.cpp LABELS laws)
    target_compile_definitions(test_${suite}_${law} PRIVATE PEBBLE_TEST_CONTACT=${law})
  endforeach()
endforeach()

# The vector path against the scalar path (laws/lanes.cpp): per contact law for spheres, per
# clump shape with Hertz-Mindlin. xsimd carries the lanes (scripts/install_deps.sh installs it).
find_path(PEBBLE_XSIMD_INCLUDE xsimd/xsimd.hpp REQUIRED)
foreach(law hookean hertz_mindlin)
  pebble_add_test(test_lanes_${law} SOURCES laws/lanes.cpp LABELS laws)
  target_compile_definitions(test_lanes_${law} PRIVATE PEBBLE_TEST_CONTACT=${law})
endforeach()
foreach(shape axisymmetric_clump clump)
  pebble_add_test(test_lanes_${shape} SOURCES laws/lanes.cpp LABELS laws)
  target_compile_definitions(test_lanes_${shape} PRIVATE PEBBLE_TEST_SHAPE=${shape})
endforeach()

pebble_add_test(test_normal_impact SOURCES verification/normal_impact.cpp LABELS verification)
pebble_add_test(test_oblique_impact SOURCES verification/oblique_impact.cpp LABELS verification)
pebble_add_test(test_rolling SOURCES verification/rolling.cpp LABELS verification)
pebble_add_test(test_motion SOURCES verification/motion.cpp LABELS verification)
pebble_add_test(test_convergence SOURCES verification/convergence.cpp LABELS verification)
pebble_add_test(test_sticking SOURCES verification/sticking.cpp LABELS verification)
pebble_add_test(test_neighbor SOURCES neighbor/verlet_list.cpp LABELS neighbor)
pebble_add_test(test_validation SOURCES core/validation.cpp LABELS core)
pebble_add_test(test_threads SOURCES core/threads.cpp LABELS core)
pebble_add_test(test_sorting SOURCES core/sorting.cpp LABELS core)
pebble_add_test(test_scene_changes SOURCES core/scene_changes.cpp LABELS core)
pebble_add_test(test_removal SOURCES core/removal.cpp LABELS core)
pebble_add_test(test_robustness SOURCES core/robustness.cpp LABELS core)
pebble_add_test(test_run_control SOURCES core/run_control.cpp LABELS core)
# Clump shapes x rolling x integrator, one translation unit per shape.
foreach(shape axisymmetric_clump clump)
  pebble_add_test(test_laws_${shape} SOURCES laws/clump_laws.cpp LABELS laws)
  target_compile_definitions(test_laws_${shape} PRIVATE PEBBLE_TEST_SHAPE=${shape})
endforeach()

pebble_add_test(test_static SOURCES static/static_checks.cpp LABELS static)

# Negative compile tests: each file must fail to compile with the message on its first line.
get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(boost_includes Boost::headers INTERFACE_INCLUDE_DIRECTORIES)
set(fail_flags "-I${PROJECT_SOURCE_DIR}/include")
foreach(dir IN LISTS eigen_includes boost_includes)
  if(NOT dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)  # -isystem on those breaks include_next
    string(APPEND fail_flags " -isystem ${dir}")
  endif()
endforeach()
file(GLOB fail_sources ${CMAKE_CURRENT_SOURCE_DIR}/static/fail/*.cpp)
foreach(source IN LISTS fail_sources)
  get_filename_component(name ${source} NAME_WE)
  add_test(NAME static_fail_${name}
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE=${source} "-DFLAGS=${fail_flags}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/static/expect_compile_failure.cmake)
  set_tests_properties(static_fail_${name} PROPERTIES LABELS static)
endforeach()
pebble_add_test(test_output SOURCES io/output.cpp LABELS io)
pebble_add_test(test_checkpoint SOURCES io/checkpoint.cpp LABELS io)
pebble_add_test(test_observer_resume SOURCES io/observer_resume.cpp LABELS io)
pebble_add_test(test_bad_input SOURCES core/bad_input_battery.cpp LABELS core)

# Host projects consuming pebble: installed package, add_subdirectory, FetchContent.
foreach(mode find_package add_subdirectory fetch_content)
  add_test(NAME package_${mode}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package_${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
  set_tests_properties(package_${mode} PROPERTIES LABELS package)
endforeach()
pebble_add_test(test_baseline SOURCES bench/baseline_matches.cpp LABELS bench)
target_include_directories(test_baseline PRIVATE ${PROJECT_SOURCE_DIR}/bench)
pebble_add_test(test_walls SOURCES verification/walls.cpp LABELS verification)
pebble_add_test(test_finite_walls SOURCES walls/finite_walls.cpp LABELS walls)
pebble_add_test(test_wall_motion SOURCES walls/wall_motion.cpp LABELS walls)
pebble_add_test(test_mesh_walls SOURCES walls/mesh_walls.cpp LABELS walls)
pebble_add_test(test_mass_properties SOURCES shape/mass_properties.cpp LABELS shape)
pebble_add_test(test_clump_dynamics SOURCES shape/clump_dynamics.cpp LABELS shape)
pebble_add_test(test_rigid_rotation SOURCES verification/rigid_rotation.cpp LABELS verification)
pebble_add_test(test_generators SOURCES shape/generators.cpp LABELS shape)
pebble_add_test(test_filled_solid SOURCES shape/filled_solid.cpp LABELS shape)

# Stress tests: each executable runs twice, its fast cases in the normal run (label stress) and
# its doctest suite "long" on demand (labels stress;long: `ctest -L long`; scripts/test.sh
# leaves them out).
foreach(suite stability extremes rest)
  pebble_add_test(test_stress_${suite} SOURCES stress/${suite}.cpp LABELS stress
                  ARGS --test-suite-exclude=long)
  add_test(NAME test_stress_${suite}_long COMMAND test_stress_${suite} --test-suite=long)
  set_tests_properties(test_stress_${suite}_long PROPERTIES LABELS "stress;long")
endforeach()

# A policy written against the public headers alone, as docs/adding-a-policy.md shows.
pebble_add_test(test_policy_extension SOURCES policy/rolling_spring.cpp LABELS laws)

# Every public header compiles on its own (it includes what it uses), included twice (its guard
# holds): one generated translation unit per header, compiled with the project's warnings.
file(GLOB_RECURSE public_headers RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/pebble/*.hpp)
set(header_sources)
foreach(header IN LISTS public_headers)
  string(MAKE_C_IDENTIFIER ${header} stem)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/headers/${stem}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n#include <${header}>\n")
  list(APPEND header_sources ${source})
endforeach()
add_library(test_headers_alone OBJECT ${header_sources})
target_link_libraries(test_headers_alone PRIVATE pebble::pebble)
pebble_strict_warnings(test_headers_alone)
add_test(NAME policy_doc_matches
         COMMAND ${CMAKE_COMMAND} -DHEADER=${CMAKE_CURRENT_SOURCE_DIR}/policy/rolling_spring.hpp
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/adding-a-policy.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/policy/doc_matches.cmake)
set_tests_properties(policy_doc_matches PROPERTIES LABELS static)

# Every file reader under AddressSanitizer and UndefinedBehaviorSanitizer, fed mutated files
# (tests/fuzz/mutate.hpp) for a bounded number of inputs. The checkpoint fuzzer instantiates a
# whole simulator: -O0 compiles it in a fraction of the time -O1 takes under the sanitizers.
function(pebble_add_fuzzer name source optimisation inputs)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE pebble::pebble)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  pebble_strict_warnings(${name})
  target_compile_options(${name} PRIVATE ${optimisation} -g -fsanitize=address,undefined
                                         -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=address,undefined)
  add_test(NAME ${name} COMMAND ${name} ${inputs} 1)
  set_tests_properties(${name} PROPERTIES LABELS fuzz)
endfunction()
pebble_add_fuzzer(fuzz_stl_reader fuzz/stl_reader_fuzz.cpp -O1 50000)
pebble_add_fuzzer(fuzz_clump_file fuzz/clump_file_fuzz.cpp -O1 10000)  # each read one integrated
pebble_add_fuzzer(fuzz_checkpoint fuzz/checkpoint_fuzz.cpp -O0 5000)

# A subset of the suite under AddressSanitizer and UndefinedBehaviorSanitizer: the bad-input
# battery, which reaches the most of the API per second of run (the hostile-input defects of
# core/robustness.cpp took 47 s there, too much for the CI's time).
foreach(suite bad_input_battery)
  pebble_add_test(sanitized_${suite} SOURCES core/${suite}.cpp LABELS sanitize)
  target_compile_options(sanitized_${suite} PRIVATE -O0 -g -fsanitize=address,undefined
                                                    -fno-sanitize-recover=all)
  target_link_options(sanitized_${suite} PRIVATE -fsanitize=address,undefined)
endforeach()
pebble_add_test(test_size_distribution SOURCES insert/size_distribution.cpp LABELS insert)
pebble_add_test(test_fill SOURCES insert/fill.cpp LABELS insert)
pebble_add_test(test_clump_fill SOURCES insert/clump_fill.cpp LABELS insert)
pebble_add_test(test_packing SOURCES insert/packing.cpp LABELS insert)
pebble_add_test(test_stream_and_lattice SOURCES insert/stream_and_lattice.cpp LABELS insert)
pebble_add_test(test_measurements SOURCES observe/measurements.cpp LABELS observe)

# The seed studies' analyses, on synthetic histories with known answers.
pebble_add_test(test_oedometer_cycles SOURCES studies/oedometer_cycles.cpp LABELS studies)
target_include_directories(test_oedometer_cycles PRIVATE ${PROJECT_SOURCE_DIR}/studies/oedometer
                                                         ${PROJECT_SOURCE_DIR}/studies)
pebble_add_test(test_study_tools SOURCES studies/csv_record.cpp studies/calibration_search.cpp
                LABELS studies)
target_include_directories(test_study_tools PRIVATE ${PROJECT_SOURCE_DIR}/studies
                                                    ${PROJECT_SOURCE_DIR}/studies/angle_of_repose)
