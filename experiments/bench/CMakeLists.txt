# Throughput benchmarks (docs/results/speed.md): `cmake --build build --target pdr_bench && ./build/pdr_bench`.
find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(pdr_bench ${bench_srcs})
target_link_libraries(pdr_bench PRIVATE pdr::experiments benchmark::benchmark pdr::options)
target_compile_definitions(pdr_bench PRIVATE PDR_SHARED_DIR="${PDR_SHARED_DIR}" PDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(pdr_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
