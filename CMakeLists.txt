cmake_minimum_required(VERSION 3.21)
project(pebble VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only C++20 discrete element method library with compile-time physics")

# Tests, benchmarks and examples are on by default only when pebble is the top-level project,
# so a host project that adds pebble with add_subdirectory or FetchContent builds none of them.
option(PEBBLE_BUILD_TESTS "Build the pebble test suite" ${PROJECT_IS_TOP_LEVEL})
option(PEBBLE_BUILD_BENCHMARKS "Build the pebble benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(PEBBLE_BUILD_EXAMPLES "Build the pebble examples" ${PROJECT_IS_TOP_LEVEL})
option(PEBBLE_BUILD_STUDIES "Build the seed studies (studies/)" ${PROJECT_IS_TOP_LEVEL})
option(PEBBLE_INSTALL "Generate the install target" ON)

include(GNUInstallDirs)  # before the target: its install interface names CMAKE_INSTALL_INCLUDEDIR

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED CONFIG)

add_library(pebble INTERFACE)
add_library(pebble::pebble ALIAS pebble)
target_compile_features(pebble INTERFACE cxx_std_20)
target_include_directories(pebble INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pebble INTERFACE Eigen3::Eigen Boost::headers)

if(PEBBLE_INSTALL)
  include(cmake/pebble_install.cmake)
endif()

if(PEBBLE_BUILD_TESTS OR PEBBLE_BUILD_BENCHMARKS OR PEBBLE_BUILD_EXAMPLES OR PEBBLE_BUILD_STUDIES)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  include(cmake/pebble_helpers.cmake)
endif()

if(PEBBLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PEBBLE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(PEBBLE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PEBBLE_BUILD_STUDIES)
  add_subdirectory(studies)
endif()
