#pragma once
/// Shared state of one code generation run (internal to codegen): the writer, the expression
/// emitter and helpers for comments and #line directives.
#include <map>
#include <string>
#include <vector>

#include "codegen/codegen.hpp"
#include "codegen/expr.hpp"
#include "codegen/writer.hpp"
#include "lower/symmetry.hpp"

namespace naut::codegen {

/// A costly term of a neighbour pass's pair bodies that reads only j's values and globals,
/// computed once per particle before the pass (invariants.cpp).
struct PairInvariant {
  std::string array;  ///< its Scratch member ("td0")
  std::string type;   ///< double, V or M
  std::string at_j;   ///< the term as the pair body writes it at j
  std::string at_i;   ///< the same term at i (the body may read it there too)
  std::string local;  ///< the pass's pointer to the array ("T0")
};

struct Gen {
  Gen(const lower::LoopProgram& l, const SourceManager& s, const CodegenOptions& o)
      : lp(l), p(*l.program), sm(s), opt(o), ex(l) {}

  const lower::LoopProgram& lp;
  const ast::Program& p;
  const SourceManager& sm;
  const CodegenOptions& opt;
  ExprEmitter ex;
  Writer w;

  /// `#line N "file"` for a source range (nothing when disabled or the range is unknown).
  void line_directive(const SourceRange& r);
  /// The first line of the source text at `r`, as a safe comment body ("" if unknown).
  std::string source_comment(const SourceRange& r) const;
  std::string file_name(std::uint32_t file) const;
  /// How run-time messages name an equation: "equation 'contact' (case.ntl:21)" or
  /// "the equation at case.ntl:22".
  std::string message_label(const lower::Assign& a) const;
  bool has_scratch() const;

  /// pair_invariants()' results, computed once per loop.
  mutable std::map<const lower::Loop*, std::vector<PairInvariant>> invariants;
  /// cell_half_splits()' and half_sum_fields()' results, computed once per loop (the scratch
  /// struct, the invariants and every loop's writer ask for them).
  mutable std::map<const lower::Loop*, std::vector<lower::PairSplit>> splits;
  mutable std::map<const lower::Loop*, std::map<int, int>> sum_fields;
};

/// How an all-pairs loop runs on MPI ranks (mpi.cpp): a ring pass of r and at most one scalar
/// field read at j (`scalar`, -1: none). Not `ok` (with `why`, located at `at`): not supported.
struct RingPlan {
  bool ok = false;
  int scalar = -1;
  std::string why;
  SourceRange at;
};
RingPlan ring_plan(const lower::LoopProgram& lp, const lower::Loop& loop);

/// min or max over the components of the domain's cell size, as C++ (verlet.cpp).
std::string cell_extreme(const Gen& g, const char* op);
/// The C++ expression of the largest interaction radius when the case uses a Verlet list (every
/// neighbour pass has a constant or param radius, r is written, fusion on), else "" (verlet.cpp).
std::string verlet_reach(const Gen& g);
/// Writes `verlet()`, the step's nrt::VerletList (an #error under the MPI flavour).
void emit_verlet_accessor(Gen& g);
/// Whether the Verlet list must hold j == i: some neighbour pass of the step sums `including
/// self` (else the list leaves i out of its own candidates: 4 bytes per particle).
bool verlet_self(const Gen& g);
/// True when the instance's summand, radius or lets read the pair name `name` ("d_ij", "n_ij";
/// an even power of d_ij does not count: it is written with d2) (step.cpp).
bool instance_uses(const ast::Program& p, const ast::PairInstance& inst, const char* name);
/// A serial all-pairs pass whose sums have the parities `parity` (lower/symmetry.hpp), visiting
/// each unordered pair once: the HalfSum arrays H<id> and the nrt::half_pairs call (half.cpp).
/// Needs: `n` and the positions `X` (nrt::SoaPositions) declared before it.
void emit_half_pass(Gen& g, const lower::Loop& loop, const std::vector<lower::Parity>& parity);
/// In the tail loop after emit_half_pass: each sum's value at i, `s<id>` (and its stored copy).
void emit_half_values(Gen& g, const lower::Loop& loop);
/// How the sums of a neighbour loop that visits each pair once (nrt/half_cells.hpp) give their
/// terms to j: the case keeps a Verlet list, --no-half is not given and lower::half_cells_splits
/// proves every sum; else empty (half.cpp).
std::vector<lower::PairSplit> cell_half_splits(const Gen& g, const lower::Loop& loop);
/// The sums of such a loop accumulated in the array of the field their one user assigns (the
/// DEM force F = contact + walls: no array of its own), by sum id: the sum is used once, by one
/// equation without `where`, history or buffer, of its shape, that assigns a field no pair
/// body reads and that neither it nor an equation before it in the loop reads (half.cpp).
std::map<int, int> half_sum_fields(const Gen& g, const lower::Loop& loop);
/// Inside the pair body of such a pass: sum s's term added to i (`s<id>`) and, with its sign,
/// to a real j (`H<id>[j]`); split into the rest c<id> and the factors a<id>, b<id> of
/// lower::PairSplit, under the sum's guard at i or j (half.cpp).
void emit_half_term(Gen& g, const lower::Loop& loop, const lower::PairSum& s,
                    const lower::PairSplit& split, const ExprContext& c,
                    const std::string& comment);
/// True when every neighbour pass of the step visits each pair once: the Verlet list then holds
/// only the entries j > i (half.cpp).
bool verlet_half(const Gen& g);
/// The invariants of `loop`: none for plain and all-pairs loops or when
/// CodegenOptions::pair_invariants is off. The passes share the Scratch arrays (each recomputes
/// them): `t<d|v|m><k>`, the k-th of its type (double, V, M) in the pass.
/// Computed on the first call for a loop, then read from Gen::invariants.
const std::vector<PairInvariant>& pair_invariants(const Gen& g, const lower::Loop& loop);
/// Writes the loop computing the invariants over every particle, ghosts included (after the
/// pass's refreshes), and their `local` pointers; returns the emitter's replacements (both
/// ends' texts → `local[j]` / `local[i]`) for the pair bodies.
Cse emit_pair_invariants(Gen& g, const std::vector<PairInvariant>& inv);
/// How a neighbour pass finds its candidates: scanning the 27 cells around i, or reading the
/// step's pair list (nrt/pair_list.hpp), which the first pass of a group builds.
enum class ListUse : std::uint8_t { cells, build, read };
/// For every stage: the neighbour passes that run between two position updates share one pair
/// list when there are two or more of them (scratch.cpp).
std::vector<ListUse> plan_pair_lists(const lower::LoopProgram& lp);
/// A global equation of the step: `G.x = …;` with its finite (and, for dt, positive) check
/// (globals.cpp).
void write_global(Gen& g, const lower::GlobalSet& gs);
/// A reduction of the step: `const T R<id> = s.reduce_<op>(s.n, …);` (globals.cpp).
void write_reduce(Gen& g, const lower::Reduce& r);
/// Writes `nrt::Status Case::step(nrt::CaseState<Case>& s) { … }` (step.cpp).
void emit_step(Gen& g);
/// Before a neighbour pass: for each of its pair radii that reads a var or field the step writes,
/// `return s.radius_exceeded(...)` when the radius (its largest value over the particles) has
/// grown beyond the smallest cell width (Case::create checks the start).
void emit_step_radius_checks(Gen& g, const lower::Loop& loop);
/// Writes `struct Scratch` (the step's scratch arrays), nothing if the step needs none.
void emit_scratch(Gen& g);

}  // namespace naut::codegen
