#pragma once
/// Newton's third law at compile time: whether the summand e(i, j) of a pair sum is symmetric
/// (e(j, i) = e(i, j)) or antisymmetric (e(j, i) = -e(i, j)) as a mathematical function, so
/// that an all-pairs pass may visit each unordered pair once and give the term to both ends
/// (codegen/half.cpp, nrt/half_pairs.hpp).
///
/// The proof: the summand (its lets and fn calls inlined) is put in a canonical form twice,
/// as written and with i and j swapped (field[i] <-> field[j], r/id/gid at i -> at j,
/// r_ij -> -r_ij, n_ij -> -n_ij; d_ij, globals and constants unchanged). The canonical form
/// flattens + and *, sorts the operands of commutative operations (scalar factors only: vector
/// and matrix factors keep their order) and pulls every negation out into one sign; odd, even
/// and bilinear built-ins (sin, abs, norm, dot, cross, perp, ...) move signs through, any other
/// call needs arguments of sign +. Equal bodies prove the relation (the sign tells which);
/// anything else, and anything it does not model (rand, reductions, nested pair calls), is
/// `unknown`. Every rewrite is an identity, so a proof is sound (up to rounding: the swapped
/// term is computed as ±e(i, j), not as e(j, i)); it is not complete.
///
/// Needs: a checked Program (sema: types, symbols, fn expansions, pair instances).
/// Guarantees: `half_loop_parities` returns, for an all-pairs loop whose every sum is proved
/// and has no `including self`, one parity per sum (in Loop::sums order); else empty.
/// `half_cells_parities` does the same for a neighbour loop (nrt/half_cells.hpp) whose sums
/// are needed at every particle (no guard) and whose radii are the same from both ends.
#include <vector>

#include "lower/ir.hpp"

namespace naut::lower {

enum class Parity : std::uint8_t { unknown, symmetric, antisymmetric };

/// The parity of one pair instance's summand (`unknown` when it cannot be proved).
Parity pair_parity(const ast::Program& program, const ast::PairInstance& instance);

/// One parity per sum of an all-pairs loop when the whole pass can visit each pair once
/// (every sum `within all`, none `including self`, every summand proved); else empty.
std::vector<Parity> half_loop_parities(const ast::Program& program, const Loop& loop);

/// One parity per sum of a neighbour (`cells`) loop when it can visit each pair once: no loop
/// or sum guard, no `including self`, every radius the cell, a constant or param, or a per-pair
/// expression proved symmetric (`R[i] + R[j]`), and every summand proved; else empty.
std::vector<Parity> half_cells_parities(const ast::Program& program, const Loop& loop);

}  // namespace naut::lower
