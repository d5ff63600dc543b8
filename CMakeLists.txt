cmake_minimum_required(VERSION 3.20)
project(shearjam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(SHEARJAM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SHEARJAM_BENCH "Build the Google Benchmark micro-benchmarks" ON)

# SUNDIALS' package config needs OpenMP found first (it is built with it on Debian).
find_package(OpenMP REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(GTest REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
# BlockCholesky orders the particle graph with AMD or with METIS (through CHOLMOD's interface).
find_library(AMD_LIBRARY amd REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SHEARJAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Version string for outputs (git describe when available).
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SHEARJAM_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SHEARJAM_GIT_DESCRIBE)
  set(SHEARJAM_GIT_DESCRIBE "${PROJECT_VERSION}")
endif()

file(GLOB_RECURSE SHEARJAM_LIB_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/core/*.cpp ${CMAKE_SOURCE_DIR}/src/geometry/*.cpp
     ${CMAKE_SOURCE_DIR}/src/linalg/*.cpp ${CMAKE_SOURCE_DIR}/src/physics/*.cpp
     ${CMAKE_SOURCE_DIR}/src/dynamics/*.cpp ${CMAKE_SOURCE_DIR}/src/integrate/*.cpp
     ${CMAKE_SOURCE_DIR}/src/protocol/*.cpp ${CMAKE_SOURCE_DIR}/src/analysis/*.cpp
     ${CMAKE_SOURCE_DIR}/src/io/*.cpp)
add_library(shearjam_lib STATIC ${SHEARJAM_LIB_SOURCES})
target_include_directories(shearjam_lib PUBLIC ${CMAKE_SOURCE_DIR}/include ${KLU_INCLUDE_DIR})
target_link_libraries(shearjam_lib PUBLIC SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsolklu
                      ${KLU_LIBRARY} ${CHOLMOD_LIBRARY} ${AMD_LIBRARY} Eigen3::Eigen Boost::program_options
                      nlohmann_json::nlohmann_json)
# JSON_DIAGNOSTICS: a wrong member in a file read back names its JSON path (/finished_stages/0/Z).
target_compile_definitions(shearjam_lib PUBLIC SHEARJAM_VERSION="${SHEARJAM_GIT_DESCRIBE}" JSON_DIAGNOSTICS=1)

# The command line: everything but main() is a library so the tests can drive it directly.
file(GLOB SHEARJAM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
list(REMOVE_ITEM SHEARJAM_APP_SOURCES ${CMAKE_SOURCE_DIR}/src/app/main.cpp)
add_library(shearjam_app STATIC ${SHEARJAM_APP_SOURCES})
target_link_libraries(shearjam_app PUBLIC shearjam_lib)
add_executable(shearjam ${CMAKE_SOURCE_DIR}/src/app/main.cpp)
target_link_libraries(shearjam PRIVATE shearjam_app)

enable_testing()
file(GLOB SHEARJAM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
add_executable(shearjam_tests ${SHEARJAM_TEST_SOURCES})
target_link_libraries(shearjam_tests PRIVATE shearjam_app GTest::gtest GTest::gtest_main)
add_dependencies(shearjam_tests shearjam)
target_compile_definitions(shearjam_tests PRIVATE
  SHEARJAM_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/tests/data"
  SHEARJAM_BINARY="$<TARGET_FILE_DIR:shearjam_tests>/shearjam")
include(GoogleTest)
gtest_discover_tests(shearjam_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The stability suite: hard cases that must stay numerically stable (ctest -L stability).
file(GLOB SHEARJAM_STABILITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/stability/*.cpp)
add_executable(shearjam_stability_tests ${SHEARJAM_STABILITY_SOURCES})
target_link_libraries(shearjam_stability_tests PRIVATE shearjam_app GTest::gtest GTest::gtest_main)
gtest_discover_tests(shearjam_stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS stability)

# The paper's figures from a real run and sweep (Debian's python3-matplotlib, scripts/install-deps.sh).
add_test(NAME Figures.EveryFigureFromARunAndASweep
         COMMAND ${CMAKE_SOURCE_DIR}/tests/figures_test.sh $<TARGET_FILE:shearjam> ${CMAKE_SOURCE_DIR})
set_tests_properties(Figures.EveryFigureFromARunAndASweep PROPERTIES TIMEOUT 600)

# docs/validation.md's tables and figures from one command, on a small sweep and on the shipped tables.
add_test(NAME Validation.ReportFromASweepAndTheShippedTables
         COMMAND ${CMAKE_SOURCE_DIR}/tests/validation_report_test.sh $<TARGET_FILE:shearjam> ${CMAKE_SOURCE_DIR})
set_tests_properties(Validation.ReportFromASweepAndTheShippedTables PROPERTIES TIMEOUT 600)

# Layers that hold: no include points down the table of docs/architecture.md.
add_test(NAME Architecture.IncludesRespectTheLayers
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/layering_test.py ${CMAKE_SOURCE_DIR})

# The smoke sweep as a job array on a real single-node Slurm (Debian's slurm-wlm and munge; root).
add_test(NAME Slurm.SweepRunsAsAJobArray
         COMMAND ${CMAKE_SOURCE_DIR}/tests/slurm_sweep_test.sh $<TARGET_FILE:shearjam> ${CMAKE_SOURCE_DIR})
set_tests_properties(Slurm.SweepRunsAsAJobArray PROPERTIES TIMEOUT 900 RUN_SERIAL ON SKIP_RETURN_CODE 77 LABELS slurm)

if(SHEARJAM_BENCH)
  find_package(benchmark QUIET)
  file(GLOB SHEARJAM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  if(benchmark_FOUND AND SHEARJAM_BENCH_SOURCES)
    add_executable(shearjam_bench ${SHEARJAM_BENCH_SOURCES})
    target_link_libraries(shearjam_bench PRIVATE shearjam_app benchmark::benchmark)  # the fixture builds scenes as users do (tests/UserDefaults.hpp)
  endif()
endif()
