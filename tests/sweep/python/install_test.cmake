# ctest python.install: `cmake --install` of the module into a scratch prefix,
# then `python3 -c "import sssp; print(sssp.__version__)"` from outside the
# tree with only the installed site-packages on its path; and the .deb of the
# module (python3-sssp) made by CPack, unpacked and imported the same way.
# -DBUILD_DIR -DWORK_DIR -DPYTHON -DSITE_DIR -DDEB_SITE_DIR -DCPACK -DVERSION
include(${CMAKE_CURRENT_LIST_DIR}/../../package/package_test_steps.cmake)

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# Imports sssp from `site` in a clean directory; the version line must name
# this build's version and commit.
function(sssp_import_installed site)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH PYTHONPATH=${site}
                          PYTHONNOUSERSITE=1 ${PYTHON} -c
                          "import sssp; print(sssp.__version__); print(sssp.__file__)"
                  WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE out)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "^${VERSION} \\(commit [0-9a-f]+")
    message(FATAL_ERROR "import sssp from ${site} printed (exit ${rc}):\n${out}")
  endif()
  if(NOT out MATCHES "\n${site}/sssp/__init__.py")
    message(FATAL_ERROR "sssp was not imported from ${site}:\n${out}")
  endif()
endfunction()

set(prefix ${WORK_DIR}/prefix)
sssp_step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component python-site)
file(GLOB module ${prefix}/${SITE_DIR}/sssp/_sssp*.so)
if(NOT module)
  message(FATAL_ERROR "no extension module under ${prefix}/${SITE_DIR}/sssp")
endif()
sssp_import_installed(${prefix}/${SITE_DIR})

# The .deb: only the python component, from this build.
sssp_step(${CPACK} --config ${BUILD_DIR}/CPackConfig.cmake -B ${WORK_DIR}/package
          -D CPACK_COMPONENTS_ALL=python)
file(GLOB deb ${WORK_DIR}/package/python3-sssp_${VERSION}_*.deb)
if(NOT deb)
  file(GLOB made ${WORK_DIR}/package/*.deb)
  message(FATAL_ERROR "expected python3-sssp_${VERSION}_*.deb, made: ${made}")
endif()
sssp_step(dpkg-deb --field ${deb} Package Depends)
if(NOT sssp_step_output MATCHES "Package: python3-sssp\nDepends: [^\n]*python3-numpy")
  message(FATAL_ERROR "control fields of ${deb}:\n${sssp_step_output}")
endif()
set(root ${WORK_DIR}/root)
sssp_step(dpkg-deb -x ${deb} ${root})
sssp_import_installed(${root}/usr/${DEB_SITE_DIR})
file(REMOVE_RECURSE ${WORK_DIR})
