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

# JSON_DIAGNOSTICS: a wrong member in a file read back names its JSON path (/finished_stages/0/Z).
# Every translation unit that sees nlohmann/json must agree on it.
add_compile_definitions(JSON_DIAGNOSTICS=1)

# The layers of docs/architecture.md, one static library each (tests/layering_test.py checks that this
# graph and the document's table agree). A layer names the layers it USES; its sources see the
# headers of those layers and of what they use in turn, and of no other: each layer compiles against
# its own include tree in the build folder (links to include/shearjam/<layer>), so an include of a
# layer it may not use fails to compile (tests/layer_build_test.sh shows it).
function(shearjam_layer name)
  cmake_parse_arguments(L "" "" "USES;LINKS;SOURCES" ${ARGN})
  set(visible ${name})
  set(deps)
  foreach(dep IN LISTS L_USES)
    get_property(seen GLOBAL PROPERTY SHEARJAM_LAYER_SEES_${dep})
    if(NOT seen)
      message(FATAL_ERROR "layer ${name} uses ${dep}, which is not declared before it")
    endif()
    list(APPEND visible ${seen})
    list(APPEND deps shearjam_${dep})
  endforeach()
  list(REMOVE_DUPLICATES visible)
  set_property(GLOBAL PROPERTY SHEARJAM_LAYER_SEES_${name} ${visible})
  set(tree ${CMAKE_BINARY_DIR}/layers/${name})
  file(REMOVE_RECURSE ${tree})
  file(MAKE_DIRECTORY ${tree}/shearjam)
  foreach(layer IN LISTS visible)
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/include/shearjam/${layer} ${tree}/shearjam/${layer} SYMBOLIC)
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  list(REMOVE_ITEM sources ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
  add_library(shearjam_${name} STATIC ${sources} ${L_SOURCES})
  target_include_directories(shearjam_${name} PRIVATE ${tree})
  target_link_libraries(shearjam_${name} PUBLIC ${deps} ${L_LINKS})
endfunction()

# Version string for outputs (git describe when available), in one generated file.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SHEARJAM_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SHEARJAM_GIT_DESCRIBE)
  set(SHEARJAM_GIT_DESCRIBE "${PROJECT_VERSION}")
endif()
configure_file(${CMAKE_SOURCE_DIR}/cmake/Version.cpp.in ${CMAKE_BINARY_DIR}/generated/Version.cpp @ONLY)

shearjam_layer(core SOURCES ${CMAKE_BINARY_DIR}/generated/Version.cpp)
shearjam_layer(geometry USES core)
shearjam_layer(linalg USES core LINKS ${KLU_LIBRARY} ${CHOLMOD_LIBRARY} ${AMD_LIBRARY} Eigen3::Eigen)
target_include_directories(shearjam_linalg PUBLIC ${KLU_INCLUDE_DIR})
shearjam_layer(physics USES core geometry LINKS Eigen3::Eigen)
shearjam_layer(integrate USES core
               LINKS SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsolklu Eigen3::Eigen)
shearjam_layer(dynamics USES core geometry linalg physics integrate)
shearjam_layer(analysis USES core geometry)
shearjam_layer(protocol USES core integrate dynamics analysis)
shearjam_layer(io USES core LINKS nlohmann_json::nlohmann_json)
shearjam_layer(casefile USES core io LINKS Boost::program_options)
shearjam_layer(run USES core io casefile analysis protocol)
shearjam_layer(sweep USES run)
shearjam_layer(analyse USES run)
shearjam_layer(cli USES run sweep analyse)

# The command line: main() alone; the commands are libraries so the tests can drive them directly.
add_executable(shearjam ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
target_include_directories(shearjam PRIVATE ${CMAKE_BINARY_DIR}/layers/cli)
target_link_libraries(shearjam PRIVATE shearjam_cli)

# Tests and benchmarks see every layer.
add_library(shearjam_all INTERFACE)
target_include_directories(shearjam_all INTERFACE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(shearjam_all INTERFACE shearjam_cli)

enable_testing()
file(GLOB SHEARJAM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
add_executable(shearjam_tests ${SHEARJAM_TEST_SOURCES})
target_link_libraries(shearjam_tests PRIVATE shearjam_all GTest::gtest GTest::gtest_main)
add_dependencies(shearjam_tests shearjam)
# The tests' own code needs no -O3 (the layers they drive keep it): -O1 compiles the largest test
# file in 20 s against 32 s, and CI builds every test twice (Release and the sanitizers).
target_compile_options(shearjam_tests PRIVATE $<$<CONFIG:Release>:-O1>)
target_compile_definitions(shearjam_tests PRIVATE
  SHEARJAM_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/tests/data"
  SHEARJAM_BINARY="$<TARGET_FILE_DIR:shearjam_tests>/shearjam")
include(GoogleTest)
gtest_discover_tests(shearjam_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The stability suite: hard cases that must stay numerically stable (ctest -L stability).
file(GLOB SHEARJAM_STABILITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/stability/*.cpp)
add_executable(shearjam_stability_tests ${SHEARJAM_STABILITY_SOURCES})
target_link_libraries(shearjam_stability_tests PRIVATE shearjam_all GTest::gtest GTest::gtest_main)
target_compile_options(shearjam_stability_tests PRIVATE $<$<CONFIG:Release>:-O1>)
gtest_discover_tests(shearjam_stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS stability)

# The paper's figures from a real run and sweep (Debian's python3-matplotlib, scripts/install-deps.sh).
add_test(NAME Figures.EveryFigureFromARunAndASweep
         COMMAND ${CMAKE_SOURCE_DIR}/tests/figures_test.sh $<TARGET_FILE:shearjam> ${CMAKE_SOURCE_DIR})
set_tests_properties(Figures.EveryFigureFromARunAndASweep PROPERTIES TIMEOUT 600)

# docs/validation.md's tables and figures from one command, on a small sweep and on the shipped tables.
add_test(NAME Validation.ReportFromASweepAndTheShippedTables
         COMMAND ${CMAKE_SOURCE_DIR}/tests/validation_report_test.sh $<TARGET_FILE:shearjam> ${CMAKE_SOURCE_DIR})
set_tests_properties(Validation.ReportFromASweepAndTheShippedTables PROPERTIES TIMEOUT 600)

# docs/validation/reloading/README.md's table from its shipped sweep tables.
add_test(NAME Validation.ReloadingTableFromTheShippedTables
         COMMAND ${CMAKE_SOURCE_DIR}/tests/reloading_tables_test.sh ${CMAKE_SOURCE_DIR})

# Layers that hold: the build's graph is docs/architecture.md's, and no include leaves it.
add_test(NAME Architecture.IncludesRespectTheLayers
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/layering_test.py ${CMAKE_SOURCE_DIR})
# ... and the build enforces it: two probes compiled as sources of the integrate layer.
foreach(probe allowed:integrate_sees_core upward:integrate_sees_physics)
  string(REPLACE ":" ";" probe ${probe})
  list(GET probe 0 kind)
  list(GET probe 1 file)
  add_library(shearjam_layer_probe_${kind} OBJECT EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/tests/layering/${file}.cpp)
  target_include_directories(shearjam_layer_probe_${kind} PRIVATE ${CMAKE_BINARY_DIR}/layers/integrate)
  target_link_libraries(shearjam_layer_probe_${kind} PRIVATE shearjam_integrate)
endforeach()
add_test(NAME Architecture.AnUpwardIncludeFailsToCompile
         COMMAND ${CMAKE_SOURCE_DIR}/tests/layer_build_test.sh ${CMAKE_BINARY_DIR})

# The smoke sweep as a job array on a real single-node Slurm (Debian's slurm-wlm and munge; root).
add_test(NAME Slurm.SweepRunsAsAJobArray
         COMMAND ${CMAKE_SOURCE_DIR}/tests/slurm_sweep_test.sh $<TARGET_FILE:shearjam> ${CMAKE_SOURCE_DIR})
set_tests_properties(Slurm.SweepRunsAsAJobArray PROPERTIES TIMEOUT 900 RUN_SERIAL ON SKIP_RETURN_CODE 77 LABELS slurm)

if(SHEARJAM_BENCH)
  find_package(benchmark QUIET)
  file(GLOB SHEARJAM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  if(benchmark_FOUND AND SHEARJAM_BENCH_SOURCES)
    add_executable(shearjam_bench ${SHEARJAM_BENCH_SOURCES})
    target_link_libraries(shearjam_bench PRIVATE shearjam_all benchmark::benchmark)  # the fixture builds scenes as users do (tests/UserDefaults.hpp)
  endif()
endif()
