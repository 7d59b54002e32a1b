#pragma once
/// Rebases an imported case's file names (point files, hot-start snapshots) from the XML's
/// folder to the folder of the .ntl being written, so the case finds its files wherever
/// `nautc import X.xml -o DIR/Y.ntl` puts it (a case's file names resolve relative to the case).
///
/// Needs: `module` as import_xml produced it from `xml_path`; `ntl_path` the output file.
/// Guarantees: every relative `file(...)`/`snapshot(...)` path now names the same file from
/// `ntl_path`'s folder (absolute paths and paths that need no change are kept); each change is
/// added to `report` (with the XML line of the set) and to the report block at the top.
#include <string>

#include "ast/ast.hpp"
#include "import/import.hpp"

namespace naut {

void rebase_file_names(ast::Module& module, const std::string& xml_path,
                       const std::string& ntl_path, ImportReport& report);

}  // namespace naut
