#include "lower/lower.hpp"

#include <algorithm>
#include <cassert>
#include <optional>
#include <set>

#include "lower/transient.hpp"
#include "lower/walk.hpp"

namespace naut {
namespace {

using ast::Call;
using ast::CallKind;
using ast::Expr;
using ast::Program;
using lower::Assign;
using lower::equation_label;
using lower::for_each_child;
using lower::is_particle_symbol;
using lower::is_qualified_name;
using lower::Loop;
using lower::LoopKind;
using lower::LoopProgram;
using lower::PairSum;
using lower::symbol_of;
using lower::TargetKind;

constexpr std::size_t max_loop_equations = 32;  // one bit each in the generated NaN mask

std::string builtin_name(const Call& c) {
  return c.builtin.empty() ? c.callee : c.builtin;
}

/// True when `e` calls something of `kind` (a `fn` call's expansion included).
bool contains_call(const Expr& e, CallKind kind) {
  if (const auto* c = std::get_if<Call>(&e.node); c && c->kind == kind) return true;
  bool found = false;
  for_each_child(e, [&](const Expr& ch) { found = found || contains_call(ch, kind); });
  return found;
}

bool contains_pair(const Expr& e) {
  return contains_call(e, CallKind::pair);
}
bool contains_reduction(const Expr& e) {
  return contains_call(e, CallKind::reduction);
}

bool same_expr(const Program& p, const Expr* a, const Expr* b);

/// Two checked expressions that evaluate the same thing the same way (same tree, same
/// symbols, same literals); false when unsure.
bool same_node(const Program& p, const Expr& a, const Expr& b) {
  if (a.node.index() != b.node.index()) return false;
  if (const auto* x = std::get_if<ast::NumberLit>(&a.node))
    return x->value == std::get<ast::NumberLit>(b.node).value;
  if (const auto* x = std::get_if<ast::BoolLit>(&a.node))
    return x->value == std::get<ast::BoolLit>(b.node).value;
  if (const auto* x = std::get_if<ast::NameRef>(&a.node)) {
    const int s = symbol_of(p, a);
    return s == symbol_of(p, b) && (s >= 0 || x->name == std::get<ast::NameRef>(b.node).name);
  }
  if (is_qualified_name(p, a) || is_qualified_name(p, b))
    return is_qualified_name(p, a) && is_qualified_name(p, b) && symbol_of(p, a) == symbol_of(p, b);
  if (const auto* x = std::get_if<ast::Member>(&a.node)) {
    const auto& y = std::get<ast::Member>(b.node);
    return x->member == y.member && same_expr(p, x->base.get(), y.base.get());
  }
  if (const auto* x = std::get_if<ast::Unary>(&a.node)) {
    const auto& y = std::get<ast::Unary>(b.node);
    return x->op == y.op && same_expr(p, x->operand.get(), y.operand.get());
  }
  if (const auto* x = std::get_if<ast::Binary>(&a.node)) {
    const auto& y = std::get<ast::Binary>(b.node);
    return x->op == y.op && same_expr(p, x->lhs.get(), y.lhs.get()) &&
           same_expr(p, x->rhs.get(), y.rhs.get());
  }
  if (const auto* x = std::get_if<ast::Conditional>(&a.node)) {
    const auto& y = std::get<ast::Conditional>(b.node);
    return same_expr(p, x->cond.get(), y.cond.get()) &&
           same_expr(p, x->then_expr.get(), y.then_expr.get()) &&
           same_expr(p, x->else_expr.get(), y.else_expr.get());
  }
  if (const auto* x = std::get_if<Call>(&a.node)) {
    const auto& y = std::get<Call>(b.node);
    if (x->kind != y.kind || x->builtin != y.builtin || x->callee != y.callee) return false;
    if (x->kind == CallKind::function) return same_expr(p, x->expansion.get(), y.expansion.get());
    if (x->kind != CallKind::builtin || x->args.size() != y.args.size()) return false;
    for (std::size_t k = 0; k < x->args.size(); ++k)
      if (!same_expr(p, x->args[k].get(), y.args[k].get())) return false;
    return true;
  }
  if (const auto* x = std::get_if<ast::VectorLit>(&a.node)) {
    const auto& y = std::get<ast::VectorLit>(b.node);
    if (x->elems.size() != y.elems.size()) return false;
    for (std::size_t k = 0; k < x->elems.size(); ++k)
      if (!same_expr(p, x->elems[k].get(), y.elems[k].get())) return false;
    return true;
  }
  return false;  // PairRef: not in a per-particle condition
}

bool same_expr(const Program& p, const Expr* a, const Expr* b) {
  if (!a || !b) return a == b;
  return a->type == b->type && same_node(p, *a, *b);
}

/// Per-particle symbols read at i and at j, and globals read.
struct Access {
  std::set<int> at_i, at_j, globals;
  void merge(const Access& o) {
    at_i.insert(o.at_i.begin(), o.at_i.end());
    at_j.insert(o.at_j.begin(), o.at_j.end());
    globals.insert(o.globals.begin(), o.globals.end());
  }
  bool reads(int s) const { return at_i.count(s) || at_j.count(s); }
};

/// What one equation needs before its own write.
struct Hoisted {
  std::vector<const Call*> sums;         ///< pair calls evaluated in the equation's loop
  std::vector<const Call*> stored_sums;  ///< pair calls inside reductions (need arrays)
  std::vector<const Call*> reductions;   ///< innermost first
  Access sum_reads;                      ///< what `sums` read (r at i and j included)
};

class Lowerer {
 public:
  Lowerer(const Program& p, Diagnostics& d, const LowerOptions& o) : p_(p), diags_(d), opt_(o) {
    out_.program = &p;
    out_.r_symbol = p.find("r");
  }

  LoopProgram run() {
    number_rand_sites();
    find_history();
    if (p_.step) {
      int index = 0;
      for (const auto& eq : p_.step->equations) lower_equation(eq, index++);
    }
    close_loop();
    return std::move(out_);
  }

 private:
  // ------------------------------------------------------------ analysis helpers

  const ast::PairInstance* instance_of(const Call& c) const {
    if (c.instance < 0 || c.instance >= static_cast<int>(p_.pair_instances.size())) return nullptr;
    return &p_.pair_instances[c.instance];
  }

  /// Reads of `e` evaluated at particle i; `side_j` marks a pair body's j-side leaves.
  void collect_reads(const Expr& e, Access& a) const {
    if (const auto* pr = std::get_if<ast::PairRef>(&e.node)) {
      int s = symbol_of(p_, e);
      if (s >= 0) (pr->side == ast::Side::j ? a.at_j : a.at_i).insert(s);
      return;
    }
    if (std::holds_alternative<ast::NameRef>(e.node) || is_qualified_name(p_, e)) {
      int s = symbol_of(p_, e);
      if (s < 0) return;
      const auto k = p_.symbols[s].kind;
      if (is_particle_symbol(p_, s))
        a.at_i.insert(s);
      else if (k == ast::SymbolKind::var || k == ast::SymbolKind::param ||
               k == ast::SymbolKind::builtin)
        a.globals.insert(s);
      return;
    }
    if (const auto* c = std::get_if<Call>(&e.node); c && c->kind == CallKind::pair) {
      if (const auto* inst = instance_of(*c)) collect_instance_reads(*inst, a);
      return;
    }
    for_each_child(e, [&](const Expr& ch) { collect_reads(ch, a); });
  }

  /// What accumulating a pair sum reads (not its `plus` term, which is evaluated at i later).
  void collect_instance_reads(const ast::PairInstance& inst, Access& a) const {
    if (out_.r_symbol >= 0) {
      a.at_i.insert(out_.r_symbol);
      a.at_j.insert(out_.r_symbol);
    }
    for (const auto& l : inst.lets)
      if (l.value) collect_reads(*l.value, a);
    if (inst.within) collect_reads(*inst.within, a);
    if (inst.sum) collect_reads(*inst.sum, a);
  }

  /// Finds the pair calls and reductions an equation needs, reporting what cannot be lowered.
  void hoist(const Expr& e, bool in_reduction, bool in_pair, Hoisted& h) {
    const auto* c = std::get_if<Call>(&e.node);
    if (c && c->kind == CallKind::pair) {
      if (in_pair) {
        diags_.error(e.range, "a pair interaction cannot be called inside a pair body");
        return;
      }
      const auto* inst = instance_of(*c);
      assert(inst && "internal compiler error: pair call without an instance");
      (in_reduction ? h.stored_sums : h.sums).push_back(c);
      hoist_instance(*inst, in_reduction, h);
      return;
    }
    if (c && c->kind == CallKind::reduction) {
      for (const auto& a : c->args)
        if (a) hoist(*a, true, in_pair, h);
      h.reductions.push_back(c);
      return;
    }
    for_each_child(e, [&](const Expr& ch) { hoist(ch, in_reduction, in_pair, h); });
  }

  void hoist_instance(const ast::PairInstance& inst, bool in_reduction, Hoisted& h) {
    for (const auto& l : inst.lets)
      if (l.value) hoist(*l.value, in_reduction, true, h);
    if (inst.within) hoist(*inst.within, in_reduction, true, h);
    if (inst.sum) hoist(*inst.sum, in_reduction, true, h);
    if (inst.plus) hoist(*inst.plus, in_reduction, false, h);
  }

  static LoopKind kind_of(const ast::PairInstance& inst) {
    return inst.within_kind == ast::WithinKind::all ? LoopKind::all_pairs : LoopKind::cells;
  }

  // ------------------------------------------------------------ rand sites and history

  void number_in(const Expr& e) {
    if (const auto* c = std::get_if<Call>(&e.node)) {
      if (c->kind == CallKind::builtin && builtin_name(*c) == "rand" && !out_.rand_sites.count(c))
        out_.rand_sites.emplace(c, static_cast<int>(out_.rand_sites.size()));
      if (c->kind == CallKind::pair)
        if (const auto* inst = instance_of(*c)) {
          for (const auto& l : inst->lets)
            if (l.value) number_in(*l.value);
          for (const auto* x : {inst->within.get(), inst->sum.get(), inst->plus.get()})
            if (x) number_in(*x);
        }
    }
    for_each_child(e, [&](const Expr& ch) { number_in(ch); });
  }

  void number_rand_sites() {
    for (const auto& s : p_.symbols)
      if (s.init) number_in(*s.init);
    if (p_.step)
      for (const auto& eq : p_.step->equations) {
        if (eq.rhs) number_in(*eq.rhs);
        if (eq.where) number_in(*eq.where);
      }
    if (p_.output && p_.output->every) number_in(*p_.output->every);
  }

  void note_history(const Expr& e) {
    const auto* c = std::get_if<Call>(&e.node);
    if (c && c->kind == CallKind::builtin) {
      const std::string b = builtin_name(*c);
      std::size_t arg = b == "corrector" ? 0 : b == "verlet_v" ? 1 : c->args.size();
      if (arg < c->args.size() && c->args[arg]) {
        int s = symbol_of(p_, *c->args[arg]);
        bool named = std::holds_alternative<ast::NameRef>(c->args[arg]->node) ||
                     is_qualified_name(p_, *c->args[arg]);
        if (!named || s < 0)
          diags_.error(c->args[arg]->range,
                       "'" + b +
                           "' needs a field or variable name here (it reads its value "
                           "before the last assignment)");
        else if (std::find(out_.history.begin(), out_.history.end(), s) == out_.history.end())
          out_.history.push_back(s);
      }
    }
    if (c && c->kind == CallKind::pair)
      if (const auto* inst = instance_of(*c)) {
        if (inst->sum) note_history(*inst->sum);
        if (inst->plus) note_history(*inst->plus);
      }
    for_each_child(e, [&](const Expr& ch) { note_history(ch); });
  }

  void find_history() {
    if (!p_.step) return;
    for (const auto& eq : p_.step->equations) {
      if (eq.rhs) note_history(*eq.rhs);
      if (eq.where) note_history(*eq.where);
    }
  }

  // ------------------------------------------------------------ equations

  Assign make_assign(const ast::Equation& eq, int index) const {
    Assign a;
    a.eq = &eq;
    a.index = index;
    a.label = equation_label(eq);
    a.symbol = p_.find(eq.lhs.name);
    assert(a.symbol >= 0 && "internal compiler error: unresolved equation target");
    const auto& sym = p_.symbols[a.symbol];
    a.type = sym.type;
    if (a.symbol == out_.r_symbol)
      a.kind = TargetKind::position;
    else if (eq.lhs.name == "dt")
      a.kind = TargetKind::dt;
    else if (sym.kind == ast::SymbolKind::field)
      a.kind = TargetKind::field;
    else
      a.kind = TargetKind::var;
    a.history = std::find(out_.history.begin(), out_.history.end(), a.symbol) != out_.history.end();
    return a;
  }

  void lower_equation(const ast::Equation& eq, int index) {
    Hoisted h;
    if (eq.rhs) hoist(*eq.rhs, false, false, h);
    if (eq.where) hoist(*eq.where, false, false, h);
    Assign a = make_assign(eq, index);
    if (a.kind == TargetKind::position) out_.writes_r = true;
    if (a.kind == TargetKind::dt) out_.writes_dt = true;
    if (!h.reductions.empty()) {
      close_loop();
      emit_stored_sums(h.stored_sums);
      for (const Call* c : h.reductions) emit_reduce(*c);
    }
    if (a.kind == TargetKind::var || a.kind == TargetKind::dt) {
      if (!h.sums.empty())
        diags_.error(eq.range,
                     "a global equation can use a pair interaction only inside a reduction");
      close_loop();
      out_.stages.emplace_back(lower::GlobalSet{a});
      return;
    }
    LoopKind kind = h.sums.empty() ? LoopKind::plain : kind_of(*instance_of(*h.sums[0]));
    std::vector<const Call*> other;  // sums over the other neighbour set: stored, computed first
    for (const Call* c : h.sums)
      if (kind_of(*instance_of(*c)) != kind) other.push_back(c);
    if (!other.empty()) {
      close_loop();
      emit_stored_sums(other);
      std::erase_if(h.sums, [&](const Call* c) { return out_.sums.count(c) > 0; });
    }
    if (!opt_.fusion && h.sums.size() > 1) {
      // No fusion: every pair sum its own pass; all but the first are stored for the equation.
      close_loop();
      emit_stored_sums({h.sums.begin() + 1, h.sums.end()});
      h.sums.resize(1);
    }
    for (const Call* c : h.sums) collect_instance_reads(*instance_of(*c), h.sum_reads);
    append(a, h, kind);
  }

  /// Can equation `a` (with its hoisted sums) join the open loop without changing results?
  bool can_fuse(const Assign& a, const Hoisted& h, LoopKind kind) const {
    if (!opt_.fusion || !open_) return false;
    if (open_->body.size() >= max_loop_equations) return false;
    if (kind != LoopKind::plain && open_->kind != LoopKind::plain && kind != open_->kind)
      return false;
    for (int w : open_writes_)
      if (h.sum_reads.reads(w)) return false;                // a sum of `a` would read a new value
    if (open_sum_reads_.at_j.count(a.symbol)) return false;  // the loop reads a's LHS at j
    return true;
  }

  void append(const Assign& a, const Hoisted& h, LoopKind kind) {
    if (!can_fuse(a, h, kind) || plain_prefix_blocks_later(a, h)) {
      close_loop();
      open_.emplace();
    }
    if (kind != LoopKind::plain) open_->kind = kind;
    for (const Call* c : h.sums) {
      PairSum s;
      s.id = next_sum_++;
      s.instance = c->instance;
      s.call = c;
      s.type = instance_of(*c)->result;
      if (a.eq->where && !contains_pair(*a.eq->where)) s.guard = a.eq->where.get();
      open_->sums.push_back(s);
      out_.sums.emplace(c, lower::SumRef{s.id, false});
    }
    open_->body.push_back(a);
    if (!h.sums.empty()) note_guard(*a.eq);
    open_writes_.insert(a.symbol);
    open_sum_reads_.merge(h.sum_reads);
    // Writing r confines the particles at once (wrap/reflect/remove): later equations must see
    // the confined positions, so the loop ends here.
    if (a.kind == TargetKind::position) close_loop();
  }

  /// True when the open loop has only per-particle equations so far, `a` brings the first pair
  /// sums, and a later equation's sums (before the loop would end anyway) read what that plain
  /// prefix writes: then the prefix runs as its own loop first, so that `a` and the later
  /// equation can share one neighbour pass (the dam break's eos before continuity, momentum
  /// and xsph). Splitting a loop never changes results: the sums of `a` read nothing the
  /// prefix writes (can_fuse), and every equation still runs after the ones before it.
  bool plain_prefix_blocks_later(const Assign& a, const Hoisted& h) const {
    if (!open_ || !open_->sums.empty() || h.sums.empty() || !p_.step) return false;
    const auto& eqs = p_.step->equations;
    for (std::size_t k = static_cast<std::size_t>(a.index) + 1; k < eqs.size(); ++k) {
      const ast::Equation& eq = eqs[k];
      const int target = p_.find(eq.lhs.name);
      if (target < 0 || !is_particle_symbol(p_, target) || eq.lhs.name == "dt") return false;
      if ((eq.rhs && contains_reduction(*eq.rhs)) || (eq.where && contains_reduction(*eq.where)))
        return false;
      Access later;
      if (eq.rhs) collect_pair_reads(*eq.rhs, later);
      if (eq.where) collect_pair_reads(*eq.where, later);
      for (int w : open_writes_)
        if (later.reads(w)) return true;
      // The loop of `a` ends at this equation anyway: it writes what a sum of `a` reads at j,
      // or it moves the particles.
      if (h.sum_reads.at_j.count(target) || target == out_.r_symbol) return false;
    }
    return false;
  }

  /// What the pair sums called in `e` read (their instances' lets, radii and summands).
  void collect_pair_reads(const Expr& e, Access& a) const {
    if (const auto* c = std::get_if<Call>(&e.node); c && c->kind == CallKind::pair) {
      if (const auto* inst = instance_of(*c)) collect_instance_reads(*inst, a);
      return;
    }
    for_each_child(e, [&](const Expr& ch) { collect_pair_reads(ch, a); });
  }

  /// The open loop's equation `eq` uses pair sums of the loop: its `where` must be the loop's
  /// guard (and must not need a pair sum itself).
  void note_guard(const ast::Equation& eq) {
    if (!eq.where || contains_pair(*eq.where))
      guard_ok_ = false;
    else if (!guard_)
      guard_ = eq.where.get();
    else if (!same_expr(p_, guard_, eq.where.get()))
      guard_ok_ = false;
  }

  /// The open loop's guard, when it has one that reads nothing the loop writes.
  const Expr* take_guard() {
    const Expr* g = guard_ok_ ? guard_ : nullptr;
    guard_ = nullptr;
    guard_ok_ = true;
    if (!g || !guard_reads_nothing_written(*g)) return nullptr;
    for (const auto& s : open_->sums)
      if (s.stored) return nullptr;
    return g;
  }

  /// A condition evaluated before the open loop's neighbour pass at i sees what its equation's
  /// `where` would see only when no equation of the loop writes what it reads.
  bool guard_reads_nothing_written(const Expr& g) const {
    Access reads;
    collect_reads(g, reads);
    for (int w : open_writes_)
      if (reads.reads(w) || reads.globals.count(w)) return false;
    return true;
  }

  /// A loop that only fills scratch arrays with pair sums (for reductions), one per kind.
  void emit_stored_sums(const std::vector<const Call*>& calls) {
    for (LoopKind kind : {LoopKind::cells, LoopKind::all_pairs}) {
      Loop loop;
      loop.kind = kind;
      Access reads;
      for (const Call* c : calls) {
        const auto* inst = instance_of(*c);
        if (!inst || kind_of(*inst) != kind || out_.sums.count(c)) continue;
        PairSum s;
        s.id = next_sum_++;
        s.instance = c->instance;
        s.call = c;
        s.type = inst->result;
        s.stored = true;
        collect_instance_reads(*inst, reads);
        loop.sums.push_back(s);
        out_.sums.emplace(c, lower::SumRef{s.id, true});
        if (!opt_.fusion) {
          finish_loop(std::move(loop), reads);
          loop = Loop{};
          loop.kind = kind;
          reads = Access{};
        }
      }
      if (!loop.sums.empty()) finish_loop(std::move(loop), reads);
    }
  }

  void emit_reduce(const Call& c) {
    lower::Reduce r;
    r.id = next_red_++;
    r.call = &c;
    r.op = builtin_name(c);
    r.type = c.args.empty() || !c.args[0] ? Type{} : c.args[0]->type;
    out_.reductions.emplace(&c, r.id);
    out_.stages.emplace_back(r);
  }

  // ------------------------------------------------------------ loops, ghosts, rebuilds

  void close_loop() {
    if (!open_) return;
    const Expr* guard = take_guard();
    Loop loop = std::move(*open_);
    loop.guard = loop.sums.empty() ? nullptr : guard;
    for (auto& s : loop.sums)
      if (s.guard && !guard_reads_nothing_written(*s.guard)) s.guard = nullptr;
    open_.reset();
    Access reads = std::move(open_sum_reads_);
    open_sum_reads_ = Access{};
    open_writes_.clear();
    finish_loop(std::move(loop), reads);
  }

  /// Places the ghost refreshes a loop needs, marks buffers, emits it (and a Rebuild after it
  /// when it writes r).
  void finish_loop(Loop loop, const Access& sum_reads) {
    if (loop.kind == LoopKind::cells) {
      out_.has_pairs = true;
      loop.reads_at_j.assign(sum_reads.at_j.begin(), sum_reads.at_j.end());
      // r, id and gid of the ghosts are set by the rebuild itself.
      for (int s : loop.reads_at_j)
        if (p_.symbols[s].kind == ast::SymbolKind::field && !fresh_.count(s))
          loop.refresh.push_back(s);
      fresh_.insert(loop.refresh.begin(), loop.refresh.end());
    } else if (loop.kind == LoopKind::all_pairs) {
      loop.reads_at_j.assign(sum_reads.at_j.begin(), sum_reads.at_j.end());
    }
    bool moved = false;
    for (auto& a : loop.body) {
      if (loop.kind != LoopKind::plain && sum_reads.at_j.count(a.symbol)) a.buffered = true;
      fresh_.erase(a.symbol);
      moved = moved || a.kind == TargetKind::position;
    }
    out_.stages.emplace_back(std::move(loop));
    if (moved) {
      out_.stages.emplace_back(lower::Rebuild{});
      fresh_.clear();  // the rebuild re-creates every ghost
    }
  }

  const Program& p_;
  Diagnostics& diags_;
  LowerOptions opt_;
  LoopProgram out_;
  std::optional<Loop> open_;
  std::set<int> open_writes_;
  Access open_sum_reads_;
  std::set<int> fresh_;          ///< fields whose ghost copies are up to date
  const Expr* guard_ = nullptr;  ///< the open loop: the `where` of its equations using sums
  bool guard_ok_ = true;         ///< the open loop: every such equation has that `where`
  int next_sum_ = 0, next_red_ = 0;
};

}  // namespace

lower::LoopProgram lower_program(const ast::Program& program, Diagnostics& diags,
                                 const LowerOptions& opts) {
  lower::LoopProgram lp = Lowerer(program, diags, opts).run();
  lp.fused = opts.fusion;
  lp.transient = lower::transient_fields(program, lp.history);
  return lp;
}

}  // namespace naut
