# The .ntl parser, generated from Ntl.g4 at build time (never committed) and compiled with -w.
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(gen_files
  ${gen}/NtlLexer.cpp ${gen}/NtlLexer.h ${gen}/NtlParser.cpp ${gen}/NtlParser.h
  ${gen}/NtlVisitor.cpp ${gen}/NtlVisitor.h ${gen}/NtlBaseVisitor.cpp ${gen}/NtlBaseVisitor.h)
add_custom_command(
  OUTPUT ${gen_files}
  COMMAND ${Java_JAVA_EXECUTABLE} -cp ${NAUT_ANTLR_CLASSPATH} org.antlr.v4.Tool
          -Dlanguage=Cpp -visitor -no-listener -package ntlgen -Xexact-output-dir
          -o ${gen} ${CMAKE_CURRENT_SOURCE_DIR}/Ntl.g4
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Ntl.g4
  COMMENT "Generating the .ntl parser from Ntl.g4"
  VERBATIM)
add_library(ntl_grammar STATIC ${gen_files})
target_include_directories(ntl_grammar SYSTEM PUBLIC ${gen})
target_link_libraries(ntl_grammar PUBLIC naut_antlr4)
target_compile_options(ntl_grammar PRIVATE -w)
# The 4.7.2 tool writes u8"" literals, which are char8_t (not char) under C++20.
set_target_properties(ntl_grammar PROPERTIES CXX_STANDARD 17)
