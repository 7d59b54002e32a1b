#include "import/import.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "import/importer.hpp"
#include "import/xml_names.hpp"
#include "import/xml_table.hpp"

namespace naut {

bool import_xml(std::uint32_t xml_file, Diagnostics& diags, ast::Module& out,
                ImportReport& report) {
  xml::Importer importer(xml_file, diags, report);
  ast::Module module;
  if (!importer.run(module)) {
    report.entries.clear();  // nothing is written on error
    return false;
  }
  out = std::move(module);
  return true;
}

}  // namespace naut

namespace naut::xml {

namespace {

const char* kind_word(SymKind k) {
  return k == SymKind::constant ? "constant" : k == SymKind::variable ? "variable" : "field";
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

/// A comment line that cannot end early: control characters and Unicode line breaks (which a
/// lexer might take for the end of the `//` comment) become spaces.
std::string comment_safe(const std::string& s) {
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    auto c = static_cast<unsigned char>(s[k]);
    bool nel = c == 0xC2 && k + 1 < s.size() && static_cast<unsigned char>(s[k + 1]) == 0x85;
    bool ls = c == 0xE2 && k + 2 < s.size() && static_cast<unsigned char>(s[k + 1]) == 0x80 &&
              (static_cast<unsigned char>(s[k + 2]) == 0xA8 ||
               static_cast<unsigned char>(s[k + 2]) == 0xA9);
    if (c < 0x20 || c == 0x7F || nel || ls) {
      out += ' ';
      k += nel ? 1 : ls ? 2 : 0;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

template <class F>
void walk(const OExpr& e, F&& f) {
  f(e);
  for (const OExpr& a : e.args) walk(a, f);
}

}  // namespace

Importer::Importer(std::uint32_t file, Diagnostics& diags, ImportReport& report)
    : file_(file), diags_(diags), report_(report), src_(diags.sources().file(file)) {
  ctx_.diags = &diags_;
  ctx_.report = &report_;
  ctx_.symbols = &symbols_;
  ctx_.env.lookup = [this](const std::string& n, std::string& why) { return lookup_value(n, why); };
}

bool Importer::run(ast::Module& out) {
  const int errors = diags_.error_count();
  if (!read_xml_case(file_, diags_, xml_) || !check_required()) return false;
  declare(xml_.constants, SymKind::constant);
  declare(xml_.variables, SymKind::variable);
  declare(xml_.fields, SymKind::field);
  parse_values();
  parse_equations();
  writes_r_ = std::any_of(eqs_.begin(), eqs_.end(), [](const auto& q) { return q.lhs == "r"; });
  if (!find_dimension()) return false;
  ctx_.dim = ctx_.env.dim = dim_;
  std::vector<std::string> field_names;
  for (Decl& d : decls_) {
    if (d.symbol < 0 || !d.value) continue;
    const Symbol& s = symbols_[d.symbol];
    fix_two_argument_if(*d.value, std::string(kind_word(s.kind)) + " `" + s.xml_name + "`",
                        report_);
    if (s.kind == SymKind::field) field_names.push_back(s.xml_name);
  }
  for (EquationText& q : eqs_)
    if (q.rhs) fix_two_argument_if(*q.rhs, "equation `" + q.xml_name + "`", report_);
  fix_equation_errata(eqs_, report_, field_names);
  convert_globals();
  convert_domain();
  if (xml_.initial_condition.present)
    hot_start();
  else
    convert_grids();
  convert_fields();
  convert_equations();
  convert_parameters();
  report_equation_notes();
  report_literals();
  if (diags_.error_count() != errors) return false;
  assemble(out);
  return true;
}

bool Importer::check_required() {
  const int errors = diags_.error_count();
  auto need = [&](bool ok, const SourceRange& where, const std::string& what,
                  const std::string& in) {
    if (!ok) diags_.error(where, "missing <" + what + "> in <" + in + ">");
    return ok;
  };
  if (!need(xml_.case_.present, xml_.root_range, "case", "simulation")) return false;
  if (need(xml_.particle_system.present, xml_.case_.range, "particle_system", "workspace") &&
      need(xml_.domain.present, xml_.particle_system.range, "domain", "particle_system")) {
    for (const char* tag : {"minimum", "maximum", "cell_size", "boundary"})
      need(find_leaf(xml_.domain, tag) != nullptr, xml_.domain.range, tag, "domain");
    if (xml_.grids.empty() && !xml_.initial_condition.present)
      diags_.error(xml_.particle_system.range,
                   "no <grid> in <particle_system>: the case has no particles");
  }
  for (const Section& g : xml_.grids) {
    need(find_leaf(g, "gid") != nullptr, g.range, "gid", "grid");
    if (find_leaf(g, "file")) continue;
    for (const char* tag : {"gpos", "gsize", "gip_dist"})
      need(find_leaf(g, tag) != nullptr, g.range, tag, "grid");
  }
  if (need(xml_.parameter_space.present, xml_.root_range, "parameter_space", "simulation"))
    for (const char* tag : {"simulated_time", "print_interval"})
      need(find_leaf(xml_.parameter_space, tag) != nullptr, xml_.parameter_space.range, tag,
           "parameter_space");
  return diags_.error_count() == errors;
}

// ------------------------------------------------------------------ workspace

void Importer::declare(const Section& s, SymKind kind) {
  for (const Leaf& leaf : s.leaves) declare_one(leaf, kind);
}

void Importer::declare_one(const Leaf& leaf, SymKind kind) {
  Decl d;
  d.leaf = &leaf;
  const std::string& xml_name = leaf.tag;
  if (xml_name == "dt" && kind == SymKind::constant) {
    note(leaf.line, "constant `dt` imported as `var dt`: the time step is a var in .ntl");
    kind = SymKind::variable;
  } else if (is_original_builtin(xml_name) && !(xml_name == "dt" && kind == SymKind::variable)) {
    diags_.error(leaf.tag_range, "`" + xml_name +
                                     "` is a built-in name of the original format; "
                                     "it cannot be declared");
    return;
  }
  auto same = [&](const Symbol& s) { return s.xml_name == xml_name; };
  if (std::any_of(symbols_.begin(), symbols_.end(), same)) {
    note(leaf.line, std::string(kind_word(kind)) + " `" + xml_name +
                        "` is declared again: dropped, the first declaration stays (as in the "
                        "original)");
    decls_.push_back(std::move(d));
    return;
  }
  SanitizedName n = sanitize(xml_name, taken_);
  if (!n.reason.empty())
    note(leaf.line, std::string(kind_word(kind)) + " `" + xml_name + "` renamed `" + n.name +
                        "`: " + n.reason);
  taken_.insert(n.name);
  Symbol s;
  s.xml_name = xml_name;
  s.name = n.name;
  s.kind = kind;
  s.order = static_cast<int>(symbols_.size());
  s.line = leaf.line;
  d.symbol = static_cast<int>(symbols_.size());
  symbols_.push_back(std::move(s));
  decls_.push_back(std::move(d));
}

void Importer::parse_values() {
  for (Decl& d : decls_)
    if (d.symbol >= 0) d.value = parse_value(d.leaf->value, diags_, true);
}

void Importer::parse_equations() {
  for (const Leaf& leaf : xml_.equations.leaves) {
    const std::string& text = leaf.value.text;
    std::size_t eq = text.find('=');
    if (eq == std::string::npos || text.find('=', eq + 1) != std::string::npos) {
      std::size_t at = eq == std::string::npos ? 0 : text.find('=', eq + 1);
      diags_.error(leaf.value.range(at, eq == std::string::npos ? text.size() : at + 1),
                   "an equation needs exactly one `=` (`LHS=RHS`)");
      continue;
    }
    if (std::any_of(eqs_.begin(), eqs_.end(),
                    [&](const EquationText& q) { return q.xml_name == leaf.tag; })) {
      note(leaf.line, "equation `" + leaf.tag +
                          "` is given again: dropped, the first stays (as in the original)");
      continue;
    }
    EquationText q;
    q.xml_name = leaf.tag;
    q.line = leaf.line;
    std::size_t b = 0, e = eq;
    while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
    q.lhs = text.substr(b, e - b);
    q.lhs_range = leaf.value.range(b, e);
    q.rhs = parse_value(leaf.value.sub(eq + 1, text.size()), diags_, false);
    if (leaf.condition) q.condition = parse_value(*leaf.condition, diags_, false);
    SanitizedName n = sanitize(leaf.tag, labels_);
    if (!n.reason.empty())
      note(leaf.line, "equation name `" + leaf.tag + "` renamed `" + n.name + "`: " + n.reason);
    labels_.insert(n.name);
    q.label = n.name;
    eqs_.push_back(std::move(q));
  }
}

std::optional<Tensor> Importer::lookup_value(const std::string& xml_name, std::string& why) {
  const Symbol* s = symbol(xml_name);
  if (!s) return std::nullopt;
  if (s->kind == SymKind::field) {
    why = "the field `" + xml_name + "` has no single value";
    return std::nullopt;
  }
  int index = static_cast<int>(s - symbols_.data());
  if (auto it = values_.find(index); it != values_.end()) {
    if (!it->second) why = "`" + xml_name + "` is not a constant number";
    return it->second;
  }
  if (evaluating_.count(index)) {
    why = "`" + xml_name + "` is defined in terms of itself";
    return std::nullopt;
  }
  auto d =
      std::find_if(decls_.begin(), decls_.end(), [&](const Decl& x) { return x.symbol == index; });
  std::optional<Tensor> v;
  if (d != decls_.end() && d->value) {
    evaluating_.insert(index);
    EvalResult r = evaluate(*d->value, ctx_.env);
    evaluating_.erase(index);
    v = r.value;
    if (!v) why = "`" + xml_name + "` is not a constant number (" + r.error + ")";
  }
  values_[index] = v;
  return v;
}

void Importer::set_scope(SymKind kind, int visible, const std::string& section) {
  ctx_.visible = visible;
  ctx_.particles = kind == SymKind::field;
  ctx_.section = section;
}

void Importer::convert_globals() {
  for (Decl& d : decls_) {
    if (d.symbol < 0 || !d.value) continue;
    Symbol& s = symbols_[d.symbol];
    if (s.kind == SymKind::field) continue;
    set_scope(s.kind, s.order, s.kind == SymKind::constant ? "<constants>" : "<variables>");
    auto c = convert(*d.value, ctx_);
    if (!c) continue;
    s.shape = c->shape;
    ast::ExprPtr e = as_value(std::move(*c), ctx_, d.value->range);
    if (!e) continue;
    ast::GlobalDecl g;
    g.kind = s.kind == SymKind::constant ? ast::GlobalKind::const_ : ast::GlobalKind::var;
    g.items.push_back({ast::Ident{s.name, d.leaf->tag_range}, std::move(e)});
    globals_.push_back({std::move(g), d.leaf->tag_range, d.leaf->comments});
  }
  const Symbol* dt = symbol("dt");
  if (!dt || dt->kind != SymKind::variable)
    note(xml_.variables.present ? xml_.variables.line : xml_.root_range.line,
         "no `dt` declared: the default `var dt = 0.001` of .ntl applies (as in the original)");
}

void Importer::convert_fields() {
  for (Decl& d : decls_) {
    if (d.symbol < 0 || !d.value || symbols_[d.symbol].kind != SymKind::field) continue;
    Symbol& s = symbols_[d.symbol];
    set_scope(SymKind::field, s.order, "<fields>");
    ast::FieldDecl f;
    f.name = ast::Ident{s.name, d.leaf->tag_range};
    if (d.leaf->symmetric) {
      std::string v = trim(d.leaf->symmetric->text);
      if (v == "false" || v == "0")
        f.antisymmetric = true;
      else if (v != "true" && v != "1")
        diags_.error(d.leaf->symmetric->whole(),
                     "`symmetric` must be true or false, not `" + v + "`");
    }
    auto c = convert(*d.value, ctx_);
    if (!c) continue;
    s.shape = c->shape;
    f.shape = ntl_shape(c->shape);
    f.init = as_value(std::move(*c), ctx_, d.value->range);
    if (!f.init) continue;
    if (f.antisymmetric && symmetric_axes_ >= 2)
      ctx_.note_once("antisymmetric", d.leaf->line,
                     "field `" + s.xml_name +
                         "` (symmetric=\"false\"): in corner cells mirrored twice the original "
                         "flipped its sign once (a bug); .ntl flips it once per mirror");
    fields_.push_back({std::move(f), d.leaf->tag_range, d.leaf->comments});
  }
}

// ------------------------------------------------------------------ equations

void Importer::convert_equations() {
  step_range_ = xml_.equations.range;
  for (const EquationText& q : eqs_)
    if (auto e = convert_equation(q)) equations_.push_back(std::move(*e));
}

std::optional<ast::Equation> Importer::convert_equation(const EquationText& q) {
  const Symbol* target = symbol(q.lhs);
  std::string lhs_name = q.lhs;
  if (target && target->kind == SymKind::constant) {
    diags_.error(q.lhs_range, "cannot assign the constant `" + q.lhs + "`");
    return std::nullopt;
  }
  if (target) {
    lhs_name = target->name;
  } else if (q.lhs == "r" || q.lhs == "dt") {
    // built-ins that equations may assign
  } else if (is_original_builtin(q.lhs)) {
    diags_.error(q.lhs_range, "cannot assign the built-in `" + q.lhs + "`");
    return std::nullopt;
  } else {
    diags_.error(q.lhs_range, q.lhs.empty() ? std::string("an equation needs a left side")
                                            : "unknown symbol `" + q.lhs + "` on the left of `=`");
    return std::nullopt;
  }
  ast::ExprPtr rhs = equation_rhs(q, target);
  if (!rhs) return std::nullopt;
  ast::Equation eq;
  const Leaf* leaf = find_leaf(xml_.equations, q.xml_name);
  SourceRange tag = leaf ? leaf->tag_range : q.lhs_range;
  eq.name = ast::Ident{q.label, tag};
  eq.lhs = ast::Ident{lhs_name, q.lhs_range};
  eq.rhs = std::move(rhs);
  eq.range = tag;
  if (leaf) eq.comments = leaf->comments;
  if (q.condition) {
    auto c = convert(*q.condition, ctx_);
    if (!c) return std::nullopt;
    ast::ExprPtr w = as_condition(std::move(*c));
    auto* lit = std::get_if<ast::BoolLit>(&w->node);
    if (!lit || !lit->value) eq.where = std::move(w);
  }
  return eq;
}

ast::ExprPtr Importer::equation_rhs(const EquationText& q, const Symbol* target) {
  if (!q.rhs) return nullptr;
  set_scope(SymKind::field, static_cast<int>(symbols_.size()), "<equations>");
  auto c = convert(*q.rhs, ctx_);
  if (!c) return nullptr;
  OShape lhs = target ? target->shape : q.lhs == "r" ? OShape::vector : OShape::scalar;
  OShape rhs = c->shape;
  if (lhs != OShape::unknown && rhs != OShape::unknown && rhs != OShape::row && lhs != rhs) {
    const char* words[] = {"a value", "a scalar", "a vector", "a matrix", "a row"};
    diags_.error(q.rhs->range, std::string("cannot assign ") + words[static_cast<int>(rhs)] +
                                   " to `" + q.lhs + "`, which is " + words[static_cast<int>(lhs)]);
    return nullptr;
  }
  const OExpr& r = *q.rhs;
  auto is = [&](const OExpr& x, const std::string& n) {
    return x.kind == OExpr::Kind::name && x.text == n;
  };
  if (target && target->kind == SymKind::variable && r.kind == OExpr::Kind::binary && r.op == '+' &&
      ((is(r.args[0], q.lhs) && is(r.args[1], "dt")) ||
       (is(r.args[0], "dt") && is(r.args[1], q.lhs))))
    note(q.line, "variable `" + q.lhs + "` counts time (`" + q.lhs + "=" + r.source +
                     "`): kept as an ordinary var; .ntl has the built-in time `t`");
  return as_value(std::move(*c), ctx_, q.rhs->range);
}

void Importer::report_equation_notes() {
  for (const EquationText& q : eqs_) {
    if (!q.rhs) continue;
    int reductions = 0;
    bool in_place = false;
    walk(*q.rhs, [&](const OExpr& e) {
      if (e.kind != OExpr::Kind::call) return;
      const FnInfo* f = find_function(function_key(e.text));
      if (!f) return;
      if (f->kind == FnKind::reduction) ++reductions;
      if (f->kind == FnKind::interaction)
        for (const OExpr& a : e.args)
          in_place = in_place || (a.kind == OExpr::Kind::name && a.text == q.lhs);
    });
    if (reductions > 1)
      note(q.line, "equation `" + q.xml_name +
                       "`: the original (X) shared one value among all reductions (fsum, fmean, "
                       "fmax, fmin) of an expression (a bug); .ntl computes each");
    if (in_place)
      note(q.line, "equation `" + q.xml_name + "`: the original wrote `" + q.lhs +
                       "` in place while its interaction still read it (order-dependent); .ntl "
                       "reads the state before the equation");
  }
}

void Importer::report_literals() {
  std::uint32_t first = 0;
  auto check = [&](const OExpr& root) {
    walk(root, [&](const OExpr& e) {
      if (e.kind != OExpr::Kind::number) return;
      double v = e.number;
      if (static_cast<double>(static_cast<float>(v)) != v && (first == 0 || e.range.line < first))
        first = e.range.line;
    });
  };
  for (const Decl& d : decls_)
    if (d.value) check(*d.value);
  for (const EquationText& q : eqs_) {
    if (q.rhs) check(*q.rhs);
    if (q.condition) check(*q.condition);
  }
  for (auto& [leaf, e] : parsed_)
    if (e) check(*e);
  if (first)
    note(first,
         "numbers are read in double precision; the original parsed literals in single "
         "precision (stof)");
}

// ------------------------------------------------------------------ the module

void Importer::assemble(ast::Module& out) {
  std::filesystem::path p(src_.path);
  out.name = sanitize(p.stem().string(), {}).name;
  out.file = file_;
  SourceRange top = xml_.root_range;
  out.items.push_back({ast::Dimensions{dim_}, top, {}});
  for (const std::string& m : ctx_.modules)
    out.items.push_back({ast::Use{ast::Ident{m, top}}, top, {}});
  for (auto* part : {&globals_, &setup_, &particles_, &fields_})
    for (ast::Item& item : *part) out.items.push_back(std::move(item));
  ast::StepDecl step;
  step.equations = std::move(equations_);
  out.items.push_back({std::move(step), step_range_.valid() ? step_range_ : top, {}});
  for (ast::Item& item : tail_) out.items.push_back(std::move(item));

  std::stable_sort(report_.entries.begin(), report_.entries.end(),
                   [](const auto& a, const auto& b) { return a.line < b.line; });
  for (auto& e : report_.entries) e.text = comment_safe(e.text);
  for (ast::Item& item : out.items) {
    for (std::string& c : item.comments) c = comment_safe(c);
    if (auto* step = std::get_if<ast::StepDecl>(&item.node))
      for (ast::Equation& eq : step->equations)
        for (std::string& c : eq.comments) c = comment_safe(c);
  }
  std::vector<std::string> block;
  block.push_back("Imported from " + p.filename().string() +
                  " (Nauticle XML, 2017 form) by nautc import.");
  if (!report_.entries.empty()) block.push_back("Import report:");
  for (const auto& e : report_.entries)
    block.push_back("  line " + std::to_string(e.line) + ": " + e.text);
  auto& first = out.items.front().comments;
  first.insert(first.begin(), block.begin(), block.end());
}

}  // namespace naut::xml
