# Dataset descriptions (configs/datasets/*.yaml, a user's anywhere) and format files in YAML,
# read at run time into the datasets' own types.
file(GLOB catalog_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(pdr_catalog STATIC ${catalog_srcs})
add_library(pdr::catalog ALIAS pdr_catalog)
target_include_directories(pdr_catalog PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(pdr_catalog PUBLIC pdr::datasets yaml-cpp PRIVATE pdr::options)
# The source tree's configs/datasets is the last place searched (dataset_catalog.hpp), after an
# installed copy.
set_property(SOURCE dataset_catalog.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  PDR_SOURCE_CATALOG="${PROJECT_SOURCE_DIR}/configs/datasets")
