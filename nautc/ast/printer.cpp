// AST printer (printer.hpp): conventional `.ntl`, minimal parentheses, stable under re-parsing.
#include "ast/printer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <compare>
#include <iterator>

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

/// A position in the source, ordered by line then column.
struct Pos {
  std::uint32_t line = 0, col = 0;
  friend auto operator<=>(const Pos&, const Pos&) = default;
};
Pos start_of(const SourceRange& r) {
  return {r.line, r.col};
}
Pos end_of(const SourceRange& r) {
  return {r.end_line, r.end_col};
}

/// One printed line and the source it comes from, with the comments placed on it.
struct Anchor {
  Pos start, end;
  std::vector<const Comment*> leading;   ///< printed on their own lines before it
  std::vector<const Comment*> trailing;  ///< printed after it, on the same line
};

/// Places every comment of `comments` on an anchor (or at the end of the file): a trailing
/// comment after the last line that starts before it; any other comment before the line it
/// lies in, else before the next line.
void place_comments(const std::vector<Comment>& comments, std::vector<Anchor>& anchors,
                    std::vector<const Comment*>& at_end) {
  for (const Comment& c : comments) {
    const Pos p = start_of(c.range);
    auto next =
        std::find_if(anchors.begin(), anchors.end(), [&](const Anchor& a) { return a.start > p; });
    if (c.trailing && next != anchors.begin()) {
      std::prev(next)->trailing.push_back(&c);
    } else if (next != anchors.begin() && std::prev(next)->end > p) {
      std::prev(next)->leading.push_back(&c);
    } else if (next != anchors.end()) {
      next->leading.push_back(&c);
    } else {
      at_end.push_back(&c);
    }
  }
}

std::string comment_text(const Comment& c) {
  std::string t = c.text;
  if (t.rfind("//", 0) == 0)
    while (!t.empty() && (t.back() == ' ' || t.back() == '\t' || t.back() == '\r')) t.pop_back();
  return t;
}

class ModulePrinter {
 public:
  std::string out;

  void module(const Module& m) {
    positional_ = !m.comments.empty();
    if (positional_) {  // a dry run finds the printed lines, then the comments are placed
      collecting_ = true;
      items(m);
      collecting_ = false;
      out.clear();
      place_comments(m.comments, anchors_, at_end_);
    }
    items(m);
    if (at_end_.empty()) return;
    if (!m.items.empty()) out += '\n';
    for (const Comment* c : at_end_) out += comment_text(*c) + "\n";
  }

 private:
  void items(const Module& m) {
    cur_ = 0;
    for (std::size_t k = 0; k < m.items.size(); ++k) {
      const Item& it = m.items[k];
      if (k > 0 && blank_between(m.items[k - 1], it, has_leading(it.comments))) out += '\n';
      if (!positional_) comments(it.comments, "");
      item_ = &it;
      std::visit([&](const auto& n) { item(n); }, it.node);
    }
  }
  static bool is_block(const Item& i) {
    return std::holds_alternative<DomainDecl>(i.node) || std::holds_alternative<PairDecl>(i.node) ||
           std::holds_alternative<StepDecl>(i.node);
  }
  static int group(const Item& i) {
    if (auto* g = std::get_if<GlobalDecl>(&i.node)) return 100 + static_cast<int>(g->kind);
    return static_cast<int>(i.node.index());
  }
  static bool blank_between(const Item& a, const Item& b, bool commented) {
    return group(a) != group(b) || is_block(a) || is_block(b) || commented;
  }
  /// Whether the next line printed has comments before it.
  bool has_leading(const std::vector<std::string>& attached) const {
    if (!positional_) return !attached.empty();
    return !collecting_ && cur_ < anchors_.size() && !anchors_[cur_].leading.empty();
  }

  /// Starts a printed line that comes from source [start, end): its leading comments first.
  /// `comments_indent`: of the leading comments, when not `indent`.
  void begin(Pos start, Pos end, const char* indent, const char* comments_indent = nullptr) {
    if (collecting_) anchors_.push_back({start, end, {}, {}});
    if (positional_ && !collecting_)
      for (const Comment* c : anchors_[cur_].leading)
        out += (comments_indent ? comments_indent : indent) + comment_text(*c) + "\n";
    out += indent;
  }
  void begin(const SourceRange& r, const char* indent) { begin(start_of(r), end_of(r), indent); }
  /// Ends the line begun last: its trailing comments (block comments before line comments).
  void end() {
    if (positional_ && !collecting_) {
      const auto& t = anchors_[cur_].trailing;
      for (int pass = 0; pass < 2; ++pass)
        for (const Comment* c : t)
          if ((c->text.rfind("//", 0) == 0) == (pass == 1)) out += "  " + comment_text(*c);
    }
    if (positional_) ++cur_;
    out += '\n';
  }
  /// A one-line item.
  void begin_item() { begin(item_->range, ""); }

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

  void item(const Dimensions& d) {
    begin_item();
    out += "dimensions " + std::to_string(d.value);
    end();
  }
  void item(const Use& u) {
    begin_item();
    out += "use " + u.module.name;
    end();
  }
  void item(const Seed& s) {
    begin_item();
    out += "seed ";
    expr(s.value);
    end();
  }
  void item(const GlobalDecl& g) {
    begin_item();
    out += g.kind == GlobalKind::const_  ? "const "
           : g.kind == GlobalKind::param ? "param "
                                         : "var ";
    for (std::size_t k = 0; k < g.items.size(); ++k) {
      out += (k ? ", " : "") + g.items[k].name.name + " = ";
      expr(g.items[k].value);
    }
    end();
  }
  void item(const FieldDecl& f) {
    begin_item();
    out += "field " + f.name.name;
    if (f.shape) out += std::string(" : ") + shape_word(*f.shape);
    out += " = ";
    expr(f.init);
    if (f.antisymmetric) out += " antisymmetric";
    end();
  }
  /// The `}` line closing a block item whose `}` ends at `close`; `from`: where its source
  /// line starts.
  void close_block(Pos from, Pos close) {
    begin(from, close, "", "  ");
    out += "}";
  }
  void item(const DomainDecl& d) {
    const Pos head = start_of(item_->range);
    begin(head, head, "");
    out += "domain {";
    end();
    for (const DomainEntry& e : d.entries) {
      begin(start_of(e.key.range), e.value ? end_of(e.value->range) : end_of(e.key.range), "  ");
      out += e.key.name + " = ";
      expr(e.value);
      end();
    }
    const Pos close = end_of(item_->range);
    close_block({close.line, close.col > 1 ? close.col - 1 : 0}, close);
    end();
  }
  void item(const ParticlesDecl& p) {
    begin_item();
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
    end();
  }
  void item(const FnDecl& f) {
    begin_item();
    out += "fn " + f.name.name + "(";
    idents(f.params);
    out += ") = ";
    expr(f.body);
    end();
  }
  void item(const PairDecl& p) {
    const Pos head = start_of(item_->range);
    begin(head, head, "");
    out += "pair " + p.name.name + "(";
    idents(p.params);
    out += ")";
    if (p.result != Shape::unknown) out += std::string(" : ") + shape_word(p.result);
    out += " within ";
    if (p.within_kind == WithinKind::cell) out += "cell";
    if (p.within_kind == WithinKind::all) out += "all";
    if (p.within_kind == WithinKind::expr) expr(p.within);
    if (p.including_self) out += " including self";
    out += " {";
    end();
    for (const LetStmt& l : p.lets) {
      begin(l.range, "  ");
      out += "let " + l.name.name + " = ";
      expr(l.value);
      end();
    }
    const SourceRange sum = p.sum ? p.sum->range : item_->range;
    begin(sum, "  ");
    out += "sum ";
    expr(p.sum);
    end();
    close_block({sum.end_line + 1, 0}, end_of(item_->range));
    if (p.plus) {
      out += " plus ";
      expr(p.plus);
    }
    end();
  }
  void item(const StepDecl& s) {
    const Pos head = start_of(item_->range);
    begin(head, head, "");
    out += "step {";
    end();
    for (std::size_t k = 0; k < s.equations.size(); ++k) {
      const Equation& e = s.equations[k];
      if (k > 0 && has_leading(e.comments)) out += '\n';
      if (!positional_) comments(e.comments, "  ");
      begin(e.range, "  ");
      if (e.name) out += e.name->name + ": ";
      out += e.lhs.name + " = ";
      expr(e.rhs);
      if (e.where) {
        out += " where ";
        expr(e.where);
      }
      end();
    }
    const Pos close = end_of(item_->range);
    close_block({close.line, close.col > 1 ? close.col - 1 : 0}, close);
    end();
  }
  void item(const RunDecl& r) {
    begin_item();
    out += r.kind == RunKind::until_time ? "run until t >= " : "run for ";
    expr(r.value);
    if (r.kind == RunKind::steps) out += " steps";
    end();
  }
  void item(const OutputDecl& o) {
    begin_item();
    out += "output every ";
    expr(o.every);
    if (o.format) out += " as " + o.format->name;
    if (!o.fields.empty()) {
      out += " fields ";
      idents(o.fields);
    }
    end();
  }

  bool positional_ = false, collecting_ = false;
  std::vector<Anchor> anchors_;
  std::vector<const Comment*> at_end_;
  std::size_t cur_ = 0;
  const Item* item_ = nullptr;
};

}  // namespace

std::string print_module(const Module& module) {
  ModulePrinter p;
  p.module(module);
  return p.out;
}

}  // namespace naut::ast
