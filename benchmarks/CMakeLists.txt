# Google Benchmark programs (not tests: timings belong here, not in CTest).
add_executable(engine_benchmarks engine_benchmarks.cpp)
target_link_libraries(engine_benchmarks PRIVATE sssp_engine benchmark::benchmark)
target_compile_definitions(engine_benchmarks PRIVATE SSSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Counted operator new for BM_WarmWorkerCase's allocations per case.
target_sources(engine_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)

add_executable(sweep_benchmarks sweep_benchmarks.cpp)
target_link_libraries(sweep_benchmarks PRIVATE sssp_sweep benchmark::benchmark)
target_compile_definitions(sweep_benchmarks PRIVATE SSSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The results store at scale (a plain program: it builds one large database).
add_executable(store_benchmark store_benchmark.cpp)
target_link_libraries(store_benchmark PRIVATE sssp_sweep)
target_compile_definitions(store_benchmark PRIVATE SSSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The start-up floor sssp --version is measured against (scripts/bench): a
# bare program loading the same shared libraries.
add_executable(startup_floor startup_floor.cpp)
target_link_libraries(startup_floor PRIVATE TBB::tbb SQLite::SQLite3)
