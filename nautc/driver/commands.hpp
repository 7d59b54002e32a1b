#pragma once
/// The driver's subcommands, callable from tests: compile (-o / --emit-cpp / --emit-project),
/// check and import. Each returns the process exit code (0 ok, 1 user error, 3 internal error)
/// and writes diagnostics and reports to `err`.
#include <iosfwd>
#include <string>

#include "driver/build.hpp"

namespace naut::driver {

struct CompileArgs {
  std::string input;         ///< the .ntl case
  std::string output;        ///< -o; empty: the case's stem when nothing else is requested
  std::string emit_cpp;      ///< --emit-cpp FILE
  std::string emit_project;  ///< --emit-project DIR
  bool fusion = true;
  bool half = true;  ///< all-pairs passes visit each pair once where proved (--no-half: off)
  bool invariants =
      true;  ///< per-particle terms of pair bodies once per particle (--no-invariants)
  bool line_directives = true;
  BuildOptions build;
};

int compile_command(const CompileArgs& args, std::ostream& err);
int check_command(const std::string& path, std::ostream& err);
int import_command(const std::string& path, const std::string& out, std::ostream& out_stream,
                   std::ostream& err);

}  // namespace naut::driver
