# The seed studies: programs that set up the scenes of the papers pebble exists for, run them
# and measure what the papers measure (docs/studies/). Each has a small size in the test suite
# and a script for the paper's size (studies/<study>/run.sh).
function(pebble_add_study name)
  add_executable(study_${name} ${name}/main.cpp)
  target_link_libraries(study_${name} PRIVATE pebble::pebble)
  target_include_directories(study_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name}
                             ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/examples)
  pebble_strict_warnings(study_${name})
endfunction()

pebble_add_study(favier_deposition)
if(PEBBLE_BUILD_TESTS)
  add_test(NAME study_favier_deposition_small
           COMMAND study_favier_deposition --scale 0.5 --seeds 1 --check
                   --out ${CMAKE_CURRENT_BINARY_DIR}/out/favier_deposition)
  set_tests_properties(study_favier_deposition_small PROPERTIES LABELS studies)
endif()

pebble_add_study(oedometer)
if(PEBBLE_BUILD_TESTS)
  add_test(NAME study_oedometer_small
           COMMAND study_oedometer --diameter 0.002 --height 0.001 --cycles 2 --period 0.02
                   --control both --check
                   --out ${CMAKE_CURRENT_BINARY_DIR}/out/oedometer)
  set_tests_properties(study_oedometer_small PROPERTIES LABELS studies)
endif()

pebble_add_study(angle_of_repose)
if(PEBBLE_BUILD_TESTS)
  # The spheres in the full-length box, half as thick; the clumps in a box half as long too
  # (their piles there are too short to judge an angle by, but the heap must stand).
  add_test(NAME study_angle_of_repose_small_spheres
           COMMAND study_angle_of_repose --case shape-1 --thickness 0.02 --flow-limit 3 --check
                   --out ${CMAKE_CURRENT_BINARY_DIR}/out/angle_of_repose)
  add_test(NAME study_angle_of_repose_small_clumps
           COMMAND study_angle_of_repose --case shape-2 --scale 0.5 --thickness 0.02
                   --flow-limit 1 --check
                   --out ${CMAKE_CURRENT_BINARY_DIR}/out/angle_of_repose)
  set_tests_properties(study_angle_of_repose_small_spheres study_angle_of_repose_small_clumps
                       PROPERTIES LABELS studies)
endif()

pebble_add_study(seed_coater)
if(PEBBLE_BUILD_TESTS)
  add_test(NAME study_seed_coater_small
           COMMAND study_seed_coater --case spheres-0.1,clumps-5 --particles 1000 --measure-from 0.6
                   --time 1 --check --out ${CMAKE_CURRENT_BINARY_DIR}/out/seed_coater)
  set_tests_properties(study_seed_coater_small PROPERTIES LABELS studies)
endif()
