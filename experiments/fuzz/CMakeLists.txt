# libFuzzer targets, built only with -DPDR_BUILD_FUZZERS=ON and clang:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DPDR_BUILD_FUZZERS=ON \
#         -DPDR_BUILD_TESTS=OFF -DPDR_BUILD_BENCHMARKS=OFF
#   ninja -C build-fuzz fuzz_iez_csv fuzz_csv_format fuzz_sweep_config fuzz_mat_file
#   build-fuzz/fuzz_iez_csv -max_len=4096 -timeout=10 experiments/fuzz/corpus/iez_csv
# Every pdrbench target gets coverage instrumentation and ASan+UBSan, so a finding in any
# library aborts the run with a reproducer file.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PDR_BUILD_FUZZERS needs clang: -DCMAKE_CXX_COMPILER=clang++")
endif()
target_compile_options(pdr_options INTERFACE -fsanitize=fuzzer-no-link)
if(NOT PDR_SANITIZE)
  target_compile_options(pdr_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(pdr_options INTERFACE -fsanitize=address,undefined)
endif()

# fuzz_<target> from <target>_fuzz.cpp, linked to the one library it exercises.
function(pdr_fuzzer target lib)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${lib} pdr::options)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
endfunction()
pdr_fuzzer(iez_csv pdr::datasets)
pdr_fuzzer(csv_format pdr::datasets)
pdr_fuzzer(sweep_config pdr::experiments)
pdr_fuzzer(mat_file pdr::experiments)
