target_sources(sssp_engine PRIVATE ${CMAKE_CURRENT_LIST_DIR}/earth_model.cpp)
