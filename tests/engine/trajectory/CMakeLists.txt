# Trajectory subsystem tests (registered from tests/CMakeLists.txt).
sssp_test(kutta_merson_test SOURCES kutta_merson_test.cpp LIBS sssp_engine LABELS physics)
