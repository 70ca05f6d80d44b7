function(pebble_add_example name)
  add_executable(example_${name} ${name}/main.cpp)
  target_link_libraries(example_${name} PRIVATE pebble::pebble)
  target_include_directories(example_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  pebble_strict_warnings(example_${name})
endfunction()

pebble_add_example(01_pour)

if(PEBBLE_BUILD_TESTS)
  # The flagship example, small and short, as part of the test suite.
  add_test(NAME example_01_pour_quick
           COMMAND example_01_pour --particles 300 --time 0.4 --out ${CMAKE_CURRENT_BINARY_DIR}/out/01_pour)
  set_tests_properties(example_01_pour_quick PROPERTIES LABELS examples)
endif()
pebble_add_example(02_restitution)
pebble_add_example(04_clump_shapes)
pebble_add_example(05_coater_vessel)
# The vessel is the seed-coater study's.
target_include_directories(example_05_coater_vessel PRIVATE ${PROJECT_SOURCE_DIR}/studies/seed_coater)
if(PEBBLE_BUILD_TESTS)
  add_test(NAME example_05_coater_vessel_quick
           COMMAND example_05_coater_vessel --particles 300 --time 0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/out/05)
  set_tests_properties(example_05_coater_vessel_quick PROPERTIES LABELS examples)
endif()
pebble_add_example(06_oedometer_cell)
if(PEBBLE_BUILD_TESTS)
  add_test(NAME example_06_oedometer_cell_quick
           COMMAND example_06_oedometer_cell --particles 300 --time 0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/out/06)
  set_tests_properties(example_06_oedometer_cell_quick PROPERTIES LABELS examples)
endif()
