# libFuzzer targets (clang only): scripts/fuzz builds and runs them.
add_executable(namelist_fuzzer namelist_fuzzer.cpp)
target_link_libraries(namelist_fuzzer PRIVATE sssp_engine)
target_link_options(namelist_fuzzer PRIVATE -fsanitize=fuzzer)
