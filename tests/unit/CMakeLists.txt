# Unit tests, one folder per compiler stage.
naut_gtest(test_diag unit SOURCES diag_test.cpp DEPS naut_diag)
foreach(dir parse sema lower codegen driver ast)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
