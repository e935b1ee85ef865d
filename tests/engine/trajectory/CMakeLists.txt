# Trajectory subsystem tests (registered from tests/CMakeLists.txt): one
# <module>_test.cpp a module of engine/trajectory.
foreach(module IN LISTS SSSP_TRAJECTORY_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}_test.cpp)
    sssp_test(${module}_test SOURCES ${module}_test.cpp LIBS sssp_engine LABELS physics)
  endif()
endforeach()
