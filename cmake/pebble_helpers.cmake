# Helpers for pebble's own tests, benchmarks and examples. Warnings are errors here, never on the
# INTERFACE target that host projects link.
find_program(PEBBLE_CCACHE ccache)
if(PEBBLE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${PEBBLE_CCACHE}")
endif()

# The instruction set of pebble's own programs: empty for the compiler's default (x86-64 with
# SSE2, runs on any x86-64 machine), or a -march value: x86-64-v2, x86-64-v3 (AVX2 and FMA),
# x86-64-v4 (AVX-512) or native (the building machine's own, not portable to older ones). Host
# projects choose theirs with their own flags: pebble is header-only and its target carries
# none (docs/benchmarks.md gives what each choice gains).
set(PEBBLE_ARCH "" CACHE STRING "-march of pebble's tests, benchmarks, examples and studies")
if(PEBBLE_ARCH)
  add_compile_options(-march=${PEBBLE_ARCH})
endif()

function(pebble_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Werror)
  if(PEBBLE_ARCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND
     CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports _mm512_undefined_pd() and its kin in its own AVX-512 headers as (maybe)
    # uninitialised once they are inlined into Eigen's or xsimd's code; those values are meant
    # to be undefined.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized -Wno-uninitialized)
  endif()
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
