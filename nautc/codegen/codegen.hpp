#pragma once
/// Code generation: the loop IR of a checked case → one C++ translation unit against the
/// runtime (runtime/API.md, tests/runtime/hand_case.cpp).
///
/// Needs: a LoopProgram from naut::lower_program (no errors) and the SourceManager holding the
/// case's files (for `#line`).
/// Guarantees: the text is deterministic and clang-format-like readable, in one fixed skeleton:
/// banner, includes, constants, the Case struct (Fields as structure of arrays, Globals, info,
/// create, step, output_interval) and `main` calling `nrt::run_case<Case>`. Every name from the
/// case is prefixed (`f_` field, `g_` var/param, `c_` const, `l_` let, `h_` history) so it cannot
/// collide with C++ or the runtime; every string from the case is an escaped C++ literal. Hot
/// loops make no virtual calls, std::function calls or heap allocations. Each equation's written
/// values are checked for NaN/Inf (a mask OR-ed in the loop); a failure names the equation,
/// field and particle. With `line_directives`, a `#line N "FILE"` precedes each equation's code.
#include <string>
#include <vector>

#include "diag/source.hpp"
#include "lower/ir.hpp"

namespace naut {

struct CodegenOptions {
  std::string case_name = "case";  ///< the case's name (file stem) as the runtime shows it
  std::string source_name;         ///< the banner's file name (default: case_name + ".ntl")
  std::string source_dir = ".";    ///< base of the case's relative file paths at run time
  bool line_directives = true;
  /// Neighbour passes read a Verlet list (nrt/verlet.hpp) kept across steps when the case allows
  /// it (fused, r written, every radius a constant or param, a skin that is not statically 0);
  /// its order differs from scanning the cells every step, so such a case is no longer bit-equal
  /// to its --no-fusion form (equal to rounding; tests/unit/codegen/verlet_e2e_test.cpp). Its
  /// reference positions are an output field, "nrt.list_r". false: the passes between two
  /// position updates share a list recorded by the first (same order as the cells: bit-equal).
  /// The MPI flavour sets it false (VerletList uses the serial State's grid and stale flag).
  bool verlet = true;
  /// An all-pairs pass (serial flavour) whose sums are all proved symmetric or antisymmetric in i
  /// and j (lower/symmetry.hpp) visits each unordered pair once and gives the term to both ends
  /// (codegen/half.cpp, nrt/half_pairs.hpp); its tail equations then run in a loop of their own.
  /// Equal to the full loop to rounding, not bit for bit. false: every ordered pair (--no-half).
  bool half = true;
  /// A neighbour pass computes the costly terms of its pair bodies that read only j (m[j] /
  /// rho[j]) once per particle into a scratch array before it, not once per pair
  /// (codegen/invariants.cpp). Bit-identical either way. false: --no-invariants.
  bool pair_invariants = true;
};

/// One reason the case cannot run on MPI ranks (nautc --mpi reports each as an error at `range`).
struct MpiProblem {
  SourceRange range;
  std::string message;
};
/// Empty when the generated code runs on MPI ranks (compiled with -DNRT_MPI): every `within all`
/// sum reads at j only r and at most one scalar field (a ring pass; see runtime/mpi/README.md).
std::vector<MpiProblem> mpi_problems(const lower::LoopProgram& program);

std::string generate_cpp(const lower::LoopProgram& program, const SourceManager& sources,
                         const CodegenOptions& opts);

namespace codegen {
/// `s` as a C++ string literal (quotes, backslashes, control and non-ASCII bytes escaped; `?`
/// escaped to defeat trigraphs): safe for any bytes.
std::string cpp_string(std::string_view s);
/// The C++ identifier for a case symbol: prefix + name, with '.' (module) spelled "__" and any
/// other byte outside [A-Za-z0-9_] hex-escaped, so distinct names stay distinct.
std::string mangle(std::string_view prefix, std::string_view name);
/// A double as a C++ literal that reads back exactly (hex float for non-representable decimals
/// is avoided: shortest round-trip decimal, with a ".0" when integral; inf/nan spelled out).
std::string cpp_double(double v);
}  // namespace codegen

}  // namespace naut
