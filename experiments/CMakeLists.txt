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
  PUBLIC pdr::engine pdr::datasets pdr::stats pdr::reports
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

# The dataset catalog (configs/datasets/*.yaml) is compiled in, so `pdrbench datasets` and sweep
# configs naming a dataset work from any folder; each file is parsed (and checked) at first use.
file(GLOB catalog_yaml CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/configs/datasets/*.yaml")
set(PDR_CATALOG_ENTRIES "")
foreach(f ${catalog_yaml})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${f}")
  get_filename_component(fname "${f}" NAME)
  file(READ "${f}" ftext)
  string(APPEND PDR_CATALOG_ENTRIES "    {\"${fname}\", R\"PDRYAML(${ftext})PDRYAML\"},\n")
endforeach()
configure_file(dataset_catalog_data.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/dataset_catalog_data.cpp" @ONLY)
target_sources(pdr_experiments PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/dataset_catalog_data.cpp")
