# engine/trajectory: sources of the trajectory subsystem (included by engine/CMakeLists.txt).
# One module a name: <module>.h beside <module>.cpp.
set(SSSP_TRAJECTORY_MODULES
  kutta_merson output_parameters aerodynamics propulsion attitude equations_of_motion
  initial_conditions sections flight orbit_outputs geometry_outputs control_variables gis_solvers
  gis_flight)
foreach(module IN LISTS SSSP_TRAJECTORY_MODULES)
  if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/${module}.cpp)
    target_sources(sssp_engine PRIVATE ${CMAKE_CURRENT_LIST_DIR}/${module}.cpp)
  endif()
endforeach()
# The test folder registers a test for each module that has one.
set(SSSP_TRAJECTORY_MODULES ${SSSP_TRAJECTORY_MODULES} PARENT_SCOPE)
