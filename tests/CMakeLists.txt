include(Catch)
add_library(pdr_test_main STATIC test_main.cpp)
target_link_libraries(pdr_test_main PUBLIC Catch2::Catch2)

# One test executable per source folder; tests/<folder>/<unit>_test.cpp mirrors <folder>/<unit>.
foreach(folder engine stats datasets reports experiments)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp")
  if(NOT srcs)
    continue()
  endif()
  add_executable(test_${folder} ${srcs})
  target_include_directories(test_${folder} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(test_${folder} PRIVATE pdr_test_main pdr::experiments pdr::options)
  target_compile_definitions(test_${folder} PRIVATE
    PDR_SHARED_DIR="${PDR_SHARED_DIR}" PDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDRBENCH_EXE="$<TARGET_FILE:pdrbench>")
  add_dependencies(test_${folder} pdrbench)
  catch_discover_tests(test_${folder} TEST_PREFIX "${folder}: ")
endforeach()
