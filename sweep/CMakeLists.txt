# sssp_sweep: studies, case identity, runner and results store; and the `sssp` CLI.
sssp_embed_text(SSSP_EMBEDDED_SQL sssp::sweep::embedded
  ${PROJECT_SOURCE_DIR}/schemas/results.sql)

# The charting bundles the HTML report inlines (third_party/vega, npm).
sssp_embed_text(SSSP_EMBEDDED_VEGA sssp::sweep::vega_bundle
  ${PROJECT_SOURCE_DIR}/third_party/vega/vega.min.js
  ${PROJECT_SOURCE_DIR}/third_party/vega/vega-lite.min.js
  ${PROJECT_SOURCE_DIR}/third_party/vega/vega-embed.min.js)

add_library(sssp_sweep
  ${SSSP_EMBEDDED_SQL}
  ${SSSP_EMBEDDED_VEGA}
  identity/case_identity.cpp
  study/study.cpp
  study/sampling.cpp
  study/case_role.cpp
  study/expansion.cpp
  study/case_rows.cpp
  study/study_changes.cpp
  study/shard.cpp
  store/sqlite.cpp
  store/schema_migration.cpp
  store/results_store.cpp
  store/study_registry.cpp
  store/study_registration.cpp
  store/case_writer.cpp
  store/run_lease.cpp
  store/merge.cpp
  store/case_status.cpp
  store/study_reader.cpp
  runner/study_runner.cpp
  runner/progress_line.cpp
  distributed/outcome_wire.cpp
  analysis/results_reader.cpp
  analysis/sensitivity.cpp
  analysis/sampled_sensitivity.cpp
  analysis/trade.cpp
  analysis/constraint.cpp
  analysis/pareto.cpp
  analysis/grid_effects.cpp
  analysis/best.cpp
  analysis/expectations.cpp
  optimize/optimize_design.cpp
  optimize/optimizer.cpp
  optimize/optimizer_store.cpp
  report/charts.cpp
  report/label_placement.cpp
  report/name_units.cpp
  report/case_history.cpp
  report/html_report.cpp
  report/html_text.cpp
  report/optimize_section.cpp
  report/study_table.cpp
  analysis/export.cpp)
target_include_directories(sssp_sweep PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(sssp_sweep PROPERTIES EXPORT_NAME sweep)
add_library(sssp::sweep ALIAS sssp_sweep)
# oneTBB and SQLite are the sweep's own business: no public header includes
# them (sweep/store/sqlite.h declares sqlite3 forward). The static archive still
# needs them at link time, which the export says as $<LINK_ONLY:...>.
target_link_libraries(sssp_sweep PUBLIC sssp_engine PRIVATE TBB::tbb SQLite::SQLite3)
# NLopt is the optimizer's own business too (sweep/optimize/optimizer.cpp alone includes it).
target_link_libraries(sssp_sweep PRIVATE NLopt::nlopt)

add_executable(sssp cli/main.cpp cli/study_command.cpp cli/run_command.cpp
  cli/analysis_command.cpp cli/stop_signals.cpp cli/export_command.cpp
  cli/report_command.cpp cli/db_command.cpp cli/output_file.cpp
  cli/optimize_command.cpp
  cli/best_command.cpp)
target_link_libraries(sssp PRIVATE sssp_sweep CLI11::CLI11 TBB::tbb)
# The CLI is built where the README says: build/sssp.
set_target_properties(sssp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# sssp-mpi: a study across MPI ranks (Open MPI from Debian), when MPI is found.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_executable(sssp-mpi cli/mpi_main.cpp cli/stop_signals.cpp distributed/mpi_study.cpp
    cli/mpi_optimize.cpp cli/optimize_command.cpp)
  target_link_libraries(sssp-mpi PRIVATE sssp_sweep CLI11::CLI11 TBB::tbb MPI::MPI_CXX)
  set_target_properties(sssp-mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  set(SSSP_HAVE_MPI ON PARENT_SCOPE)
endif()

# The Python module sssp (sweep/python, docs/python.md).
add_subdirectory(python)
