pdr_library(datasets DEPS pdr::engine)
target_link_libraries(pdr_datasets PRIVATE PkgConfig::MATIO)  # mat_file.cpp only
