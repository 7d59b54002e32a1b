# The XML importer: original Nauticle XML (2017 form) → ast::Module.
naut_stage(import
  SOURCES import.cpp import_lattice.cpp import_setup.cpp rebase.cpp xml_convert.cpp xml_convert_calls.cpp xml_document.cpp
          xml_errata.cpp xml_eval.cpp xml_expr.cpp xml_names.cpp xml_table.cpp
  DEPS naut_ast naut_diag pugixml::pugixml)
