#pragma once
/// Name lookup in a module's scope and "did you mean" suggestions. Internal to sema.
///
/// An unqualified name in module m is, in order: one of m's own declarations; a built-in
/// (r id gid t dt pi e_x e_y e_z r_ij d_ij n_ij); a kernel name; a declaration of a module m
/// `use`s, when exactly one of them has that name. `mod.sym` names sym of a module m uses.
#include <string>
#include <string_view>
#include <vector>

#include "sema/context.hpp"

namespace naut::sema {

struct Lookup {
  Entity entity;                       ///< kind none when not found (or ambiguous)
  std::vector<std::string> ambiguous;  ///< qualified candidates when several modules have it
};

/// Looks `name` up from module `m` (creates kernel Symbols on first use).
Lookup lookup_name(Context& ctx, int m, const std::string& name);
/// The module named `name` that module `m` uses, or -1.
int used_module(const Context& ctx, int m, std::string_view name);

/// Names visible from module `m`: values (symbols, built-ins, kernel names) or, with
/// `functions`, callable names (fns, pairs, built-in functions).
std::vector<std::string> visible_names(const Context& ctx, int m, bool functions);
/// Optimal-string-alignment distance (adjacent transpositions count 1).
int edit_distance(std::string_view a, std::string_view b);
/// "; did you mean 'xyz'?" for the closest candidate within a small distance, else "".
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);
/// A field, r, id or gid: a value that has one value per particle (becomes X[i]/X[j] in pairs).
bool is_per_particle_leaf(const ast::Symbol& s);
/// r_ij, d_ij, n_ij or a let: a value that depends on the neighbour j.
bool is_pair_quantity(const ast::Symbol& s);
/// "const", "param", "var", "field", "built-in", "kernel name", … for messages.
std::string kind_word(const ast::Symbol& s);
/// "the const 'x'" style description used in messages: "const 'g'", "field 'v'".
std::string describe(const ast::Symbol& s);

}  // namespace naut::sema
