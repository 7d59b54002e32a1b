#include "driver/commands.hpp"

#include <filesystem>
#include <ostream>

#include "codegen/codegen.hpp"
#include "driver/files.hpp"
#include "driver/frontend.hpp"
#include "driver/project.hpp"
#if defined(NAUT_HAVE_IMPORT) && defined(NAUT_HAVE_PRINTER)
#include "ast/printer.hpp"
#include "import/import.hpp"
#include "import/rebase.hpp"
#endif

namespace naut::driver {

namespace {

int report(const FrontEnd& fe, bool ok, std::ostream& err) {
  if (fe.diags) err << fe.diags->render();
  return ok ? 0 : 1;
}

std::string generate(const FrontEnd& fe, const CompileArgs& a) {
  CodegenOptions co;
  co.case_name = file_stem(a.input);
  co.source_name = std::filesystem::path(a.input).filename().string();
  co.line_directives = a.line_directives;
  co.half = a.half;
  co.pair_invariants = a.invariants;
  co.verlet = !a.build.mpi;  // the Verlet list needs the serial State (nrt/verlet.hpp)
  std::error_code ec;
  const auto dir =
      std::filesystem::weakly_canonical(std::filesystem::absolute(parent_dir(a.input)), ec);
  co.source_dir = ec ? parent_dir(a.input) : dir.string();
  return with_optional_headers(generate_cpp(fe.loops, fe.sources, co));
}

/// True (with a message) when `out` names the case file itself.
bool overwrites_input(const std::string& input, const std::string& out, std::ostream& err) {
  std::error_code ec;
  if (out.empty() || !std::filesystem::equivalent(input, out, ec)) return false;
  err << "nautc: error: refusing to overwrite the case file '" << input << "' with '" << out
      << "'\n";
  return true;
}

/// --mpi: an error at every sum that cannot run on MPI ranks; false if there was one.
bool mpi_capable(FrontEnd& fe) {
  const std::vector<MpiProblem> problems = mpi_problems(fe.loops);
  for (const auto& p : problems) fe.diags->error(p.range, p.message);
  return problems.empty();
}

/// --mpi: this nautc must have the MPI runtime beside it. Returns 0 or the exit code.
int check_mpi_runtime(const Layout& layout, std::ostream& err) {
  for (const auto& a : runtime_archives(layout, true))
    if (!std::filesystem::exists(a)) {
      err << "nautc: error: --mpi needs the MPI runtime '" << a
          << "', which this nautc was installed without (build Nauticle with "
             "-DNAUT_WITH_MPI=ON: runtime/mpi/README.md)\n";
      return 1;
    }
  return 0;
}

}  // namespace

int compile_command(const CompileArgs& a, std::ostream& err) {
  if (overwrites_input(a.input, a.output, err) || overwrites_input(a.input, a.emit_cpp, err))
    return 1;
  const Layout layout = find_layout();
  FrontEndOptions fo;
  fo.lib_dir = layout.lib_dir;
  fo.fusion = a.fusion;
  FrontEnd fe;
  bool ok = run_front_end(a.input, fo, fe);
  if (ok && a.build.mpi) ok = mpi_capable(fe);
  if (report(fe, ok, err) != 0) return 1;
  const std::string source = generate(fe, a);
  if (!a.emit_cpp.empty()) {
    if (std::string e = write_file_atomic(a.emit_cpp, source); !e.empty()) {
      err << "nautc: error: " << e << "\n";
      return 1;
    }
  }
  if (!a.emit_project.empty()) {
    ProjectOptions po;
    po.case_name = file_stem(a.input);
    po.native = a.build.native;
    po.opt = a.build.opt;
    if (std::string e = emit_project(a.emit_project, source, layout, po); !e.empty()) {
      err << "nautc: error: " << e << "\n";
      return 1;
    }
  }
  std::string out = a.output;
  if (out.empty() && a.emit_cpp.empty() && a.emit_project.empty()) out = file_stem(a.input);
  if (out.empty()) return 0;
  if (a.build.mpi)  // --emit-cpp / --emit-project need no MPI runtime; the executable does
    if (int code = check_mpi_runtime(layout, err); code != 0) return code;
  return build_executable(source, out, layout, a.build, err);
}

int check_command(const std::string& path, std::ostream& err) {
  const Layout layout = find_layout();
  FrontEndOptions fo;
  fo.lib_dir = layout.lib_dir;
  fo.lower = true;  // lowering reports the few constructs that pass sema but cannot run
  FrontEnd fe;
  const bool ok = run_front_end(path, fo, fe);
  return report(fe, ok, err);
}

int import_command(const std::string& path, const std::string& out, std::ostream& out_stream,
                   std::ostream& err) {
#if defined(NAUT_HAVE_IMPORT) && defined(NAUT_HAVE_PRINTER)
  SourceManager sources;
  Diagnostics diags(sources);
  ReadResult rr = read_text_file(path);
  if (!rr.text) {
    err << "nautc: error: " << rr.error << "\n";
    return 1;
  }
  const std::uint32_t file = sources.add(path, std::move(*rr.text));
  ast::Module module;
  ImportReport rep;
  bool ok = false;
  std::string text;
  run_with_stack([&] {
    ok = import_xml(file, diags, module, rep) && !diags.has_errors();
    if (ok && !out.empty()) rebase_file_names(module, path, out, rep);
    if (ok) text = ast::print_module(module);
  });
  err << diags.render();
  for (const auto& e : rep.entries) err << path << ":" << e.line << ": note: " << e.text << "\n";
  if (!ok) return 1;
  if (out.empty()) {
    out_stream << text;
    return 0;
  }
  if (std::string e = write_file_atomic(out, text); !e.empty()) {
    err << "nautc: error: " << e << "\n";
    return 1;
  }
  return 0;
#else
  (void)path;
  (void)out;
  (void)out_stream;
  err << "nautc: error: this nautc was built without the XML importer\n";
  return 1;
#endif
}

}  // namespace naut::driver
