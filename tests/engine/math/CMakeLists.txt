sssp_test(interval_search_test SOURCES interval_search_test.cpp LIBS sssp_engine LABELS unit)
