#pragma once
// Helpers for the importer tests: run import_xml on a text, collect everything printed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ast/printer.hpp"
#include "import/import.hpp"

namespace naut::test {

struct ImportResult {
  bool ok = false;
  std::string ntl;          ///< print_module of the result (empty on error)
  std::string diagnostics;  ///< Diagnostics::render()
  ImportReport report;
  ast::Module module;
};

/// Imports `text` as the file `path` (directories matter for point files only).
inline ImportResult run_import(const std::string& text, const std::string& path = "case.xml") {
  SourceManager sources;
  std::uint32_t file = sources.add(path, text);
  Diagnostics diags(sources);
  ImportResult r;
  r.ok = import_xml(file, diags, r.module, r.report);
  r.diagnostics = diags.render();
  if (r.ok) r.ntl = ast::print_module(r.module);
  return r;
}

/// The report as "LINE: text" lines.
inline std::string report_lines(const ImportReport& report) {
  std::string out;
  for (const auto& e : report.entries) out += std::to_string(e.line) + ": " + e.text + "\n";
  return out;
}

/// The first line of the rendered diagnostics.
inline std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

/// The printed module without its leading comment block (the import report).
inline std::string body(const std::string& ntl) {
  std::size_t k = 0;
  while (ntl.compare(k, 2, "//") == 0) k = ntl.find('\n', k) + 1;
  return ntl.substr(k);
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

/// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "naut_import_XXXXXX").string();
    path_ = mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// A minimal 2-D case around the given workspace and equation entries: the domain is
/// 20×20 cells of 0.1, one lattice, parameters on the last lines.
inline std::string wrap2d(const std::string& constants, const std::string& fields,
                          const std::string& equations, const std::string& variables = "") {
  return "<simulation>\n<case>\n<workspace>\n<constants>\n" + constants +
         "</constants>\n<variables>\n" + variables +
         "</variables>\n<particle_system>\n<domain>\n"
         "<minimum value=\"-10|-10\"/> <maximum value=\"10|10\"/>\n"
         "<cell_size value=\"0.1\"/> <boundary value=\"periodic|periodic\"/>\n</domain>\n"
         "<grid><gid value=\"0\"/><gpos value=\"0|0\"/><gsize value=\"1|1\"/>"
         "<gip_dist value=\"0.5|0.5\"/></grid>\n</particle_system>\n<fields>\n" +
         fields + "</fields>\n</workspace>\n<equations>\n" + equations +
         "</equations>\n</case>\n<parameter_space>\n<simulated_time value=\"1\"/>\n"
         "<print_interval value=\"0.1\"/>\n<output_format value=\"ASCII\"/>\n"
         "</parameter_space>\n</simulation>\n";
}

/// The sections of a case; the defaults make a valid minimal 2-D case.
struct Parts {
  std::string before_case;
  std::string constants, variables;
  std::string domain =
      "<minimum value=\"-10|-10\"/><maximum value=\"10|10\"/><cell_size value=\"0.1\"/>"
      "<boundary value=\"0|0\"/>";
  std::string grids =
      "<grid><gid value=\"0\"/><gpos value=\"0|0\"/><gsize value=\"1|1\"/>"
      "<gip_dist value=\"0.5|0.5\"/></grid>";
  std::string fields, equations;
  std::string params =
      "<simulated_time value=\"1\"/><print_interval value=\"0.1\"/>"
      "<output_format value=\"ASCII\"/>";
};

/// With single-line parts, the entries of <constants> are on line 5, <variables> 6, <domain> 8,
/// the grids 9, <fields> 11, <equations> 14, <parameter_space> 16.
inline std::string build(const Parts& p) {
  return "<simulation>" + p.before_case + "\n<case>\n<workspace>\n" + "<constants>\n" +
         p.constants + "</constants>\n" + "<variables>" + p.variables + "</variables>\n" +
         "<particle_system>\n" + "<domain>" + p.domain + "</domain>\n" + p.grids + "\n" +
         "</particle_system>\n" + "<fields>" + p.fields + "</fields>\n" + "</workspace>\n" +
         "<equations>\n" + p.equations + "</equations>\n" + "</case>\n" + "<parameter_space>" +
         p.params + "</parameter_space>\n" + "</simulation>\n";
}

/// The lines of a text.
inline std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

}  // namespace naut::test
