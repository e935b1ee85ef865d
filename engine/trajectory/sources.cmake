# engine/trajectory: sources of the trajectory subsystem (included by engine/CMakeLists.txt).
target_sources(sssp_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/kutta_merson.cpp)
