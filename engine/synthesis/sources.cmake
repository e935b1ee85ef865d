# engine/synthesis: the synthesis driver and the case-evaluation entry point.
target_sources(sssp_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/case_evaluation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/flyback.cpp
  ${CMAKE_CURRENT_LIST_DIR}/summary_metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/synthesis.cpp
  ${CMAKE_CURRENT_LIST_DIR}/warm_start.cpp)
