# Synthesis subsystem tests (registered from tests/CMakeLists.txt).
sssp_test(synthesis_test SOURCES case_evaluation_test.cpp deviations_test.cpp synthesis_test.cpp trial_golden_test.cpp options_test.cpp option_decks_test.cpp original_variants_test.cpp baseline_test.cpp warm_start_test.cpp allocation_test.cpp LIBS sssp_engine LABELS physics)
