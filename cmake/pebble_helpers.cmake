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

# pebble_add_test(<name> SOURCES <files...> [LABELS <labels...>] [LIBS <targets...>]
#                 [ARGS <arguments of the test run...>])
# One executable per call; doctest's main comes from tests/support/main.cpp.
function(pebble_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pebble_test_main ${ARG_LIBS})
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
