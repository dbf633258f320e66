cmake_minimum_required(VERSION 3.25)
project(tras_workbench VERSION 0.1.0 LANGUAGES C CXX)

# tras-workbench: tuning workbench for the INTECO Two Rotor Aero-dynamical System.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRAS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TRAS_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(TRAS_BUILD_FUZZERS "Build the libFuzzer harnesses (clang only; tests/fuzz)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUNDIALS 6 REQUIRED)
find_package(TBB REQUIRED)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)  # PkgConfig::MATIO (v5 and v7.3/HDF5)
find_package(ZLIB REQUIRED)  # miCOMPRESSED elements of MAT v5 files (src/config/mat_v5.cpp)
# MPI campaigns (src/cluster): on when an MPI is found; the build without it stays one process.
find_package(MPI COMPONENTS C QUIET)
option(TRAS_WITH_MPI "MPI campaigns (mpirun -n R tras tune ...; src/cluster)" ${MPI_C_FOUND})
if(TRAS_WITH_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "TRAS_WITH_MPI=ON but no MPI found (Debian: libopenmpi-dev openmpi-bin)")
endif()
message(STATUS "MPI campaigns (TRAS_WITH_MPI): ${TRAS_WITH_MPI}")

# Warnings for the project's own targets (not for dependencies).
add_library(tras_warnings INTERFACE)
target_compile_options(tras_warnings INTERFACE -Wall -Wextra -Wpedantic)

# The fuzzing build (clang): the project's libraries carry the fuzzer's coverage and the
# sanitizers, so the harnesses in tests/fuzz see inside the loaders. Eigen's heap path as in
# .ci/sanitize (the reason is given there).
if(TRAS_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(tuners)

if(TRAS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(TRAS_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "TRAS_BUILD_FUZZERS needs clang (CXX=clang++); no fuzzers built")
endif()
if(TRAS_BUILD_FUZZERS OR TRAS_BUILD_TESTS)
  add_subdirectory(tests/fuzz)  # fuzzers (clang) or their corpus replays in the suite
endif()

if(TRAS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# `cmake --install build --prefix P`: the tras command, the rig runtime (C++ headers and gain-file
# loader, C99 headers and library) and a pkg-config file, P/lib/pkgconfig/tras-runtime.pc.
install(TARGETS tras RUNTIME DESTINATION bin)
install(TARGETS tras_runtime_c tras_runtime_gainfile ARCHIVE DESTINATION lib)
install(FILES src/runtime/ccpidc.hpp src/runtime/dilqrc.hpp src/runtime/gain_file.hpp
              src/runtime/json.hpp src/runtime/sha256.hpp DESTINATION include/tras/runtime)
install(FILES src/runtime_c/tras_runtime.h src/runtime_c/tras_gains_header.h
        DESTINATION include/tras/runtime_c)
configure_file(cmake/tras-runtime.pc.in ${PROJECT_BINARY_DIR}/tras-runtime.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/tras-runtime.pc DESTINATION lib/pkgconfig)
