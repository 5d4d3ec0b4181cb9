cmake_minimum_required(VERSION 3.20)
project(pdrbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PDR_BUILD_TESTS "Build the Catch2 test suite" ON)
option(PDR_BUILD_BENCHMARKS "Build the Google Benchmark programs (pdr_bench; needs libbenchmark-dev)" OFF)
option(PDR_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(PDR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PDR_PYTHON "Build the pdrbench Python module when python3-dev and pybind11-dev are found" ON)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(PdrWarnings)
include(PdrPython)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)  # libmatio-dev: MAT v5 files (PyShoe)

# Where the real walks live unless a user says otherwise (never copied into the tree).
set(PDR_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Path to the shared/ folder with spec and datasets")

add_subdirectory(engine)
add_subdirectory(stats)
add_subdirectory(datasets)
add_subdirectory(reports)
add_subdirectory(experiments)

# cmake --install build --prefix P: P/bin/pdrbench, and the shipped configs (the sweeps and
# configs/datasets/*.yaml, the dataset descriptions) in P/share/pdrbench/configs, the folder
# pdrbench looks in relative to its own executable (experiments/shipped_configs.hpp).
include(GNUInstallDirs)
set(PDR_INSTALL_CONFIGS_DIR "${CMAKE_INSTALL_DATADIR}/pdrbench/configs")
install(TARGETS pdrbench RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT cli)
install(DIRECTORY configs/ DESTINATION "${PDR_INSTALL_CONFIGS_DIR}" COMPONENT cli)

if(PDR_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
