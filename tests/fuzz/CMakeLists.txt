# libFuzzer targets (clang only), one per reader: scripts/fuzz builds and runs
# them over the seed corpus in tests/fuzz/corpus/<target>/ (the regression
# inputs of past crashes among the seeds). They link the readers alone, not
# the physics: the study and expectations readers' own sources are compiled
# in, so that a fuzz build is a tenth of a full one.
foreach(target deck_fuzzer json_case_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sssp_engine_input)
endforeach()
add_executable(study_fuzzer study_fuzzer.cpp ${PROJECT_SOURCE_DIR}/sweep/study/study.cpp)
target_link_libraries(study_fuzzer PRIVATE sssp_engine_input)
add_executable(expectations_fuzzer expectations_fuzzer.cpp
  ${PROJECT_SOURCE_DIR}/sweep/analysis/expectations.cpp
  ${PROJECT_SOURCE_DIR}/sweep/analysis/sensitivity.cpp
  ${PROJECT_SOURCE_DIR}/sweep/store/case_status.cpp
  ${PROJECT_SOURCE_DIR}/sweep/store/sqlite.cpp
  ${PROJECT_SOURCE_DIR}/engine/report/csv_writer.cpp)
target_link_libraries(expectations_fuzzer PRIVATE sssp_engine_input SQLite::SQLite3)
foreach(target deck_fuzzer json_case_fuzzer study_fuzzer expectations_fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
