# The runner library (what the CLI, the Python module and the benchmarks share) and the pdrbench
# executable (experiments/cli, its own target: the library holds no CLI code).
file(GLOB_RECURSE runner_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER runner_srcs EXCLUDE REGEX ".*/cli/.*")
list(FILTER runner_srcs EXCLUDE REGEX ".*/bench/.*")
list(FILTER runner_srcs EXCLUDE REGEX ".*/fuzz/.*")
list(FILTER runner_srcs EXCLUDE REGEX ".*/python/.*")
add_library(pdr_experiments STATIC ${runner_srcs})
add_library(pdr::experiments ALIAS pdr_experiments)
target_include_directories(pdr_experiments PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(pdr_experiments
  PUBLIC pdr::engine pdr::datasets pdr::catalog pdr::stats pdr::reports
         nlohmann_json::nlohmann_json yaml-cpp TBB::tbb Threads::Threads
  PRIVATE pdr::options)
target_compile_definitions(pdr_experiments PRIVATE PDR_VERSION="${PROJECT_VERSION}")
set_source_files_properties(shipped_configs.cpp PROPERTIES
  COMPILE_DEFINITIONS "PDR_SOURCE_CONFIGS_DIR=\"${PROJECT_SOURCE_DIR}/configs\"")

file(GLOB cli_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(pdrbench ${cli_srcs})
target_link_libraries(pdrbench PRIVATE pdr::experiments CLI11::CLI11 pdr::options)
target_compile_definitions(pdrbench PRIVATE PDR_VERSION="${PROJECT_VERSION}")
set_target_properties(pdrbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

if(PDR_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(PDR_PYTHON_ENABLED)
  add_subdirectory(python)
endif()

if(PDR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

