include(Catch)
add_library(pdr_test_main STATIC test_main.cpp)
target_link_libraries(pdr_test_main PUBLIC Catch2::Catch2)

# What each folder's tests link: the folder itself plus what its fixtures read (JSON references,
# real recordings), so one folder's tests build while another folder is under work.
set(deps_engine pdr::engine pdr::datasets nlohmann_json::nlohmann_json)
set(deps_stats pdr::stats pdr::datasets nlohmann_json::nlohmann_json)
set(deps_datasets pdr::datasets nlohmann_json::nlohmann_json PkgConfig::MATIO)  # matio writes bad-input fixtures
set(deps_reports pdr::reports nlohmann_json::nlohmann_json)
set(deps_experiments pdr::experiments PkgConfig::MATIO)
set(deps_docs "")  # README.md and docs/: files only

# One test executable per source folder; tests/<folder>/<unit>_test.cpp mirrors <folder>/<unit>.
foreach(folder engine stats datasets reports experiments docs)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp")
  if(NOT srcs)
    continue()
  endif()
  add_executable(test_${folder} ${srcs})
  target_include_directories(test_${folder} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(test_${folder} PRIVATE pdr_test_main ${deps_${folder}} pdr::options)
  target_compile_definitions(test_${folder} PRIVATE
    PDR_SHARED_DIR="${PDR_SHARED_DIR}" PDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDRBENCH_EXE="$<TARGET_FILE:pdrbench>")
  if(folder STREQUAL "experiments")  # end-to-end tests run the built pdrbench
    add_dependencies(test_${folder} pdrbench)
  endif()
  catch_discover_tests(test_${folder} TEST_PREFIX "${folder}: ")
endforeach()
