# Atmosphere subsystem sources (included by engine/CMakeLists.txt).
target_sources(sssp_engine PRIVATE ${CMAKE_CURRENT_LIST_DIR}/atmosphere_table.cpp)
