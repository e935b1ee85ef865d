# sssp_embed_text(TARGET_SOURCE_VAR SYMBOL FILE...)
# Turns text files (parameter tables, the stored atmosphere) into a C++ source
# that defines `std::string_view SYMBOL_<stem>()` for each file, so the engine
# needs no data files at run time. Regenerated whenever a file changes.
function(sssp_embed_text out_var namespace)
  set(out_cpp ${CMAKE_CURRENT_BINARY_DIR}/${namespace}_embedded.cpp)
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DNAMESPACE=${namespace}
            "-DFILES=${ARGN}" -P ${PROJECT_SOURCE_DIR}/cmake/SsspEmbedRun.cmake
    DEPENDS ${ARGN} ${PROJECT_SOURCE_DIR}/cmake/SsspEmbedRun.cmake
    COMMENT "Embedding ${namespace} tables"
    VERBATIM)
  set(${out_var} ${out_cpp} PARENT_SCOPE)
endfunction()
