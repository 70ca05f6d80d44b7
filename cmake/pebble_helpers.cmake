# Helpers for pebble's own tests, benchmarks and examples. Warnings are errors here, never on the
# INTERFACE target that host projects link.
find_program(PEBBLE_CCACHE ccache)
if(PEBBLE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${PEBBLE_CCACHE}")
endif()

function(pebble_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Werror)
endfunction()

# The optimisation of the test executables, after the build type's. The suite checks results,
# not speed (the benchmarks and examples build as configured, -O3 in Release), and its run
# takes about as long at -O1 while its build, most of the CI's time, takes a third less.
set(PEBBLE_TEST_OPTIMISATION "-O1" CACHE STRING "optimisation flag of pebble's test programs")

# pebble_add_test(<name> SOURCES <files...> [LABELS <labels...>] [LIBS <targets...>]
#                 [ARGS <arguments of the test run...>])
# One executable per call; doctest's main comes from tests/support/main.cpp.
function(pebble_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pebble_test_main ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${PEBBLE_TEST_OPTIMISATION})
  pebble_strict_warnings(${name})
  add_test(NAME ${name} COMMAND ${name} ${ARG_ARGS})
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()

# pebble_add_benchmark(<name> SOURCES <files...>)
function(pebble_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pebble::pebble benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  pebble_strict_warnings(${name})
endfunction()
