include(Catch)
add_library(pdr_test_main STATIC test_main.cpp)
target_link_libraries(pdr_test_main PUBLIC Catch2::Catch2)

# What each folder's tests link: the folder itself plus what its fixtures read (JSON references,
# real recordings), so one folder's tests build while another folder is under work.
set(deps_engine pdr::engine pdr::datasets nlohmann_json::nlohmann_json)
set(deps_stats pdr::stats pdr::datasets nlohmann_json::nlohmann_json)
set(deps_datasets pdr::datasets pdr::catalog nlohmann_json::nlohmann_json PkgConfig::MATIO)  # matio writes bad-input fixtures
set(deps_reports pdr::reports nlohmann_json::nlohmann_json)
set(deps_experiments pdr::experiments PkgConfig::MATIO)
set(deps_cli pdr::experiments PkgConfig::MATIO)
set(deps_docs "")  # README.md and docs/: files only

# Catch tests of `target` as CTest tests named "<prefix>: ...", labelled `label`, and the [shared]
# ones (they read the real walks of PDR_SHARED_DIR) also `shared`. The labels are set by a file
# CTest reads after the discovered tests (catch_discover_tests' PROPERTIES cannot carry a list).
function(pdr_discover_tests target prefix label)
  # --warn NoTests: a name CTest cannot pass whole (a ";" splits it) must fail, not run nothing.
  catch_discover_tests(${target} TEST_SPEC "~[shared]" TEST_PREFIX "${prefix}: " TEST_LIST ${target}_local
                       EXTRA_ARGS --warn NoTests)
  catch_discover_tests(${target} TEST_SPEC "[shared]" TEST_PREFIX "${prefix}: " TEST_LIST ${target}_shared
                       EXTRA_ARGS --warn NoTests)
  set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
  file(WRITE "${labels_file}"
    "foreach(t IN LISTS ${target}_local)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS ${label})\nendforeach()\n"
    "foreach(t IN LISTS ${target}_shared)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${label};shared\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
endfunction()

function(pdr_test_executable name srcs)
  add_executable(test_${name} ${srcs})
  target_include_directories(test_${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(test_${name} PRIVATE pdr_test_main ${deps_${name}} pdr::options)
  target_compile_definitions(test_${name} PRIVATE PDR_SHARED_DIR="${PDR_SHARED_DIR}" PDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# One test executable per source folder; tests/<folder>/<unit>_test.cpp mirrors <folder>/<unit>.
# Files that run the pdrbench binary (run_pdrbench, spawn_pdrbench) go into test_cli instead, labelled `cli`.
set(cli_srcs "")
foreach(folder engine stats datasets reports experiments docs)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp")
  set(unit_srcs "")
  foreach(f ${srcs})
    file(STRINGS "${f}" spawns REGEX "(run|spawn)_pdrbench\\(")
    if(spawns)
      list(APPEND cli_srcs "${f}")
    else()
      list(APPEND unit_srcs "${f}")
    endif()
  endforeach()
  if(NOT unit_srcs)
    continue()
  endif()
  pdr_test_executable(${folder} "${unit_srcs}")
  pdr_discover_tests(test_${folder} "${folder}" "${folder}")
endforeach()

pdr_test_executable(cli "${cli_srcs}")
target_compile_definitions(test_cli PRIVATE PDRBENCH_EXE="$<TARGET_FILE:pdrbench>")
add_dependencies(test_cli pdrbench)
pdr_discover_tests(test_cli "cli" "cli")

# The sweep scripts end to end (a stand-in sbatch; GNU parallel), and the install of the binary
# and its configs run from another folder.
foreach(script slurm_sweep parallel_sweep)
  add_test(NAME "cli: experiments/scripts/${script}.sh"
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/experiments/scripts/${script}_test.sh"
                   "$<TARGET_FILE:pdrbench>" "${PROJECT_SOURCE_DIR}")
  set_tests_properties("cli: experiments/scripts/${script}.sh" PROPERTIES LABELS "cli;scripts" SKIP_RETURN_CODE 77)
endforeach()
add_test(NAME "cli: cmake --install, then the installed pdrbench from another folder"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cmake/install_test.sh" "${PROJECT_BINARY_DIR}")
set_tests_properties("cli: cmake --install, then the installed pdrbench from another folder" PROPERTIES LABELS "cli;install")

# The template of docs/adding-an-algorithm.md, compiled as a new algorithm file would be and put
# through the shared battery (registry_test.cpp with the template's factory in place of the
# registry's), so the documented template cannot rot.
add_executable(test_algorithm_template engine/registry_test.cpp "${PROJECT_SOURCE_DIR}/docs/adding-an-algorithm/my_filter.cpp")
target_include_directories(test_algorithm_template PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_algorithm_template PRIVATE pdr_test_main ${deps_engine} pdr::options)
target_compile_definitions(test_algorithm_template PRIVATE PDR_BATTERY_FACTORY=make_my_filter)
catch_discover_tests(test_algorithm_template TEST_SPEC "[battery]" TEST_PREFIX "template: " EXTRA_ARGS --warn NoTests
                     PROPERTIES LABELS engine)
add_test(NAME "cli: experiments/scripts/results.sh replaces only the marked blocks of a page, a failed run none"
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/experiments/scripts/results_test.sh" "$<TARGET_FILE:pdrbench>")
set_tests_properties("cli: experiments/scripts/results.sh replaces only the marked blocks of a page, a failed run none"
                     PROPERTIES LABELS "cli;scripts")

# Every C++ file in the project's format (.clang-format), judged by Debian 12's clang-format 14.
find_program(PDR_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(PDR_CLANG_FORMAT)
  set(format_srcs "")
  foreach(folder engine stats datasets reports experiments tests)
    file(GLOB_RECURSE folder_srcs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${folder}/*.cpp" "${PROJECT_SOURCE_DIR}/${folder}/*.hpp")
    list(APPEND format_srcs ${folder_srcs})
  endforeach()
  list(APPEND format_srcs "${PROJECT_SOURCE_DIR}/docs/adding-an-algorithm/my_filter.cpp")
  add_test(NAME "format: every C++ file is as .clang-format writes it"
           COMMAND ${PDR_CLANG_FORMAT} --dry-run --Werror ${format_srcs})
  set_tests_properties("format: every C++ file is as .clang-format writes it" PROPERTIES LABELS "docs")
else()
  message(STATUS "clang-format not found: the format test is not run (apt-get install clang-format)")
endif()
