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
/// `half_cells_splits` does the same for a neighbour loop (nrt/half_cells.hpp) whose radii are
/// the same from both ends, where a summand may also be a product of one-sided scalar factors
/// (`m[j] / rho[j]`, `rho[i]`) and a proved rest: e(i, j) = F(i, j) c(i, j) with
/// c(j, i) = ±c(i, j), so that j receives ±F(j, i) c(i, j).
#include <vector>

#include "lower/ir.hpp"

namespace naut::lower {

enum class Parity : std::uint8_t { unknown, symmetric, antisymmetric };

/// The parity of one pair instance's summand (`unknown` when it cannot be proved).
Parity pair_parity(const ast::Program& program, const ast::PairInstance& instance);

/// One parity per sum of an all-pairs loop when the whole pass can visit each pair once
/// (every sum `within all`, none `including self`, every summand proved); else empty.
std::vector<Parity> half_loop_parities(const ast::Program& program, const Loop& loop);

/// A factor of a summand that reads only one end of the pair (and globals or constants): the
/// summand is the product of its factors (a divisor: `divides`) and the rest.
struct SideFactor {
  const ast::Expr* expr = nullptr;
  bool divides = false;
};

/// How one sum of a pass that visits each pair once gives its term to j: the parity of the
/// rest after the one-sided factors (none when the whole summand is proved).
struct PairSplit {
  Parity parity = Parity::unknown;
  std::vector<SideFactor> factors;
};

/// One split per sum of a neighbour (`cells`) loop when it can visit each pair once: no
/// `including self`, every radius the cell, a constant or param, or a per-pair expression
/// proved symmetric (`R[i] + R[j]`), and every summand proved, as a whole or after its
/// one-sided factors; else empty. Guards (sums needed only where a condition holds) do not
/// prevent it: the pass then computes those sums at every particle.
std::vector<PairSplit> half_cells_splits(const ast::Program& program, const Loop& loop);

}  // namespace naut::lower
