sssp_test(atmosphere_test SOURCES atmosphere_test.cpp LIBS sssp_engine LABELS physics)
