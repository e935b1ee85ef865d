# Install rules, the exported CMake package and the Debian package (docs/build.md).
#   cmake --install build --prefix P    P/bin/sssp[-mpi], P/share/sssp/{schemas,studies},
#                                       P/share/doc/sssp, P/include/sssp (the public headers),
#                                       P/lib/…/libsssp_*.a,
#                                       P/lib/…/cmake/sssp (find_package(sssp): sssp::engine, sssp::sweep)
#   scripts/package                     the .deb packages (CPack), into build/package
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SSSP_CMAKE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sssp)

install(TARGETS sssp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
if(TARGET sssp-mpi)
  install(TARGETS sssp-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
endif()
# The studies keep their place beside the schemas: a study names its base deck
# relative to itself and its "$schema" as ../schemas/.
install(DIRECTORY schemas studies DESTINATION ${CMAKE_INSTALL_DATADIR}/sssp COMPONENT runtime)
# The README beside docs/, so that its links to docs/*.md hold where it is installed.
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# The public API (docs/architecture.md §Public API): what a program of someone
# else's needs to read decks and JSON cases, synthesize and fly a case, read and
# expand a study, run it into a results store and read the results back. Every
# header a public header includes is public itself (tests/architecture checks
# it); every other header is internal and never installed. Installed as
# <sssp/engine/...> and <sssp/sweep/...>, with <sssp/sssp.h> including them all.
set(SSSP_PUBLIC_HEADERS
  # sssp::engine_input: the case model and its input formats.
  engine/model/case_input.h
  engine/model/parameter_registry.h
  engine/model/validation.h
  engine/input/diagnostics.h
  engine/input/deck.h
  engine/input/json_case.h
  # sssp::engine: the physics, the summary sheet and the build.
  engine/earth/earth_model.h
  engine/atmosphere/atmosphere_table.h
  engine/weights/stage_sizing.h
  engine/trajectory/aerodynamics.h
  engine/trajectory/attitude.h
  engine/trajectory/control_variables.h
  engine/trajectory/equations_of_motion.h
  engine/trajectory/flight.h
  engine/trajectory/geometry_outputs.h
  engine/trajectory/gis_flight.h
  engine/trajectory/gis_solvers.h
  engine/trajectory/initial_conditions.h
  engine/trajectory/kutta_merson.h
  engine/trajectory/orbit_outputs.h
  engine/trajectory/output_parameters.h
  engine/trajectory/propulsion.h
  engine/trajectory/sections.h
  engine/synthesis/case_evaluation.h
  engine/synthesis/flyback.h
  engine/synthesis/synthesis.h
  engine/synthesis/summary_metrics.h
  engine/synthesis/warm_start.h
  engine/report/summary_sheet.h
  engine/version/build_info.h
  # sssp::sweep: studies, the store, the runner and the results reader.
  sweep/identity/case_identity.h
  sweep/study/study.h
  sweep/study/case_role.h
  sweep/study/expansion.h
  sweep/study/case_rows.h
  sweep/study/sampling.h
  sweep/study/shard.h
  sweep/store/sqlite.h
  sweep/store/run_lease.h
  sweep/store/results_schema.h
  sweep/store/results_store.h
  sweep/store/case_status.h
  sweep/store/case_sink.h
  sweep/store/case_writer.h
  sweep/store/study_registry.h
  sweep/store/study_registration.h
  sweep/store/study_reader.h
  sweep/runner/study_runner.h
  sweep/analysis/results_reader.h
  sweep/analysis/constraint.h
  sweep/analysis/pareto.h
  sweep/analysis/best.h
  sweep/analysis/sensitivity.h
  sweep/analysis/sampled_sensitivity.h
  sweep/analysis/trade.h
  sweep/report/name_units.h)
# The list as the architecture test reads it, one header a line.
list(JOIN SSSP_PUBLIC_HEADERS "\n" SSSP_PUBLIC_HEADER_LINES)
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/sssp_public_headers.txt
     CONTENT "${SSSP_PUBLIC_HEADER_LINES}\n")

# The installed copies, under build/include/sssp: each public header with its
# includes of the tree ("engine/...", "sweep/...") named as installed
# ("sssp/engine/...", "sssp/sweep/..."), and the umbrella sssp/sssp.h.
set(SSSP_PUBLIC_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
set(sssp_public_sources "")
set(sssp_public_copies ${SSSP_PUBLIC_INCLUDE_DIR}/sssp/sssp.h)
foreach(header IN LISTS SSSP_PUBLIC_HEADERS)
  list(APPEND sssp_public_sources ${PROJECT_SOURCE_DIR}/${header})
  list(APPEND sssp_public_copies ${SSSP_PUBLIC_INCLUDE_DIR}/sssp/${header})
endforeach()
add_custom_command(
  OUTPUT ${sssp_public_copies}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT_DIR=${SSSP_PUBLIC_INCLUDE_DIR}
          "-DHEADERS=${SSSP_PUBLIC_HEADERS}" -P ${PROJECT_SOURCE_DIR}/cmake/SsspPublicHeadersRun.cmake
  DEPENDS ${sssp_public_sources} ${PROJECT_SOURCE_DIR}/cmake/SsspPublicHeadersRun.cmake
  COMMENT "Copying the public headers"
  VERBATIM)
add_custom_target(sssp_public_headers ALL DEPENDS ${sssp_public_copies})

# The libraries and their public headers; the internal headers and the CLI's stay out.
install(TARGETS sssp_engine_input sssp_engine sssp_sweep EXPORT sssp-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(FILES ${SSSP_PUBLIC_INCLUDE_DIR}/sssp/sssp.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sssp COMPONENT development)
foreach(header IN LISTS SSSP_PUBLIC_HEADERS)
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${SSSP_PUBLIC_INCLUDE_DIR}/sssp/${header}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sssp/${folder} COMPONENT development)
endforeach()
install(EXPORT sssp-targets NAMESPACE sssp:: DESTINATION ${SSSP_CMAKE_PACKAGE_DIR}
        COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sssp-config.cmake.in
  ${PROJECT_BINARY_DIR}/sssp-config.cmake INSTALL_DESTINATION ${SSSP_CMAKE_PACKAGE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sssp-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sssp-config.cmake ${PROJECT_BINARY_DIR}/sssp-config-version.cmake
        DESTINATION ${SSSP_CMAKE_PACKAGE_DIR} COMPONENT development)

# Debian packages: sssp (the programs, schemas, studies, docs) and libsssp-dev (the
# libraries, headers and CMake package). Dependencies from dpkg-shlibdeps.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME sssp)
set(CPACK_PACKAGE_VENDOR "SSSP sweep service")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Space Shuttle Synthesis Program (1970) as a parallel design-space sweep service")
set(CPACK_PACKAGE_CONTACT "SSSP maintainers <sssp@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME sssp)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME libsssp-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "libeigen3-dev, libtbb-dev, libsqlite3-dev, nlohmann-json3-dev, libnlopt-cxx-dev")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# python3-sssp: the Python module (sweep/python), built for one Python 3 minor version.
if(SSSP_BUILD_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-sssp)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  math(EXPR sssp_python_next_minor "${SSSP_PYTHON_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
      "python3 (>= 3.${SSSP_PYTHON_VERSION_MINOR}), python3 (<< 3.${sssp_python_next_minor}), python3-numpy")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_RECOMMENDS python3-pandas)
endif()
include(CPack)
