// The domain, the particle sets and the parameter space (the Importer's second half).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "import/importer.hpp"
#include "import/xml_names.hpp"

namespace naut::xml {

using ast::ExprPtr;

std::string shortest(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

namespace {

ExprPtr number(double v, const SourceRange& r) {
  ExprPtr n = make_number(std::abs(v), shortest(std::abs(v)), r);
  if (v >= 0) return n;
  return ast::make_expr(ast::Unary{ast::UnaryOp::neg, std::move(n)}, r);
}

ExprPtr times(ExprPtr a, ExprPtr b, const SourceRange& r) {
  return ast::make_expr(ast::Binary{ast::BinaryOp::mul, std::move(a), std::move(b)}, r);
}

ExprPtr vector_of(std::vector<ExprPtr> elems, const SourceRange& r) {
  return ast::make_expr(ast::VectorLit{std::move(elems)}, r);
}

std::string trimmed(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

}  // namespace

const std::optional<OExpr>& Importer::parsed(const Leaf& leaf) {
  auto it = parsed_.find(&leaf);
  if (it == parsed_.end()) it = parsed_.emplace(&leaf, parse_value(leaf.value, diags_, true)).first;
  return it->second;
}

std::optional<Tensor> Importer::number_value(const Leaf& leaf, const std::string& what) {
  const auto& e = parsed(leaf);
  if (!e) return std::nullopt;
  EvalResult v = evaluate(*e, ctx_.env);
  if (!v.value) diags_.error(v.where, what + " must be a constant number: " + v.error);
  return v.value;
}

std::optional<int> Importer::whole_number(const Leaf& leaf, const std::string& what) {
  auto v = number_value(leaf, what);
  if (!v) return std::nullopt;
  if (!v->is_scalar() || v->v[0] != std::floor(v->v[0]) || std::abs(v->v[0]) > 1e9) {
    diags_.error(leaf.value.whole(), what + " must be a whole number");
    return std::nullopt;
  }
  return static_cast<int>(v->v[0]);
}

// ------------------------------------------------------------------ domain

bool Importer::find_dimension() {
  const Leaf* lo = find_leaf(xml_.domain, "minimum");
  const Leaf* hi = find_leaf(xml_.domain, "maximum");
  auto min = number_value(*lo, "<minimum>");
  auto max = number_value(*hi, "<maximum>");
  if (!min || !max) return false;
  for (auto [t, leaf] : {std::pair{&*min, lo}, std::pair{&*max, hi}})
    if (t->cols != 1 || t->rows > 3) {
      diags_.error(leaf->value.whole(), "<" + leaf->tag +
                                            "> must be a scalar or a column vector `a|b|c` "
                                            "of at most 3 components (one per dimension)");
      return false;
    }
  if (max->rows != min->rows) {
    diags_.error(hi->value.whole(), "<maximum> has " + std::to_string(max->rows) +
                                        " components but <minimum> has " +
                                        std::to_string(min->rows));
    return false;
  }
  if (min->rows == 1) {
    diags_.error(lo->value.whole(),
                 "a 1-dimensional case: the importer translates 2- and 3-dimensional cases only "
                 "(in the original a 1-D position is a 1×1 tensor, indistinguishable from a "
                 "scalar)");
    return false;
  }
  dim_ = min->rows;
  return true;
}

ExprPtr Importer::component(const Leaf& leaf, const OExpr& e, int axis, bool broadcast) {
  if (e.kind == OExpr::Kind::tensor && e.cols == 1 && axis < e.rows) {
    auto c = convert(e.args[static_cast<std::size_t>(axis)], ctx_);
    return c ? as_value(std::move(*c), ctx_, e.range) : nullptr;
  }
  auto c = convert(e, ctx_);
  if (!c) return nullptr;
  bool scalar = c->shape == OShape::scalar;
  ExprPtr x = as_value(std::move(*c), ctx_, e.range);
  if (!x || (scalar && broadcast)) return x;
  if (scalar) {
    diags_.error(leaf.value.whole(), "<" + leaf.tag + "> needs one value per dimension");
    return nullptr;
  }
  ast::Member m{std::move(x), std::string(1, static_cast<char>('x' + axis)), e.range};
  return ast::make_expr(std::move(m), e.range);
}

ExprPtr Importer::physical_bound(const Leaf& bound, const Tensor& cells, int axis) {
  const Leaf& cell = *find_leaf(xml_.domain, "cell_size");
  const SourceRange r = bound.value.whole();
  double n = cells.v[axis];
  if (n == 0) return make_number(0, "0", r);
  ExprPtr size = component(cell, *parsed(cell), axis, true);
  if (!size) return nullptr;
  if (auto* lit = std::get_if<ast::NumberLit>(&size->node))  // a literal cell size: the product
    return number(n * lit->value, r);
  if (n == 1 || n == -1)
    return n == 1 ? std::move(size)
                  : ast::make_expr(ast::Unary{ast::UnaryOp::neg, std::move(size)}, r);
  return times(number(n, r), std::move(size), r);
}

void Importer::convert_domain() {
  set_scope(SymKind::constant, 1 << 30, "<particle_system>");
  const Leaf& lo = *find_leaf(xml_.domain, "minimum");
  const Leaf& hi = *find_leaf(xml_.domain, "maximum");
  const Leaf& cell = *find_leaf(xml_.domain, "cell_size");
  auto min = number_value(lo, "<minimum>"), max = number_value(hi, "<maximum>");
  auto cs = number_value(cell, "<cell_size>");
  if (!min || !max || !cs) return;
  if (!(cs->is_scalar() || (cs->cols == 1 && cs->rows == dim_))) {
    diags_.error(cell.value.whole(), "<cell_size> must be a scalar or one value per dimension");
    return;
  }
  for (int k = 0; k < cs->numel(); ++k)
    if (!(cs->v[k] > 0)) diags_.error(cell.value.whole(), "<cell_size> must be positive");
  bool whole = true;
  std::vector<ExprPtr> lo_v, hi_v;
  for (int k = 0; k < dim_; ++k) {
    whole = whole && min->v[k] == std::floor(min->v[k]) && max->v[k] == std::floor(max->v[k]);
    if (!(max->v[k] > min->v[k]))
      diags_.error(hi.value.whole(),
                   "<maximum> must exceed <minimum> along axis " + std::to_string(k));
    lo_v.push_back(physical_bound(lo, *min, k));
    hi_v.push_back(physical_bound(hi, *max, k));
    if (!lo_v.back() || !hi_v.back()) return;
  }
  ExprPtr cell_expr = whole_value(cell);
  ExprPtr boundary = convert_boundary(*find_leaf(xml_.domain, "boundary"));
  if (!cell_expr || !boundary) return;
  ast::DomainDecl d;
  d.entries.push_back({ast::Ident{"cell", cell.tag_range}, std::move(cell_expr)});
  d.entries.push_back({ast::Ident{"min", lo.tag_range}, vector_of(std::move(lo_v), lo.tag_range)});
  d.entries.push_back({ast::Ident{"max", hi.tag_range}, vector_of(std::move(hi_v), hi.tag_range)});
  d.entries.push_back(
      {ast::Ident{"boundary", find_leaf(xml_.domain, "boundary")->tag_range}, std::move(boundary)});
  note(lo.line, std::string("<minimum>/<maximum> count cells of <cell_size>; converted to physical "
                            "coordinates (min = minimum·cell_size, max = maximum·cell_size)") +
                    (whole ? "" : "; some are not whole numbers of cells (the original warned)"));
  std::vector<std::string> comments;
  for (const Leaf& l : xml_.domain.leaves)
    comments.insert(comments.end(), l.comments.begin(), l.comments.end());
  setup_.push_back({std::move(d), xml_.domain.range, std::move(comments)});
}

ExprPtr Importer::convert_boundary(const Leaf& bnd) {
  auto b = number_value(bnd, "<boundary>");
  if (!b) return nullptr;
  if (!(b->is_scalar() || (b->cols == 1 && b->rows == dim_))) {
    diags_.error(bnd.value.whole(), "<boundary> needs one value per dimension");
    return nullptr;
  }
  const char* names[] = {"periodic", "symmetric", "cutoff"};
  std::vector<ExprPtr> kinds;
  bool all_same = true, non_periodic = false;
  for (int k = 0; k < dim_; ++k) {
    double v = b->v[b->is_scalar() ? 0 : k];
    if (v != 0 && v != 1 && v != 2) {
      diags_.error(bnd.value.whole(),
                   "<boundary> values are periodic (0), symmetric (1) or "
                   "cutoff (2), not " +
                       shortest(v));
      return nullptr;
    }
    all_same = all_same && v == b->v[0];
    non_periodic = non_periodic || v != 0;
    symmetric_axes_ += v == 1 ? 1 : 0;
    kinds.push_back(make_name(names[static_cast<int>(v)], bnd.value.whole()));
  }
  if (non_periodic && writes_r_)
    note(bnd.line,
         "the original (X) wrapped particles leaving the box periodically through every "
         "boundary; .ntl reflects them at symmetric boundaries and removes them at "
         "cut-off ones");
  return all_same ? std::move(kinds.front()) : vector_of(std::move(kinds), bnd.tag_range);
}

// ------------------------------------------------------------------ particle sets

void Importer::convert_grids() {
  set_scope(SymKind::constant, 1 << 30, "<particle_system>");
  for (std::size_t k = 0; k < xml_.grids.size(); ++k) {
    const Section& g = xml_.grids[k];
    auto gid = whole_number(*find_leaf(g, "gid"), "<gid>");
    if (!gid) continue;
    if (*gid < 0) {
      diags_.error(find_leaf(g, "gid")->value.whole(), "<gid> must not be negative");
      continue;
    }
    if (const Leaf* f = find_leaf(g, "file"))
      convert_point_file(g, *gid, *f);
    else
      convert_lattice(g, k, *gid);
  }
}

bool Importer::check_path(const Leaf& file, const std::string& path) {
  bool control = std::any_of(path.begin(), path.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 || c == 0x7F;
  });
  if (control) diags_.error(file.value.whole(), "the file name contains a control character");
  return !control;
}

bool Importer::check_point_file(const Leaf& file, const std::string& path) {
  namespace fs = std::filesystem;
  if (!check_path(file, path)) return false;
  fs::path full = fs::path(src_.path).parent_path() / path;
  std::ifstream in(full);
  std::error_code ec;
  if (path.empty() || !in || fs::is_directory(full, ec)) {
    diags_.error(file.value.whole(),
                 "cannot read the point file `" + path + "` (looked for `" + full.string() + "`)");
    return false;
  }
  std::string line;
  int number = 0, points = 0;
  while (std::getline(in, line)) {
    ++number;
    std::string t = trimmed(line);
    if (t.empty() || t[0] == '#') continue;
    const char* c = t.c_str();
    int values = 0;
    for (char* end = nullptr;; c = end) {
      std::strtod(c, &end);
      if (end == c) break;
      ++values;
    }
    if (values < dim_) {
      diags_.error(file.value.whole(), "point file `" + path + "`, line " + std::to_string(number) +
                                           ": expected at least " + std::to_string(dim_) +
                                           " numbers, found " + std::to_string(values));
      return false;
    }
    ++points;
  }
  if (points == 0) diags_.error(file.value.whole(), "point file `" + path + "` has no points");
  return points > 0;
}

void Importer::convert_point_file(const Section& g, int gid, const Leaf& file) {
  std::string path = trimmed(file.value.text);
  if (!check_point_file(file, path)) return;
  for (const char* tag : {"gpos", "gsize", "goffset", "gip_dist"})
    if (find_leaf(g, tag)) {
      note(g.line,
           "<grid> with <file>: <gpos>/<gsize>/<goffset>/<gip_dist> ignored (as in the "
           "original)");
      break;
    }
  ast::ParticlesDecl p;
  std::string stem = std::filesystem::path(path).stem().string();
  p.name = ast::Ident{sanitize(stem.empty() ? "points" : stem, taken_).name, g.range};
  taken_.insert(p.name.name);
  p.source = ast::SetSource::file;
  p.path = path;
  p.path_range = file.value.whole();
  p.gid = make_number(gid, std::to_string(gid), find_leaf(g, "gid")->value.whole());
  std::vector<std::string> comments = g.comments;
  for (const Leaf& l : g.leaves)
    comments.insert(comments.end(), l.comments.begin(), l.comments.end());
  particles_.push_back({std::move(p), g.range, std::move(comments)});
}

void Importer::hot_start() {
  const Leaf* file = find_leaf(xml_.initial_condition, "file");
  if (!file) {
    diags_.error(xml_.initial_condition.range, "missing <file> in <initial_condition>");
    return;
  }
  std::string path = trimmed(file->value.text);
  if (!check_path(*file, path)) return;
  namespace fs = std::filesystem;
  fs::path full = fs::path(src_.path).parent_path() / path;
  if (path.empty() || !std::ifstream(full)) {
    diags_.error(file->value.whole(), "cannot read the initial condition `" + path +
                                          "` (looked for `" + full.string() + "`)");
    return;
  }
  ast::ParticlesDecl p;
  p.name = ast::Ident{sanitize("state", taken_).name, xml_.initial_condition.range};
  taken_.insert(p.name.name);
  p.source = ast::SetSource::snapshot;
  p.path = path;
  p.path_range = file->value.whole();
  note(file->line, "<initial_condition>: hot start from `" + path +
                       "`: the original rebuilt the whole case from that file and ignored "
                       "<case>; imported as `particles " +
                       p.name.name + " = snapshot(\"" + path +
                       "\")` with the declarations and equations of <case>" +
                       (xml_.grids.empty() ? "" : " (its <grid>s ignored)") +
                       "; the snapshot must be an output of a .ntl case");
  particles_.push_back({std::move(p), xml_.initial_condition.range, file->comments});
}

// ------------------------------------------------------------------ parameter space

void Importer::convert_parameters() {
  set_scope(SymKind::constant, 1 << 30, "<parameter_space>");
  const Section& ps = xml_.parameter_space;
  const Leaf& end = *find_leaf(ps, "simulated_time");
  const Leaf& every = *find_leaf(ps, "print_interval");
  std::vector<std::string> comments;
  for (const Leaf& l : ps.leaves)
    comments.insert(comments.end(), l.comments.begin(), l.comments.end());
  if (auto c = parsed(end) ? convert(*parsed(end), ctx_) : std::nullopt) {
    ast::RunDecl run{ast::RunKind::until_time, as_value(std::move(*c), ctx_, end.value.whole())};
    if (run.value) tail_.push_back({std::move(run), end.tag_range, comments});
  }
  ast::OutputDecl out;
  const Symbol* var = symbol("print_interval");
  if (var && var->kind == SymKind::variable) {
    out.every = make_name(var->name, every.value.whole());
    note(every.line, "the workspace variable `print_interval` (line " + std::to_string(var->line) +
                         ") overrides <print_interval> `" + trimmed(every.value.text) +
                         "` (as in the original): imported as `output every " + var->name + "`");
  } else if (auto c = parsed(every) ? convert(*parsed(every), ctx_) : std::nullopt) {
    out.every = as_value(std::move(*c), ctx_, every.value.whole());
  }
  std::string format = "vtk";
  if (const Leaf* f = find_leaf(ps, "output_format")) {
    auto v = whole_number(*f, "<output_format>");
    if (v && *v != 0 && *v != 1)
      diags_.error(f->value.whole(), "<output_format> must be ASCII or BINARY");
    if (v && *v == 1) format = "vtk_binary";
  } else {
    note(ps.line, "no <output_format>: writing ASCII VTK (`as vtk`)");
  }
  out.format = ast::Ident{format, every.tag_range};
  if (const Leaf* f = find_leaf(ps, "file_start")) {
    auto v = whole_number(*f, "<file_start>");
    if (v && *v != 0)
      note(f->line, "<file_start> " + std::to_string(*v) +
                        " ignored: .ntl output numbering always starts at 0");
  }
  if (const Leaf* f = find_leaf(ps, "confirm_on_exit"))
    note(f->line, "<confirm_on_exit> ignored: a .ntl executable never waits for Enter");
  if (out.every) tail_.push_back({std::move(out), every.tag_range, {}});
}

}  // namespace naut::xml
