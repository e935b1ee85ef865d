# Trajectory subsystem tests (registered from tests/CMakeLists.txt): one
# <module>_test.cpp a module of engine/trajectory, every module of
# SSSP_TRAJECTORY_MODULES (engine/trajectory/sources.cmake) with its test: a
# module whose test is missing or renamed fails the configure step, it never
# drops out of the suite.
foreach(module IN LISTS SSSP_TRAJECTORY_MODULES)
  sssp_test(${module}_test SOURCES ${module}_test.cpp LIBS sssp_engine LABELS physics)
endforeach()
