// <grid> boxes → `lattice(origin, size, spacing)` with exactly the original's nodes.
#include <algorithm>
#include <cmath>

#include "import/importer.hpp"
#include "import/xml_names.hpp"

namespace naut::xml {

using ast::ExprPtr;

std::optional<GridAxis> original_grid_axis(double size, double dist, double offset) {
  if (!(dist > 0) || !(size > 0)) return std::nullopt;
  GridAxis a;
  a.offset = std::abs(offset) > dist * 1e-6;
  const long extra = a.offset ? 1 : 0;
  const double span = a.offset ? size - 2 * offset : size;
  const double cells = span / dist;
  if (!(cells >= 1) || cells > 1e9) return std::nullopt;
  a.nodes = static_cast<long>(cells) + extra;  // (size_t)(s/d) + num
  a.step = span / static_cast<double>(a.nodes - extra);
  return a;
}

namespace {

ExprPtr vector_of(std::vector<ExprPtr> elems, const SourceRange& r) {
  return ast::make_expr(ast::VectorLit{std::move(elems)}, r);
}

std::string plain(const std::string& s) {
  std::string out;
  for (char c : s)
    if (c != ' ') out += c;
  return out;
}

bool same_step(double a, double b) {
  return std::abs(a - b) <= 1e-12 * std::abs(b);
}

}  // namespace

ExprPtr Importer::whole_value(const Leaf& leaf) {
  auto c = parsed(leaf) ? convert(*parsed(leaf), ctx_) : std::nullopt;
  return c ? as_value(std::move(*c), ctx_, leaf.value.whole()) : nullptr;
}

bool Importer::lattice_inputs(const Section& g, LatticeInputs& in) {
  in.pos = find_leaf(g, "gpos");
  in.size = find_leaf(g, "gsize");
  in.dist = find_leaf(g, "gip_dist");
  in.off = find_leaf(g, "goffset");
  auto p = number_value(*in.pos, "<gpos>"), s = number_value(*in.size, "<gsize>");
  auto d = number_value(*in.dist, "<gip_dist>");
  std::optional<Tensor> o = in.off ? number_value(*in.off, "<goffset>") : Tensor::scalar(0);
  if (!p || !s || !d || !o) return false;
  auto fits = [&](const Tensor& t, const Leaf* l, bool broadcast) {
    if (!l || (t.cols == 1 && t.rows == dim_) || (broadcast && t.is_scalar())) return true;
    diags_.error(l->value.whole(),
                 "<" + l->tag + "> needs one value per dimension (" + std::to_string(dim_) + ")");
    return false;
  };
  // Every input is checked (and reported) even when an earlier one failed.
  const bool fit_p = fits(*p, in.pos, false), fit_s = fits(*s, in.size, false);
  const bool fit_d = fits(*d, in.dist, true), fit_o = fits(*o, in.off, true);
  const bool ok = fit_p && fit_s && fit_d && fit_o;
  in.p = *p;
  in.s = *s;
  in.d = *d;
  in.o = *o;
  return ok;
}

bool Importer::lattice_axes(const LatticeInputs& in, LatticeAxes& out) {
  auto at = [](const Tensor& t, int k) { return t.v[t.is_scalar() ? 0 : k]; };
  const SourceRange r = in.size->value.whole();
  for (int k = 0; k < dim_; ++k) {
    auto a = original_grid_axis(at(in.s, k), at(in.d, k), at(in.o, k));
    if (!a) {
      diags_.error(r, "the grid has no nodes along axis " + std::to_string(k) +
                          " (<gsize> must be positive and at least <gip_dist>" +
                          (in.off ? std::string(" plus twice <goffset>)") : std::string(")")));
      return false;
    }
    out.axes.push_back(*a);
    const bool kd = same_step(a->step, at(in.d, k));
    const double step = kd ? at(in.d, k) : a->step;
    auto spacing_expr = [&]() -> ExprPtr {
      return kd ? component(*in.dist, *parsed(*in.dist), k, true)
                : make_number(step, shortest(step), in.dist->value.whole());
    };
    out.keep_dist = out.keep_dist && kd;
    // Our lattice has floor(size/spacing) nodes: keep <gsize> when that count matches.
    const auto n = static_cast<double>(a->nodes);
    ExprPtr ext;
    if (std::floor(at(in.s, k) / step) == n) {
      ext = component(*in.size, *parsed(*in.size), k, false);
    } else {
      out.keep_size = false;
      double f = std::floor(n * step / step) == n ? n : n + 0.5;
      ext = ast::make_expr(
          ast::Binary{ast::BinaryOp::mul, make_number(f, shortest(f), r), spacing_expr()}, r);
    }
    out.origin.push_back(component(*in.pos, *parsed(*in.pos), k, false));
    out.spacing.push_back(spacing_expr());
    out.extent.push_back(std::move(ext));
    if (!out.origin.back() || !out.spacing.back() || !out.extent.back()) return false;
  }
  return true;
}

void Importer::convert_lattice(const Section& g, std::size_t index, int gid) {
  LatticeInputs in;
  LatticeAxes ax;
  if (!lattice_inputs(g, in) || !lattice_axes(in, ax)) return;
  const SourceRange r = g.range;
  const OExpr& pe = *parsed(*in.pos);
  const OExpr& se = *parsed(*in.size);
  const OExpr& de = *parsed(*in.dist);
  auto same_text = [&](const OExpr& x) { return plain(x.source) == plain(de.args[0].source); };
  bool one_spacing =
      ax.keep_dist && (in.d.is_scalar() || std::all_of(de.args.begin(), de.args.end(), same_text));
  ast::ParticlesDecl p;
  p.name = ast::Ident{sanitize("grid" + std::to_string(index + 1), taken_).name, r};
  taken_.insert(p.name.name);
  p.source = ast::SetSource::lattice;
  ExprPtr o =
      pe.kind == OExpr::Kind::tensor ? vector_of(std::move(ax.origin), r) : whole_value(*in.pos);
  ExprPtr sz = se.kind != OExpr::Kind::tensor && ax.keep_size ? whole_value(*in.size)
                                                              : vector_of(std::move(ax.extent), r);
  ExprPtr sp = one_spacing ? std::move(ax.spacing.front()) : vector_of(std::move(ax.spacing), r);
  if (!o || !sz || !sp) return;
  p.args.push_back({ast::Ident{"origin", in.pos->tag_range}, std::move(o)});
  p.args.push_back({ast::Ident{"size", in.size->tag_range}, std::move(sz)});
  p.args.push_back({ast::Ident{"spacing", in.dist->tag_range}, std::move(sp)});
  p.gid = make_number(gid, std::to_string(gid), find_leaf(g, "gid")->value.whole());
  report_lattice(in, ax.axes, index, gid);
  std::vector<std::string> comments = g.comments;
  for (const Leaf& l : g.leaves)
    comments.insert(comments.end(), l.comments.begin(), l.comments.end());
  particles_.push_back({std::move(p), r, std::move(comments)});
}

void Importer::report_lattice(const LatticeInputs& in, const std::vector<GridAxis>& axes,
                              std::size_t index, int gid) {
  std::string nodes;
  bool offset = false, adjusted = false;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    nodes += (nodes.empty() ? "" : " × ") + std::to_string(axes[k].nodes);
    offset = offset || axes[k].offset;
    adjusted = adjusted || !same_step(axes[k].step, in.d.v[in.d.is_scalar() ? 0 : k]);
  }
  std::string grid = "grid " + std::to_string(index + 1) + " (gid " + std::to_string(gid) + ")";
  if (offset)
    note(in.off->line, grid + ": <goffset> `" + plain(in.off->value.text) +
                           "`: the original shrinks each span by 2·offset and places n+1 nodes "
                           "from gpos + d/2 (the offset does not shift them): " +
                           nodes + " nodes; imported as the lattice with exactly these nodes");
  else if (adjusted)
    note(in.dist->line, grid +
                            ": <gip_dist> adjusted so that whole cells fill <gsize> (as the "
                            "original does): " +
                            nodes + " nodes");
}

}  // namespace naut::xml
