// nautc: the Nauticle compiler's command line (see /work/shared/design/executable.md).
#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>
#include <string>

#include "driver/commands.hpp"

#ifndef NAUT_VERSION
#define NAUT_VERSION "0.0.0"
#endif

namespace {

using naut::driver::CompileArgs;

int run_check(int argc, char** argv) {
  CLI::App app{"nautc check: check a case (diagnostics only)", "nautc check"};
  std::string path;
  app.add_option("CASE", path, "the .ntl case")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  return naut::driver::check_command(path, std::cerr);
}

int run_import(int argc, char** argv) {
  CLI::App app{"nautc import: convert an original Nauticle XML case to .ntl", "nautc import"};
  std::string path, out;
  app.add_option("CASE", path, "the .xml case")->required();
  app.add_option("-o,--output", out, "the .ntl file to write (default: standard output)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  return naut::driver::import_command(path, out, std::cout, std::cerr);
}

int run_prepare(int argc, char** argv) {
  CLI::App app{
      "nautc prepare: precompile the runtime header for the default build flags (the build and "
      "`cmake --install` run it; optional: builds work without it, only slower)",
      "nautc prepare"};
  naut::driver::BuildOptions opts;
  bool no_native = false;
  app.add_option("--opt", opts.opt, "for builds with this -O level (default 3)")
      ->check(CLI::IsMember({"0", "1", "2", "3", "s", "fast", "g"}));
  app.add_flag("--no-native", no_native, "for builds with --no-native");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  opts.opt_given = app.count("--opt") > 0;
  opts.native = !no_native;
  return naut::driver::prepare_pch(naut::driver::find_layout(), opts, std::cerr);
}

int run_compile(int argc, char** argv) {
  CLI::App app{
      "nautc: compile a Nauticle case (.ntl) into an OpenMP executable\n\n"
      "  nautc CASE.ntl -o CASE            build the executable\n"
      "  nautc CASE.ntl -o CASE --mpi      build it for MPI ranks: mpiexec -n N ./CASE\n"
      "  nautc CASE.ntl --emit-cpp FILE    write the generated C++\n"
      "  nautc CASE.ntl --emit-project DIR write a standalone CMake project\n"
      "  nautc check CASE.ntl              diagnostics only\n"
      "  nautc import CASE.xml -o CASE.ntl convert an original Nauticle XML case\n"
      "  nautc prepare                     precompile the runtime header (faster first builds)\n",
      "nautc"};
  CompileArgs a;
  bool version = false, no_native = false, no_fusion = false, no_line = false, no_half = false,
       no_invariants = false;
  app.add_option("CASE", a.input, "the .ntl case");
  app.add_option("-o,--output", a.output, "the executable to write (default: the case's name)");
  app.add_option("--emit-cpp", a.emit_cpp, "write the generated C++ to FILE");
  app.add_option("--emit-project", a.emit_project, "write a standalone CMake project to DIR");
  app.add_option("--opt", a.build.opt, "optimisation level (-O): 0, 1, 2, 3, s, fast, g")
      ->check(CLI::IsMember({"0", "1", "2", "3", "s", "fast", "g"}));
  app.add_flag("--no-native", no_native,
               "do not compile for this machine's CPU (no -march=native)");
  app.add_flag("--debug", a.build.debug, "build with debug information (-g; -O0 unless --opt)");
  app.add_flag("--no-fusion", no_fusion, "one loop per equation (no loop or pair-pass fusion)");
  app.add_flag("--no-half", no_half,
               "pair passes (`within all` and neighbour passes) visit every ordered pair, even "
               "where the sums are proved (anti)symmetric and each pair could be visited once "
               "(Newton's third law)");
  app.add_flag("--no-invariants", no_invariants,
               "neighbour passes compute every term per pair, even one that reads only the "
               "neighbour's values (m[j] / rho[j]) and could be computed once per particle");
  app.add_flag("--no-line", no_line, "no #line directives back to the .ntl source");
  app.add_flag("--mpi", a.build.mpi,
               "build an MPI executable (Open MPI, parallel HDF5; run with mpiexec -n N)");
  app.add_flag("-v,--verbose", a.build.verbose, "say what the build does (cache hits, commands)");
  app.add_flag("--version", version, "print the version and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if (version) {
    std::cout << "nautc " << NAUT_VERSION << "\n";
    return 0;
  }
  a.build.native = !no_native;
  a.build.opt_given = app.count("--opt") > 0;
  a.fusion = !no_fusion;
  a.half = !no_half;
  a.invariants = !no_invariants;
  a.line_directives = !no_line;
  if (a.input.empty()) {
    std::cerr << "nautc: error: no case given\n" << app.help();
    return 1;
  }
  return naut::driver::compile_command(a, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGPIPE, SIG_IGN);  // `nautc … 2>&1 | head` must not kill a build half-way
  if (argc >= 2) {
    const std::string sub = argv[1];
    if (sub == "check") return run_check(argc - 1, argv + 1);
    if (sub == "import") return run_import(argc - 1, argv + 1);
    if (sub == "prepare") return run_prepare(argc - 1, argv + 1);
  }
  return run_compile(argc, argv);
}
