sssp_test(earth_test SOURCES earth_model_test.cpp LIBS sssp_engine LABELS physics)
