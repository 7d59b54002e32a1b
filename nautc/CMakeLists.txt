# The compiler: one static library per stage, linked into bin/nautc by driver/.
# Stages: diag → ast (printer) → parse → sema → lower → codegen → driver; import is the
# second front end (XML → AST).
function(naut_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(naut_${name} STATIC ${ARG_SOURCES})
  target_include_directories(naut_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(naut_${name} PUBLIC ${ARG_DEPS})
  naut_warnings(naut_${name})
endfunction()

foreach(stage diag ast parse sema lower codegen import driver)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
