# sssp_engine: the SSSP engine library (input, case model, and the physics as it lands).
sssp_embed_text(SSSP_EMBEDDED_TABLES sssp::model
  ${CMAKE_CURRENT_SOURCE_DIR}/synthesis/flyback-range-tables.csv)

# The parameter tables are parsed when the engine is built, by a generator
# that uses the engine's own table reader, and compiled in as constant arrays
# (engine/model/compiled_parameters.h): a start of the program parses nothing.
set(SSSP_PARAMETER_TABLES
  ${CMAKE_CURRENT_SOURCE_DIR}/model/parameters_data1.csv
  ${CMAKE_CURRENT_SOURCE_DIR}/model/parameters_data2.csv
  ${CMAKE_CURRENT_SOURCE_DIR}/model/parameters_data3.csv
  ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere/patrick-1963-atmosphere.csv)
set(SSSP_PARAMETER_READER_SOURCES
  model/text_table.cpp
  model/parameter_spec.cpp
  model/parameter_table_reader.cpp)
add_executable(sssp_parameter_table_gen model/parameter_table_gen.cpp
                                        ${SSSP_PARAMETER_READER_SOURCES})
target_include_directories(sssp_parameter_table_gen PRIVATE ${PROJECT_SOURCE_DIR})
set(SSSP_COMPILED_PARAMETERS ${CMAKE_CURRENT_BINARY_DIR}/sssp_compiled_parameters.cpp)
add_custom_command(
  OUTPUT ${SSSP_COMPILED_PARAMETERS}
  COMMAND sssp_parameter_table_gen ${SSSP_COMPILED_PARAMETERS} ${SSSP_PARAMETER_TABLES}
  DEPENDS sssp_parameter_table_gen ${SSSP_PARAMETER_TABLES}
  COMMENT "Compiling the parameter tables"
  VERBATIM)

# sssp_engine_input: the case model and its input formats (the parameter
# table, decks, NAMELIST, JSON). sssp_engine: that and the physics. The
# readers, and their fuzz targets, need only the first.
add_library(sssp_engine_input
  ${SSSP_EMBEDDED_TABLES}
  ${SSSP_COMPILED_PARAMETERS}
  ${SSSP_PARAMETER_READER_SOURCES}
  model/parameter_registry.cpp
  model/case_input.cpp
  model/validation.cpp
  input/diagnostics.cpp
  input/namelist.cpp
  input/deck.cpp
  input/json_positions.cpp
  input/json_document.cpp
  input/json_case.cpp)
# In the tree headers are included as "engine/<subsystem>/x.h"; installed, the
# public ones are <sssp/engine/<subsystem>/x.h> (cmake/SsspInstall.cmake).
target_include_directories(sssp_engine_input PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(sssp_engine_input PROPERTIES EXPORT_NAME engine_input)
add_library(sssp::engine_input ALIAS sssp_engine_input)
# Public where a public header includes them: nlohmann::json (engine/input/json_case.h),
# Eigen (engine/trajectory/equations_of_motion.h and its neighbours).
target_link_libraries(sssp_engine_input PUBLIC nlohmann_json::nlohmann_json)
add_library(sssp_engine)
set_target_properties(sssp_engine PROPERTIES EXPORT_NAME engine)
add_library(sssp::engine ALIAS sssp_engine)
target_link_libraries(sssp_engine PUBLIC sssp_engine_input Eigen3::Eigen)

# Each physics subsystem lists its own sources (engine/<subsystem>/sources.cmake).
foreach(subsystem earth atmosphere trajectory weights synthesis report version)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${subsystem}/sources.cmake)
endforeach()
