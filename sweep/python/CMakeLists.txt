# `import sssp`: the engine and the results database from Python (docs/python.md).
# The extension module sssp._sssp (pybind11) over the libraries, and the pure-Python
# package sssp around it. In the build tree the package is assembled under
# build/sweep/python/sssp, so that PYTHONPATH=build/sweep/python imports it.
# Off by default in sanitizer and fuzzer builds: an instrumented module cannot be
# loaded by the distribution's uninstrumented python3.
set(sssp_python_default ON)
if(SSSP_SANITIZE OR SSSP_SANITIZE_THREAD OR SSSP_BUILD_FUZZERS)
  set(sssp_python_default OFF)
endif()
option(SSSP_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev, python3-numpy)"
       ${sssp_python_default})
if(NOT SSSP_BUILD_PYTHON)
  return()
endif()

# A missing dependency fails the configure step: a module that silently went
# missing would pass CI without its tests.
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR
    "The Python module needs python3-dev and pybind11-dev (Python3 found: ${Python3_FOUND}, "
    "pybind11 found: ${pybind11_FOUND}): run scripts/setup, or configure with "
    "-DSSSP_BUILD_PYTHON=OFF to build without it")
endif()
# The module imports numpy at run time; its tests and examples import pandas,
# pytest, matplotlib and scipy. An interpreter without them (a pyenv or venv
# python ahead of Debian's on PATH) would build a module its tests cannot run.
set(sssp_python_needs numpy)
if(SSSP_BUILD_TESTS)
  list(APPEND sssp_python_needs pandas pytest matplotlib scipy)
endif()
foreach(module IN LISTS sssp_python_needs)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import ${module}"
                  RESULT_VARIABLE sssp_python_import OUTPUT_QUIET ERROR_QUIET)
  if(NOT sssp_python_import EQUAL 0)
    message(FATAL_ERROR
      "${Python3_EXECUTABLE} (Python ${Python3_VERSION}) cannot import ${module}: run "
      "scripts/setup (python3-numpy, python3-pandas, python3-pytest, python3-matplotlib, "
      "python3-scipy), or point -DPython3_EXECUTABLE at the interpreter that has them "
      "(Debian's: /usr/bin/python3)")
  endif()
endforeach()
set(SSSP_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter of the module")
set(SSSP_PYTHON_VERSION_MINOR ${Python3_VERSION_MINOR} CACHE INTERNAL "The module's Python 3.X")

set(SSSP_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/sssp)
pybind11_add_module(_sssp module.cpp engine_bindings.cpp study_bindings.cpp
                    analysis_bindings.cpp)
target_include_directories(_sssp PRIVATE ${PROJECT_SOURCE_DIR})
# A shared module takes position-independent code only (-fPIC, not the
# compiler's default -fPIE: a thread_local of a PIE object cannot be linked
# into it). The linker still relaxes the libraries' thread-local accesses to
# the executables' fast form where it links sssp and the tests. The archives'
# symbols stay inside the module (--exclude-libs): it exports PyInit__sssp alone.
# -fno-semantic-interposition keeps -fPIC from costing the executables speed:
# without it the compiler may not inline or specialise calls between the
# libraries' own global functions, since a shared object's could be replaced.
set_target_properties(sssp_engine_input sssp_engine sssp_sweep PROPERTIES
                      POSITION_INDEPENDENT_CODE ON)
foreach(library sssp_engine_input sssp_engine sssp_sweep)
  target_compile_options(${library} PRIVATE -fno-semantic-interposition)
endforeach()
target_link_libraries(_sssp PRIVATE sssp_sweep TBB::tbb)
target_link_options(_sssp PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(_sssp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SSSP_PYTHON_PACKAGE_DIR})

# The pure-Python files beside the module in the build tree.
set(SSSP_PYTHON_SOURCES __init__.py _errors.py _results.py _study.py)
set(sssp_python_copies "")
foreach(file IN LISTS SSSP_PYTHON_SOURCES)
  add_custom_command(
    OUTPUT ${SSSP_PYTHON_PACKAGE_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/sssp/${file}
            ${SSSP_PYTHON_PACKAGE_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sssp/${file}
    VERBATIM)
  list(APPEND sssp_python_copies ${SSSP_PYTHON_PACKAGE_DIR}/${file})
endforeach()
add_custom_target(sssp_python_package ALL DEPENDS ${sssp_python_copies})
add_dependencies(_sssp sssp_python_package)
# What the tests and examples import: PYTHONPATH=${SSSP_PYTHON_BUILD_PATH}.
set(SSSP_PYTHON_BUILD_PATH ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "")

# Installed into the interpreter's site-packages under the prefix. Debian's
# python3 reads the versioned lib/python3.X/dist-packages under /usr/local and
# /usr both (`cmake --install` to /usr/local); its packages keep to the
# unversioned lib/python3/dist-packages under /usr (Python3_SITEARCH), which is
# where the .deb puts it (component python, package python3-sssp).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import sysconfig; print('deb_system' in sysconfig.get_scheme_names())"
  OUTPUT_VARIABLE sssp_python_debian OUTPUT_STRIP_TRAILING_WHITESPACE)
set(sssp_python_version python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})
if(sssp_python_debian STREQUAL "True")
  set(sssp_python_site lib/${sssp_python_version}/dist-packages)
  set(sssp_python_deb_site lib/python3/dist-packages)
else()
  set(sssp_python_site lib/${sssp_python_version}/site-packages)
  set(sssp_python_deb_site ${sssp_python_site})
endif()
set(SSSP_PYTHON_INSTALL_DIR ${sssp_python_site} CACHE STRING
    "Where cmake --install puts the sssp package, relative to the prefix")
set(SSSP_PYTHON_DEB_INSTALL_DIR ${sssp_python_deb_site} CACHE STRING
    "Where the .deb (python3-sssp) puts the sssp package, relative to /usr")
list(TRANSFORM SSSP_PYTHON_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/sssp/
     OUTPUT_VARIABLE sssp_python_files)
# python-site: a plain `cmake --install`; python: the .deb's component, which
# only a component install (CPack) installs.
install(TARGETS _sssp LIBRARY DESTINATION ${SSSP_PYTHON_INSTALL_DIR}/sssp COMPONENT python-site)
install(FILES ${sssp_python_files} DESTINATION ${SSSP_PYTHON_INSTALL_DIR}/sssp
        COMPONENT python-site)
install(TARGETS _sssp LIBRARY DESTINATION ${SSSP_PYTHON_DEB_INSTALL_DIR}/sssp COMPONENT python
        EXCLUDE_FROM_ALL)
install(FILES ${sssp_python_files} DESTINATION ${SSSP_PYTHON_DEB_INSTALL_DIR}/sssp
        COMPONENT python EXCLUDE_FROM_ALL)
