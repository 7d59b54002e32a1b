# Semantic analysis: ast::Module → checked ast::Program (sema.hpp). Each check is a pass in
# passes/; kernels.hpp and builtins.hpp are the tables the code generator shares.
file(GLOB sema_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/passes/*.cpp)
naut_stage(sema SOURCES ${sema_sources} DEPS naut_parse naut_ast naut_diag)
# kernels.cpp folds constant kernel() calls with the runtime's own header-only formulas.
target_include_directories(naut_sema PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
# evaluate.cpp folds constant eigvals() with the runtime's nrt/linalg.hpp (Eigen).
target_link_libraries(naut_sema PRIVATE Eigen3::Eigen)
