# Sema unit tests: inline snippets → parse → analyze → assertions on the Program / diagnostics.
file(GLOB sema_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
naut_gtest(test_sema unit
  SOURCES sema_test_util.cpp ${sema_tests}
  DEPS naut_sema naut_parse naut_ast naut_diag)
target_include_directories(test_sema PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/nautc
                           ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(test_sema PRIVATE Eigen3::Eigen)  # products_test includes nrt/linalg.hpp
