#pragma once
/// The XML importer, the second front end: an original Nauticle XML form → ast::Module.
///
/// Needs: the XML file registered in `sources` (diagnostics point into it as CASE.xml:LINE:COL).
/// Guarantees: on success, a Module that prints (ast::print_module) as a case nautc compiles
/// without edits, and `report` lists every correction, interpretation and dropped entry with its
/// XML line; on error, diagnostics in `diags` and no output.
#include <cstdint>
#include <string>
#include <vector>

#include "ast/ast.hpp"
#include "diag/diagnostics.hpp"

namespace naut {

struct ImportReport {
  struct Entry {
    std::uint32_t line = 0;  ///< in the XML file
    std::string text;
  };
  std::vector<Entry> entries;
};

bool import_xml(std::uint32_t xml_file, Diagnostics& diags, ast::Module& out, ImportReport& report);

}  // namespace naut
