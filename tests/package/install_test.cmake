# ctest package.install: installs the built tree into a scratch prefix, checks the
# GNUInstallDirs layout, runs the installed sssp on an installed study, and builds
# and runs tests/package/consumer against the exported CMake package.
# -DBUILD_DIR -DSOURCE_DIR -DWORK_DIR -DGENERATOR -DCXX_COMPILER -DHAVE_MPI, and the
# build's GNUInstallDirs: -DBINDIR -DLIBDIR -DINCLUDEDIR -DDATADIR -DDOCDIR
include(${CMAKE_CURRENT_LIST_DIR}/package_test_steps.cmake)

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
sssp_step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

set(expected
  ${BINDIR}/sssp
  ${DATADIR}/sssp/schemas/study.schema.json
  ${DATADIR}/sssp/schemas/results.sql
  ${DATADIR}/sssp/studies/payload-sweep.json
  ${DATADIR}/sssp/studies/decks/baseline-25klb.deck
  ${DOCDIR}/README.md
  ${DOCDIR}/docs/build.md
  ${INCLUDEDIR}/sssp/sssp.h
  ${INCLUDEDIR}/sssp/engine/synthesis/synthesis.h
  ${INCLUDEDIR}/sssp/sweep/identity/case_identity.h
  ${INCLUDEDIR}/sssp/sweep/store/results_store.h
  ${LIBDIR}/libsssp_engine.a
  ${LIBDIR}/libsssp_sweep.a
  ${LIBDIR}/cmake/sssp/sssp-config.cmake
  ${LIBDIR}/cmake/sssp/sssp-config-version.cmake)
if(HAVE_MPI)
  list(APPEND expected ${BINDIR}/sssp-mpi)
endif()
sssp_expect_files(${prefix} ${expected})
# The public headers and nothing else (cmake/SsspInstall.cmake): the CLI's and
# the internal ones stay out, and what is installed names what is installed.
set(include_root ${prefix}/${INCLUDEDIR}/sssp)
foreach(internal sweep/cli sweep/distributed engine/model/parameter_table_reader.h
        engine/input/json_document.h sweep/store/schema_migration.h
        sweep/runner/outcome_queue.h sweep/runner/progress_line.h sweep/analysis/printed_table.h)
  if(EXISTS ${include_root}/${internal})
    message(FATAL_ERROR "an internal header was installed: ${include_root}/${internal}")
  endif()
endforeach()
file(GLOB_RECURSE installed_headers RELATIVE ${include_root} ${include_root}/*.h)
foreach(header IN LISTS installed_headers)
  file(STRINGS ${include_root}/${header} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(include IN LISTS includes)
    if(NOT include MATCHES "\"sssp/([^\"]+)\"")
      message(FATAL_ERROR "${include_root}/${header} includes outside <sssp/...>: ${include}")
    endif()
    if(NOT EXISTS ${include_root}/${CMAKE_MATCH_1})
      message(FATAL_ERROR "${include_root}/${header} includes ${CMAKE_MATCH_1}, not installed")
    endif()
  endforeach()
endforeach()

sssp_run_installed_study(${prefix}/${BINDIR}/sssp ${prefix}/${DATADIR}/sssp/studies ${WORK_DIR})

# Someone else's project, built with this build's generator and compiler.
sssp_step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/consumer -B ${WORK_DIR}/consumer
          -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_PREFIX_PATH=${prefix}
          -DCMAKE_BUILD_TYPE=Release)
sssp_step(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
sssp_step(${WORK_DIR}/consumer/sssp_consumer
          ${prefix}/${DATADIR}/sssp/studies/decks/two-case-example.deck
          ${prefix}/${DATADIR}/sssp/studies/payload-sweep.json ${WORK_DIR}/consumer.sqlite)
string(REGEX MATCHALL "glow_lb=[0-9.]+ converged" converged "${sssp_step_output}")
list(LENGTH converged n)
if(NOT n EQUAL 2 OR NOT sssp_step_output MATCHES ": 7 of 7 stored cases converged")
  message(FATAL_ERROR "the consumer should synthesize two converged cases and store a study of 7, printed:\n${sssp_step_output}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
