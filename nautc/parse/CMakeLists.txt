naut_stage(parse
  SOURCES parse.cpp lex.cpp fast_lex.cpp prescan.cpp driver.cpp errors.cpp build_items.cpp build_expr.cpp
  DEPS naut_ast naut_diag ntl_grammar Threads::Threads)
