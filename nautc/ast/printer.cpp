// AST printer (printer.hpp): conventional `.ntl`, minimal parentheses, stable under re-parsing.
#include "ast/printer.hpp"

#include <charconv>
#include <cmath>

namespace naut::ast {
namespace {

// Binding strength, as in the grammar (higher binds tighter).
constexpr int prec_cond = 1, prec_not = 4, prec_neg = 8, prec_pow = 9, prec_atom = 10;

int binary_prec(BinaryOp op) {
  switch (op) {
    case BinaryOp::or_:
      return 2;
    case BinaryOp::and_:
      return 3;
    case BinaryOp::lt:
    case BinaryOp::le:
    case BinaryOp::gt:
    case BinaryOp::ge:
    case BinaryOp::eq:
    case BinaryOp::ne:
      return 5;
    case BinaryOp::add:
    case BinaryOp::sub:
      return 6;
    case BinaryOp::mul:
    case BinaryOp::div:
      return 7;
    case BinaryOp::pow:
      return prec_pow;
  }
  return 0;
}

const char* binary_text(BinaryOp op) {
  switch (op) {
    case BinaryOp::add:
      return " + ";
    case BinaryOp::sub:
      return " - ";
    case BinaryOp::mul:
      return " * ";
    case BinaryOp::div:
      return " / ";
    case BinaryOp::pow:
      return " ^ ";
    case BinaryOp::lt:
      return " < ";
    case BinaryOp::le:
      return " <= ";
    case BinaryOp::gt:
      return " > ";
    case BinaryOp::ge:
      return " >= ";
    case BinaryOp::eq:
      return " == ";
    case BinaryOp::ne:
      return " != ";
    case BinaryOp::and_:
      return " and ";
    case BinaryOp::or_:
      return " or ";
  }
  return " ? ";
}

// The shortest text that reads back as exactly `v` (std::to_chars), always a valid `.ntl`
// expression; infinities and NaN (which no literal denotes) print as divisions.
std::string number_text(double v) {
  if (std::isnan(v)) return "(0 / 0)";
  if (std::isinf(v)) return v > 0 ? "(1 / 0)" : "(-1 / 0)";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

bool negative_number(const NumberLit& n) {
  return n.spelling.empty() ? std::signbit(n.value) && !std::isnan(n.value)
                            : n.spelling.front() == '-';
}

// A prefix expression (`-x`, `not x`, a negative literal) is open to its right only.
bool is_prefix(const Expr& e) {
  if (std::holds_alternative<Unary>(e.node)) return true;
  auto* n = std::get_if<NumberLit>(&e.node);
  return n && negative_number(*n);
}

int prec_of(const Expr& e) {
  if (auto* b = std::get_if<Binary>(&e.node)) return binary_prec(b->op);
  if (auto* u = std::get_if<Unary>(&e.node)) return u->op == UnaryOp::neg ? prec_neg : prec_not;
  if (std::holds_alternative<Conditional>(e.node)) return prec_cond;
  return is_prefix(e) ? prec_neg : prec_atom;
}

class Printer {
 public:
  std::string out;

  /// `min`: the weakest operator allowed unparenthesized here; `next`: the strength of the
  /// operator printed right after this expression (0 if none).
  void expr(const Expr& e, int min = 0, int next = 0) {
    int p = prec_of(e);
    bool parens = is_prefix(e) ? next > p : p < min;
    if (parens) out += '(';
    node(e, parens ? 0 : next);
    if (parens) out += ')';
  }

  void list(const std::vector<ExprPtr>& items) {
    for (std::size_t k = 0; k < items.size(); ++k) {
      if (k) out += ", ";
      expr(*items[k]);
    }
  }

 private:
  void node(const Expr& e, int next) {
    std::visit([&](const auto& n) { print(n, next); }, e.node);
  }
  void print(const NumberLit& n, int) {
    out += n.spelling.empty() ? number_text(n.value) : n.spelling;
  }
  void print(const BoolLit& b, int) { out += b.value ? "true" : "false"; }
  void print(const NameRef& n, int) { out += n.name; }
  void print(const PairRef& r, int) {
    out += r.name;
    out += r.side == Side::i ? "[i]" : "[j]";
  }
  void print(const Member& m, int) {
    if (std::holds_alternative<NumberLit>(m.base->node)) {  // `1.x` would read as `1.` `x`
      out += '(';
      expr(*m.base);
      out += ')';
    } else {
      expr(*m.base, prec_atom, prec_atom);
    }
    out += '.';
    out += m.member;
  }
  void print(const Unary& u, int next) {
    int p = u.op == UnaryOp::neg ? prec_neg : prec_not;
    Printer operand;
    operand.expr(*u.operand, p, next);
    out += u.op == UnaryOp::neg ? "-" : "not ";
    if (u.op == UnaryOp::neg && !operand.out.empty() && operand.out[0] == '-') out += ' ';
    out += operand.out;
  }
  void print(const Binary& b, int next) {
    int p = binary_prec(b.op);
    bool right = b.op == BinaryOp::pow;
    expr(*b.lhs, right ? p + 1 : p, p);
    out += binary_text(b.op);
    expr(*b.rhs, right ? p : p + 1, next);
  }
  void print(const Conditional& c, int next) {
    expr(*c.cond, prec_cond + 1, prec_cond);
    out += " ? ";
    expr(*c.then_expr);
    out += " : ";
    expr(*c.else_expr, prec_cond, next);
  }
  void print(const Call& c, int) {
    out += c.callee;
    out += '(';
    list(c.args);
    out += ')';
  }
  void print(const VectorLit& v, int) {
    out += '[';
    list(v.elems);
    out += ']';
  }
};

}  // namespace

std::string print_expr(const Expr& expr) {
  Printer p;
  p.expr(expr);
  return p.out;
}

namespace {

const char* shape_word(Shape s) {
  switch (s) {
    case Shape::vector:
      return "vector";
    case Shape::matrix:
      return "matrix";
    default:
      return "scalar";
  }
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

class ModulePrinter {
 public:
  std::string out;

  void module(const Module& m) {
    for (std::size_t k = 0; k < m.items.size(); ++k) {
      if (k > 0 && blank_between(m.items[k - 1], m.items[k])) out += '\n';
      comments(m.items[k].comments, "");
      std::visit([&](const auto& n) { item(n); }, m.items[k].node);
    }
  }

 private:
  static bool is_block(const Item& i) {
    return std::holds_alternative<DomainDecl>(i.node) || std::holds_alternative<PairDecl>(i.node) ||
           std::holds_alternative<StepDecl>(i.node);
  }
  static int group(const Item& i) {
    if (auto* g = std::get_if<GlobalDecl>(&i.node)) return 100 + static_cast<int>(g->kind);
    return static_cast<int>(i.node.index());
  }
  static bool blank_between(const Item& a, const Item& b) {
    return group(a) != group(b) || is_block(a) || is_block(b) || !b.comments.empty();
  }

  void comments(const std::vector<std::string>& lines, const char* indent) {
    for (const std::string& c : lines) {
      std::size_t begin = 0;
      do {  // a comment with line breaks (from the importer) becomes several lines
        std::size_t end = c.find('\n', begin);
        std::string line = c.substr(begin, end == std::string::npos ? end : end - begin);
        out += indent;
        out += line.empty() ? "//" : "// " + line;
        out += '\n';
        begin = end == std::string::npos ? end : end + 1;
      } while (begin != std::string::npos);
    }
  }
  void expr(const ExprPtr& e) { out += e ? print_expr(*e) : std::string("0"); }
  void idents(const std::vector<Ident>& ids) {
    for (std::size_t k = 0; k < ids.size(); ++k) out += (k ? ", " : "") + ids[k].name;
  }

  void item(const Dimensions& d) { out += "dimensions " + std::to_string(d.value) + "\n"; }
  void item(const Use& u) { out += "use " + u.module.name + "\n"; }
  void item(const Seed& s) {
    out += "seed ";
    expr(s.value);
    out += '\n';
  }
  void item(const GlobalDecl& g) {
    out += g.kind == GlobalKind::const_  ? "const "
           : g.kind == GlobalKind::param ? "param "
                                         : "var ";
    for (std::size_t k = 0; k < g.items.size(); ++k) {
      out += (k ? ", " : "") + g.items[k].name.name + " = ";
      expr(g.items[k].value);
    }
    out += '\n';
  }
  void item(const FieldDecl& f) {
    out += "field " + f.name.name;
    if (f.shape) out += std::string(" : ") + shape_word(*f.shape);
    out += " = ";
    expr(f.init);
    if (f.antisymmetric) out += " antisymmetric";
    out += '\n';
  }
  void item(const DomainDecl& d) {
    out += "domain {\n";
    for (const DomainEntry& e : d.entries) {
      out += "  " + e.key.name + " = ";
      expr(e.value);
      out += '\n';
    }
    out += "}\n";
  }
  void item(const ParticlesDecl& p) {
    out += "particles " + p.name.name + " = ";
    if (p.source == SetSource::lattice) {
      out += "lattice(";
      for (std::size_t k = 0; k < p.args.size(); ++k) {
        out += (k ? ", " : "") + p.args[k].name.name + " = ";
        expr(p.args[k].value);
      }
      out += ')';
    } else {
      out += p.source == SetSource::file ? "file(\"" : "snapshot(\"";
      out += escape(p.path) + "\")";
    }
    if (p.gid) {
      out += " gid = ";
      expr(p.gid);
    }
    out += '\n';
  }
  void item(const FnDecl& f) {
    out += "fn " + f.name.name + "(";
    idents(f.params);
    out += ") = ";
    expr(f.body);
    out += '\n';
  }
  void item(const PairDecl& p) {
    out += "pair " + p.name.name + "(";
    idents(p.params);
    out += std::string(") : ") + shape_word(p.result) + " within ";
    if (p.within_kind == WithinKind::cell) out += "cell";
    if (p.within_kind == WithinKind::all) out += "all";
    if (p.within_kind == WithinKind::expr) expr(p.within);
    if (p.including_self) out += " including self";
    out += " {\n";
    for (const LetStmt& l : p.lets) {
      out += "  let " + l.name.name + " = ";
      expr(l.value);
      out += '\n';
    }
    out += "  sum ";
    expr(p.sum);
    out += "\n}";
    if (p.plus) {
      out += " plus ";
      expr(p.plus);
    }
    out += '\n';
  }
  void item(const StepDecl& s) {
    out += "step {\n";
    for (std::size_t k = 0; k < s.equations.size(); ++k) {
      const Equation& e = s.equations[k];
      if (k > 0 && !e.comments.empty()) out += '\n';
      comments(e.comments, "  ");
      out += "  ";
      if (e.name) out += e.name->name + ": ";
      out += e.lhs.name + " = ";
      expr(e.rhs);
      if (e.where) {
        out += " where ";
        expr(e.where);
      }
      out += '\n';
    }
    out += "}\n";
  }
  void item(const RunDecl& r) {
    out += r.kind == RunKind::until_time ? "run until t >= " : "run for ";
    expr(r.value);
    if (r.kind == RunKind::steps) out += " steps";
    out += '\n';
  }
  void item(const OutputDecl& o) {
    out += "output every ";
    expr(o.every);
    if (o.format) out += " as " + o.format->name;
    if (!o.fields.empty()) {
      out += " fields ";
      idents(o.fields);
    }
    out += '\n';
  }
};

}  // namespace

std::string print_module(const Module& module) {
  ModulePrinter p;
  p.module(module);
  return p.out;
}

}  // namespace naut::ast
