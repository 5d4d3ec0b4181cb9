pdr_library(datasets DEPS pdr::engine EXCLUDE catalog)
target_link_libraries(pdr_datasets PRIVATE PkgConfig::MATIO)  # mat_file.cpp only
find_package(ZLIB REQUIRED)
target_link_libraries(pdr_datasets PRIVATE ZLIB::ZLIB)  # mat_layout.cpp: compressed MAT variables
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(pdr_datasets PRIVATE OpenSSL::Crypto)  # libssl-dev; file_digest.cpp: SHA-256 of dataset files

# The dataset descriptions and format files in YAML (datasets/catalog/): a target of its own, so
# the formats above read files without yaml-cpp.
add_subdirectory(catalog)
