add_library(sssp_test_support STATIC support/expect_close.cpp support/test_paths.cpp
  support/original_listing.cpp
  support/allocation_counter.cpp support/schema_agreement.cpp support/child_process.cpp
  support/stored_rows.cpp)
target_include_directories(sssp_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sssp_test_support PUBLIC GTest::gtest sssp_engine SQLite::SQLite3)
target_compile_definitions(sssp_test_support PUBLIC
  SSSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SSSP_CLI_PATH="$<TARGET_FILE:sssp>")
add_dependencies(sssp_test_support sssp)

# The parameter tables as text, for the test that holds the compiled tables
# equal to a parse of them.
sssp_embed_text(SSSP_TEST_PARAMETER_TABLES sssp::testing::tables
  ${PROJECT_SOURCE_DIR}/engine/model/parameters_data1.csv
  ${PROJECT_SOURCE_DIR}/engine/model/parameters_data2.csv
  ${PROJECT_SOURCE_DIR}/engine/model/parameters_data3.csv
  ${PROJECT_SOURCE_DIR}/engine/atmosphere/patrick-1963-atmosphere.csv)
sssp_test(model_test
  SOURCES engine/model/parameter_registry_test.cpp engine/model/case_input_test.cpp
          engine/model/validation_test.cpp ${SSSP_TEST_PARAMETER_TABLES}
  LIBS sssp_engine LABELS unit)
sssp_test(input_test
  SOURCES engine/input/namelist_test.cpp engine/input/deck_test.cpp
          engine/input/json_case_test.cpp engine/input/round_trip_test.cpp
          engine/input/input_hardening_test.cpp
  LIBS sssp_engine LABELS unit)
sssp_test(sweep_test
  SOURCES sweep/identity/case_identity_test.cpp sweep/study/study_test.cpp
          sweep/runner/study_runner_test.cpp
          sweep/distributed/outcome_wire_test.cpp
          sweep/store/schema_test.cpp support/thread_sanitizer_scope.cpp
          sweep/store/migration_test.cpp
          sweep/study/study_limits_test.cpp sweep/study/stored_delta_test.cpp
          sweep/store/sqlite_test.cpp
          sweep/store/parts_test.cpp
  LIBS sssp_sweep LABELS unit)
sssp_test(sweep_cli_test
  SOURCES sweep/cli/study_cli_test.cpp sweep/study/study_schema_test.cpp
          sweep/study/shard_test.cpp
          sweep/study/study_hardening_test.cpp
  LIBS sssp_sweep LABELS cli)
# The store against foreign files, reused pids and mixed results (issue 26).
sssp_test(store_hardening_test
  SOURCES sweep/store/hardening_test.cpp
  LIBS sssp_sweep LABELS cli)
sssp_test(analysis_test
  SOURCES sweep/analysis/sensitivity_test.cpp sweep/analysis/trade_test.cpp
          sweep/analysis/sampled_test.cpp
          sweep/analysis/export_test.cpp
  LIBS sssp_sweep LABELS unit)
# Stored status words, metric constraints and the Pareto front (sssp best,
# the report's shading and the optimizer share them).
sssp_test(decision_primitives_test
  SOURCES sweep/analysis/decision_primitives_test.cpp
  LIBS sssp_sweep LABELS unit)
# Optimize studies (issue 29, docs/optimize.md): the design, the verification
# problems on the exact synthesis, the CLI, a kill -9 and resume.
sssp_test(optimize_test
  SOURCES sweep/optimize/design_test.cpp sweep/optimize/engine_test.cpp
          sweep/optimize/failures_test.cpp sweep/optimize/cli_test.cpp
          sweep/optimize/shards_test.cpp
  LIBS sssp_sweep TBB::tbb LABELS cli)
# The four-variable verification: the shipped Convair study against a
# 10,000-point Latin hypercube of the same bounds (docs/optimize.md).
# Labels: cli, and slow (about 30 s on two cores).
sssp_test(optimize_lhs_test
  SOURCES sweep/optimize/lhs_test.cpp
  LIBS sssp_sweep LABELS cli slow)
sssp_test(analysis_cli_test
  SOURCES sweep/analysis/check_test.cpp sweep/analysis/schema_test.cpp
  LIBS sssp_sweep LABELS cli)
# The study reader and the decision commands (sensitivity of a sampled study,
# trade --at, best, pareto, grid effects) end to end on real studies, against
# SQL on their databases (issue 28).
sssp_test(analysis_decision_test
  SOURCES sweep/analysis/decision_test.cpp
  LIBS sssp_sweep LABELS cli)
# Main effects and interaction shares of a grid against their formulas.
sssp_test(grid_effects_test
  SOURCES sweep/analysis/grid_effects_test.cpp
  LIBS sssp_sweep LABELS unit)
# A real 2,000-case synthesis study killed with SIGKILL and resumed; its export
# against sqlite3 (scripts/bench runs the same on 100,000 cases).
add_test(NAME StoreSoak.TwoThousandCasesKilledResumedAndExported
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/store-soak 2000 2 ${CMAKE_CURRENT_BINARY_DIR}/store-soak
          $<TARGET_FILE:sssp>)
set_tests_properties(StoreSoak.TwoThousandCasesKilledResumedAndExported PROPERTIES
  LABELS cli TIMEOUT 600)

sssp_test(cli_test
  SOURCES sweep/cli/cli_test.cpp sweep/cli/schema_agreement_test.cpp
          sweep/cli/hostile_input_test.cpp
          sweep/cli/input_hardening_test.cpp
  LIBS sssp_engine LABELS cli)
# What commands write and how they stop: outputs never over an input, whole or
# not at all; signals, the report's browser and check's scratch database.
sssp_test(cli_outputs_test
  SOURCES sweep/cli/outputs_test.cpp sweep/cli/signals_test.cpp sweep/cli/output_file_test.cpp
          ${PROJECT_SOURCE_DIR}/sweep/cli/output_file.cpp
  LIBS sssp_sweep LABELS cli)


# The allocations of a study case's identity and inputs (counting operator
# new): not in sweep_test, which the ThreadSanitizer build links without it.
sssp_test(identity_allocation_test
  SOURCES sweep/identity/allocation_test.cpp sweep/study/stored_delta_allocation_test.cpp
  LIBS sssp_sweep LABELS unit)
# The architecture as tests: the layer table every include of engine/ and sweep/
# keeps, and the public headers that stand on their own (docs/architecture.md).
sssp_test(architecture_test
  SOURCES architecture/layers_test.cpp architecture/public_headers_test.cpp
    architecture/function_length_test.cpp architecture/test_layout_test.cpp
  LABELS unit)
target_compile_definitions(architecture_test PRIVATE
  SSSP_PUBLIC_HEADER_LIST="${PROJECT_BINARY_DIR}/sssp_public_headers.txt")

# Engine subsystems register their own tests (tests/engine/<subsystem>/CMakeLists.txt),
# each listed: a folder that goes missing fails the configure step.
foreach(subsystem math earth atmosphere trajectory weights synthesis report version)
  add_subdirectory(engine/${subsystem})
endforeach()

# sssp-mpi end to end, where MPI and mpirun are present.
if(SSSP_HAVE_MPI)
  find_program(SSSP_MPIRUN NAMES mpirun mpiexec)
  if(SSSP_MPIRUN)
    sssp_test(mpi_study_test SOURCES sweep/distributed/mpi_study_test.cpp LIBS SQLite::SQLite3 LABELS cli)
    target_compile_definitions(mpi_study_test PRIVATE SSSP_MPIRUN="${SSSP_MPIRUN}"
                               SSSP_MPI_CLI="$<TARGET_FILE:sssp-mpi>")
    add_dependencies(mpi_study_test sssp-mpi)
  endif()
endif()

# The installed tree, the exported package and the .deb.
add_subdirectory(package)

# The report's histograms and whole-grid figures, its constraint count and
# Pareto front against SQL over a real grid (issue 28).
sssp_test(html_report_test
  SOURCES sweep/report/html_report_test.cpp
          sweep/report/study_table_test.cpp
          sweep/report/carpet_labels_test.cpp
  LIBS sssp_sweep LABELS cli)
# `sssp report` rendered in headless Chromium (tests/browser; scripts/setup
# installs chromium and puppeteer-core). Screenshots of every figure land in
# build/report-screenshots for a developer to look at.
add_test(NAME report_browser_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_browser_test.sh
          $<TARGET_FILE:sssp> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/report-screenshots)
set_tests_properties(report_browser_test PROPERTIES LABELS "cli;browser" TIMEOUT 300)

# `import sssp` (sweep/python, docs/python.md): the pytest suite, the examples,
# each writing a figure that must exist, and the module installed and imported.
if(SSSP_BUILD_PYTHON)
  set(sssp_python_env "PYTHONPATH=${SSSP_PYTHON_BUILD_PATH}" "SSSP_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "SSSP_CLI=$<TARGET_FILE:sssp>" "PYTHONDONTWRITEBYTECODE=1" "MPLBACKEND=Agg")
  foreach(suite engine errors study analysis)
    add_test(NAME python.${suite}
      COMMAND ${SSSP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider --strict-markers
              ${CMAKE_CURRENT_SOURCE_DIR}/sweep/python/test_${suite}.py
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python.${suite} PROPERTIES LABELS "python;unit" TIMEOUT 600
                         ENVIRONMENT "${sssp_python_env}")
  endforeach()
  foreach(example payload_sweep glow_vs_thrust study_response_surface)
    add_test(NAME python.example.${example}
      COMMAND ${SSSP_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep/python/run_example.py
              ${PROJECT_SOURCE_DIR}/sweep/python/examples/${example}.py
              ${CMAKE_CURRENT_BINARY_DIR}/python-examples/python-${example}.png
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python.example.${example} PROPERTIES LABELS "python" TIMEOUT 600
                         ENVIRONMENT "${sssp_python_env}")
  endforeach()
  add_test(NAME python.install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/python-install-test
            -DPYTHON=${SSSP_PYTHON_EXECUTABLE} -DSITE_DIR=${SSSP_PYTHON_INSTALL_DIR}
            -DDEB_SITE_DIR=${SSSP_PYTHON_DEB_INSTALL_DIR} -DCPACK=${CMAKE_CPACK_COMMAND}
            -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep/python/install_test.cmake)
  set_tests_properties(python.install PROPERTIES LABELS "python;package" TIMEOUT 600)
endif()
