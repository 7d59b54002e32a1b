file(GLOB ast_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
naut_stage(ast SOURCES ${ast_sources} DEPS naut_diag)
