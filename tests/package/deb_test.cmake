# ctest package.deb: makes the .deb packages from the built tree with CPack (what
# scripts/package does), checks their control fields, unpacks them with dpkg-deb
# into a scratch root and runs the unpacked sssp on an unpacked study.
# -DBUILD_DIR -DWORK_DIR -DCPACK -DVERSION -DHAVE_MPI
include(${CMAKE_CURRENT_LIST_DIR}/package_test_steps.cmake)

file(REMOVE_RECURSE ${WORK_DIR})
sssp_step(${CPACK} --config ${BUILD_DIR}/CPackConfig.cmake -B ${WORK_DIR}/package)
file(GLOB runtime ${WORK_DIR}/package/sssp_${VERSION}_*.deb)
file(GLOB development ${WORK_DIR}/package/libsssp-dev_${VERSION}_*.deb)
if(NOT runtime OR NOT development)
  file(GLOB made ${WORK_DIR}/package/*.deb)
  message(FATAL_ERROR "expected sssp_${VERSION}_*.deb and libsssp-dev_${VERSION}_*.deb in ${WORK_DIR}/package, made: ${made}")
endif()

sssp_step(dpkg-deb --field ${runtime} Package Version Depends)
if(NOT sssp_step_output MATCHES "Package: sssp\nVersion: ${VERSION}\nDepends: [^\n]*libtbb")
  message(FATAL_ERROR "control fields of ${runtime}:\n${sssp_step_output}")
endif()
# sssp links the distribution's shared SQLite: dpkg-shlibdeps must have said so.
if(NOT sssp_step_output MATCHES "Depends: [^\n]*libsqlite3-0")
  message(FATAL_ERROR "sssp should depend on libsqlite3-0, the SQLite it links:\n${sssp_step_output}")
endif()
sssp_step(dpkg-deb --field ${development} Depends)
if(NOT sssp_step_output MATCHES "libeigen3-dev")
  message(FATAL_ERROR "libsssp-dev should depend on the headers it includes:\n${sssp_step_output}")
endif()

set(root ${WORK_DIR}/root)
sssp_step(dpkg-deb -x ${runtime} ${root})
sssp_step(dpkg-deb -x ${development} ${root})
set(expected usr/bin/sssp usr/share/sssp/studies/payload-sweep.json
    usr/share/sssp/schemas/study.schema.json usr/share/doc/sssp/README.md
    usr/include/sssp/engine/synthesis/synthesis.h)
if(HAVE_MPI)
  list(APPEND expected usr/bin/sssp-mpi)
endif()
sssp_expect_files(${root} ${expected})
file(GLOB_RECURSE config ${root}/usr/lib/*/sssp-config.cmake ${root}/usr/lib/sssp-config.cmake)
if(NOT config)
  message(FATAL_ERROR "no sssp-config.cmake under ${root}/usr/lib")
endif()

sssp_run_installed_study(${root}/usr/bin/sssp ${root}/usr/share/sssp/studies ${WORK_DIR})
file(REMOVE_RECURSE ${WORK_DIR})
