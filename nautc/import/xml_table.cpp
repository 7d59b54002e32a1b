#include "import/xml_table.hpp"

#include <algorithm>
#include <iterator>

namespace naut::xml {

namespace {

using K = FnKind;
using R = ResultRule;

constexpr std::string_view no_eq = "has no .ntl equivalent";
constexpr std::string_view form2016 = "belongs to the 2016 form, which the importer does not read";
constexpr std::string_view later = "appears only in later (YAML-era) versions of the original";
constexpr std::string_view sph_note = "";
constexpr std::string_view dem_note =
    "dem_l/dem_a: the original multiplied the friction by −F_n even when the normal force turned "
    "attractive (reversing friction); lib/dem.ntl clips it at zero";

// clang-format off
/// THE mapping table. Interactions name the pair in lib/MODULE.ntl that implements them.
constexpr FnInfo table[] = {
    // element-wise math, same name
    {"abs", 1, 1, K::same, "abs"}, {"sqrt", 1, 1, K::same, "sqrt"}, {"exp", 1, 1, K::same, "exp"},
    {"log", 1, 1, K::same, "log"}, {"sin", 1, 1, K::same, "sin"}, {"cos", 1, 1, K::same, "cos"},
    {"tan", 1, 1, K::same, "tan"}, {"asin", 1, 1, K::same, "asin"},
    {"acos", 1, 1, K::same, "acos"}, {"atan", 1, 1, K::same, "atan"},
    {"sinh", 1, 1, K::same, "sinh"}, {"cosh", 1, 1, K::same, "cosh"},
    {"tanh", 1, 1, K::same, "tanh"}, {"sgn", 1, 1, K::same, "sign"},
    {"floor", 1, 1, K::same, "floor", "", -1, R::none, 0,
     "floor/trunc: the original added 1e-6 before rounding down; .ntl does not"},
    {"atan2", 2, 2, K::same, "atan2"}, {"min", 2, 2, K::same, "min"},
    {"max", 2, 2, K::same, "max"}, {"mod", 2, 2, K::same, "mod"},
    {"cross", 2, 2, K::same, "cross"}, {"trace", 1, 1, K::same, "trace"},
    {"determinant", 1, 1, K::same, "det"}, {"inverse", 1, 1, K::same, "inverse"},
    {"limit", 3, 3, K::same, "clamp"},
    {"rand", 2, 2, K::same, "rand", "", -1, R::none, 0,
     "rand: .ntl's rand is reproducible (seeded, keyed by particle, call site and step); the "
     "original drew rand()%10000/1e4 from an unseeded generator"},
    // translated by hand
    {"cot", 1, 1, K::special, "cot"}, {"acot", 1, 1, K::special, "acot"},
    {"coth", 1, 1, K::special, "coth"},
    {"trunc", 1, 1, K::special, "trunc", "", -1, R::none, 0,
     "floor/trunc: the original added 1e-6 before rounding down; .ntl does not"},
    {"magnitude", 1, 1, K::special, "norm"}, {"transpose", 1, 1, K::special, "transpose"},
    {"identity", 1, 1, K::special, "identity"}, {"if", 3, 3, K::special, "if"},
    {"elem", 3, 3, K::special, "elem"},
    // comparisons and logic
    {"lt", 2, 2, K::compare, "<"}, {"gt", 2, 2, K::compare, ">"},
    {"lte", 2, 2, K::compare, "<=", "", -1, R::none, 0,
     "the original (X) evaluated `lte`/`gte` as strict `lt`/`gt` (a bug); imported as `<=`/`>=`"},
    {"gte", 2, 2, K::compare, ">=", "", -1, R::none, 0,
     "the original (X) evaluated `lte`/`gte` as strict `lt`/`gt` (a bug); imported as `<=`/`>=`"},
    {"eq", 2, 2, K::compare, "=="}, {"neq", 2, 2, K::compare, "!="},
    {"and", 2, 2, K::logic, "and"}, {"or", 2, 2, K::logic, "or"},
    {"xor", 2, 2, K::logic, "xor"}, {"not", 1, 1, K::logic, "not"},
    // reductions over all particles
    {"fsum", 1, 1, K::reduction, "sum"}, {"fmean", 1, 1, K::reduction, "mean"},
    {"fmax", 1, 1, K::reduction, "max"}, {"fmin", 1, 1, K::reduction, "min"},
    // time integrators
    {"euler", 3, 3, K::integrator, "euler"}, {"predictor", 3, 3, K::integrator, "predictor"},
    {"corrector", 3, 3, K::integrator, "corrector"},
    {"verlet_r", 4, 4, K::integrator, "verlet_r"}, {"verlet_v", 3, 3, K::integrator, "verlet_v"},
    // interactions (pairs in lib/)
    {"sph_s", 5, 5, K::interaction, "S", "sph", 3, R::like_arg, 0, sph_note},
    {"sph_x", 5, 5, K::interaction, "X", "sph", 3, R::like_arg, 0, sph_note},
    {"sph_i", 5, 5, K::interaction, "I", "sph", 3, R::square, 0,
     "the original's (X) sph_I used the kernel derivative instead of the kernel (a bug); "
     ".ntl's sph.I uses the kernel"},
    {"sph_g00", 5, 5, K::interaction, "G00", "sph", 3, R::gradient, 0},
    {"sph_g01", 5, 5, K::interaction, "G01", "sph", 3, R::gradient, 0},
    {"sph_g10", 5, 5, K::interaction, "G10", "sph", 3, R::gradient, 0},
    {"sph_g11", 5, 5, K::interaction, "G11", "sph", 3, R::gradient, 0},
    {"sph_g", 5, 5, K::interaction, "G", "sph", 3, R::gradient, 0},
    {"sph_d00", 5, 5, K::interaction, "D00", "sph", 3, R::divergence, 0},
    {"sph_d01", 5, 5, K::interaction, "D01", "sph", 3, R::divergence, 0},
    {"sph_d10", 5, 5, K::interaction, "D10", "sph", 3, R::divergence, 0},
    {"sph_d11", 5, 5, K::interaction, "D11", "sph", 3, R::divergence, 0},
    {"sph_d", 5, 5, K::interaction, "D", "sph", 3, R::divergence, 0},
    {"sph_l0", 5, 5, K::interaction, "L0", "sph", 3, R::like_arg, 0},
    {"sph_l1", 6, 6, K::interaction, "L1", "sph", 4, R::like_arg, 1,
     "the original (X) took sph_L1's kernel index from its density argument (a bug); .ntl "
     "uses the kernel argument"},
    {"sph_l2", 5, 5, K::interaction, "L2", "sph", 3, R::like_arg, 0},
    {"sph_a", 5, 5, K::interaction, "A", "sph", 3, R::vector},
    {"sph_t", 6, 6, K::interaction, "T", "sph", 4, R::vector},
    {"neighbors", 1, 1, K::interaction, "neighbors", "sph", -1, R::scalar, 0,
     "neighbors(R): the original counted d < R + ε, lib/sph.ntl counts d < R (a neighbour "
     "exactly at R is no longer counted)"},
    {"dem_l", 7, 7, K::interaction, "l", "dem", -1, R::vector, 0, dem_note, "l2d"},
    {"dem_a", 7, 7, K::interaction, "a", "dem", -1, R::torque, 0, dem_note, "a2d"},
    {"sfm", 10, 10, K::interaction, "sfm", "sfm", -1, R::vector},
    {"nbody", 2, 2, K::interaction, "nbody", "gravity", -1, R::vector},
    {"dvm", 2, 2, K::interaction, "dvm", "dvm", -1, R::vector, 0,
     "dvm: the original summed with the opposite sign of the usual Biot–Savart law (clockwise "
     "for positive ω); lib/dvm.ntl uses the usual sign, so the induced velocities change sign",
     "", 2},
    {"md", 3, 3, K::interaction, "md", "md", -1, R::vector},
    // no equivalent
    {"eigsys", 1, 1, K::none, "", "", -1, R::none, 0, no_eq},
    {"eigval", 1, 1, K::none, "", "", -1, R::none, 0, no_eq},
    {"deq", 1, 1, K::none, "", "", -1, R::none, 0, no_eq},
    {"der", 1, 1, K::none, "", "", -1, R::none, 0, no_eq},
    {"logm", 1, 1, K::none, "", "", -1, R::none, 0, no_eq},
    {"div", 0, 99, K::none, "", "", -1, R::none, 0, "was never implemented by the original"},
    {"grad", 0, 99, K::none, "", "", -1, R::none, 0, "was never implemented by the original"},
    {"int1", 0, 99, K::none, "", "", -1, R::none, 0, form2016},
    {"int2", 0, 99, K::none, "", "", -1, R::none, 0, form2016},
    {"sph_l00", 0, 99, K::none, "", "", -1, R::none, 0, form2016},
    {"sph_s00", 0, 99, K::none, "", "", -1, R::none, 0, form2016},
    {"sph_x00", 0, 99, K::none, "", "", -1, R::none, 0, form2016},
    {"dem", 0, 99, K::none, "", "", -1, R::none, 0, form2016},
    {"neighbours", 0, 99, K::none, "", "", -1, R::none, 0, form2016},
    {"hysteron", 0, 99, K::none, "", "", -1, R::none, 0, later},
    {"nrand", 0, 99, K::none, "", "", -1, R::none, 0, later},
    {"lnrand", 0, 99, K::none, "", "", -1, R::none, 0, later},
    {"urand", 0, 99, K::none, "", "", -1, R::none, 0, later},
    {"kuramoto", 0, 99, K::none, "", "", -1, R::none, 0, later},
    {"occlusion", 0, 99, K::none, "", "", -1, R::none, 0, later},
};
// clang-format on

constexpr std::string_view kernels[] = {"Wp22210", "Wp22220", "Wp22230", "Wp32210",
                                        "Wp32220", "Wp32230", "Wp52210", "Wp52220",
                                        "Wp52230", "We21010", "We21020", "We21030"};

constexpr std::string_view original_builtins[] = {
    "r",   "id",  "gid",   "dt",     "pi",       "true",      "false", "e_i",
    "e_j", "e_k", "ASCII", "BINARY", "periodic", "symmetric", "cutoff"};

constexpr std::string_view ntl_keywords[] = {
    "dimensions", "use",  "seed",  "const", "param",  "var", "field",  "domain", "particles",
    "fn",         "pair", "step",  "run",   "output", "let", "sum",    "within", "including",
    "self",       "plus", "where", "until", "every",  "as",  "fields", "and",    "or",
    "not",        "true", "false", "for",   "steps",  "all"};

constexpr std::string_view ntl_builtins[] = {
    "r",          "id",        "t",         "pi",           "e_x",      "e_y",
    "e_z",        "r_ij",      "d_ij",      "n_ij",         "abs",      "sqrt",
    "cbrt",       "exp",       "log",       "log10",        "sin",      "cos",
    "tan",        "asin",      "acos",      "atan",         "sinh",     "cosh",
    "tanh",       "floor",     "ceil",      "round",        "sign",     "atan2",
    "pow",        "clamp",     "mod",       "dot",          "cross",    "perp",
    "norm",       "normalize", "outer",     "emul",         "ediv",     "transpose",
    "trace",      "det",       "inverse",   "identity",     "if",       "rand",
    "euler",      "predictor", "corrector", "verlet_r",     "verlet_v", "mean",
    "min",        "max",       "kernel",    "kernel_deriv", "elem",     "vtk",
    "vtk_binary", "hdf5",      "none",      "cell",         "lattice",  "file",
    "snapshot",   "boundary",  "periodic",  "symmetric",    "cutoff",   "kernel_deriv_over_d"};

constexpr std::string_view kernel_families[] = {
    "quadratic", "cubic", "wendland_c2", "wendland_c4", "quintic", "gaussian", "tophat", "cone"};

constexpr std::string_view modules[] = {"sph", "dem", "sfm", "gravity", "dvm", "md"};

template <std::size_t N>
bool contains(const std::string_view (&a)[N], std::string_view s) {
  return std::find(std::begin(a), std::end(a), s) != std::end(a);
}

}  // namespace

const FnInfo* find_function(std::string_view key) {
  for (const FnInfo& f : table)
    if (f.key == key) return &f;
  return nullptr;
}

std::span<const FnInfo> function_table() {
  return table;
}

std::span<const std::string_view> kernel_names() {
  return kernels;
}
bool is_kernel_name(std::string_view name) {
  return contains(kernels, name);
}

bool is_original_builtin(std::string_view name) {
  std::string n(name);
  std::replace(n.begin(), n.end(), '.', '_');
  return contains(original_builtins, n) || is_kernel_name(n);
}

std::optional<std::string> ntl_reserved_reason(std::string_view name) {
  std::string n(name);
  if (n.size() >= 2 && n[0] == '_' && n[1] == '_') return "names starting with `__` are reserved";
  if (contains(ntl_keywords, n)) return "`" + n + "` is a keyword in .ntl";
  if (n == "t") return "`t` is the built-in time in .ntl";
  if (contains(ntl_builtins, n)) return "`" + n + "` is a built-in name in .ntl";
  for (std::string_view fam : kernel_families) {
    if (n == fam) return "`" + n + "` is a kernel name in .ntl";
    for (std::string_view suffix : {"_1d", "_2d", "_3d"})
      if (n == std::string(fam) + std::string(suffix))
        return "`" + n + "` is a kernel name in .ntl";
  }
  if (n.starts_with("Wp") && n.size() == 7) return "`" + n + "` is a kernel name in .ntl";
  if (contains(modules, n)) return "`" + n + "` is a library module name in .ntl";
  return std::nullopt;
}

}  // namespace naut::xml
