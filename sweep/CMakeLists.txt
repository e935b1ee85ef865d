# sssp_sweep: studies, case identity, runner and results store; and the `sssp` CLI.
add_library(sssp_sweep
  identity/case_identity.cpp)
target_include_directories(sssp_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sssp_sweep PUBLIC sssp_engine TBB::tbb SQLite::SQLite3)

add_executable(sssp cli/main.cpp)
target_link_libraries(sssp PRIVATE sssp_sweep CLI11::CLI11)
# The CLI is built where the README says: build/sssp.
set_target_properties(sssp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
