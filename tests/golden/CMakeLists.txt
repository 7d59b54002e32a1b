# Golden tests: diag/ (.ntl in, expected diagnostics out) and cpp/ (.ntl in, expected C++ out).
# Regenerate expectations with NAUT_UPDATE_GOLDEN=1 ctest -L golden, then read the diff.
foreach(dir diag cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
