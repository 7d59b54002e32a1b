// AST builder, statements (parse tree of a chunk → ast::Item).
#include <algorithm>
#include <cstdlib>

#include "parse/antlr_bits.hpp"

namespace naut::parse_detail {

using antlr4::Token;
using antlr4::tree::ParseTree;

namespace {

bool one_of(const std::string& s, std::initializer_list<const char*> words) {
  return std::any_of(words.begin(), words.end(), [&](const char* w) { return s == w; });
}

}  // namespace

std::optional<ast::Item> Builder::item(P::StatementContext* c) {
  if (!c || c->exception) return std::nullopt;
  int before = errors_;
  ast::Item out;
  if (!item_node(c, out.node) || errors_ != before) return std::nullopt;
  out.range = range(c);
  out.comments = comments_before(gidx(c->getStart()));
  return out;
}

bool Builder::item_node(P::StatementContext* c, ast::ItemNode& out) {
  if (auto* d = c->dimensionsStmt()) {
    out = dimensions(d);
  } else if (auto* u = c->useStmt()) {
    out = ast::Use{ident(u->ID()->getSymbol())};
  } else if (auto* s = c->seedStmt()) {
    ast::Seed seed{expr(s->expr())};
    if (!seed.value) return false;
    out = std::move(seed);
  } else if (auto* g = c->globalStmt()) {
    out = global(g);
  } else if (auto* f = c->fieldStmt()) {
    out = field(f);
  } else if (auto* d = c->domainStmt()) {
    out = domain(d);
  } else if (auto* p = c->particlesStmt()) {
    out = particles(p);
  } else if (auto* f = c->fnStmt()) {
    out = fn(f);
  } else if (auto* p = c->pairStmt()) {
    out = pair(p);
  } else if (auto* s = c->stepStmt()) {
    out = step(s);
  } else if (auto* r = c->runStmt()) {
    out = run(r);
  } else if (auto* o = c->outputStmt()) {
    out = output(o);
  } else {
    return false;
  }
  return true;
}

ast::Dimensions Builder::dimensions(P::DimensionsStmtContext* c) {
  Token* n = c->NUMBER()->getSymbol();
  double v = std::strtod(text(n).c_str(), nullptr);
  if (v != 1 && v != 2 && v != 3) {
    error(n, "dimensions must be 1, 2 or 3");
    return {};
  }
  return {static_cast<int>(v)};
}

ast::GlobalDecl Builder::global(P::GlobalStmtContext* c) {
  ast::GlobalDecl out;
  std::size_t kind = c->kind->getType();
  out.kind = kind == P::CONST   ? ast::GlobalKind::const_
             : kind == P::PARAM ? ast::GlobalKind::param
                                : ast::GlobalKind::var;
  for (auto* b : c->binding()) {
    ast::Binding item{ident(b->ID()->getSymbol()), expr(b->expr())};
    if (!item.value) return out;
    out.items.push_back(std::move(item));
  }
  return out;
}

ast::FieldDecl Builder::field(P::FieldStmtContext* c) {
  ast::FieldDecl out;
  out.name = ident(c->name);
  if (c->shape) out.shape = shape(c->shape);
  out.init = expr(c->expr());
  if (c->flag) {
    if (text(c->flag) == "antisymmetric")
      out.antisymmetric = true;
    else
      error(c->flag, "unexpected '" + text(c->flag) +
                         "' after the field's value (expected 'antisymmetric' or the end of the "
                         "statement)");
  }
  return out;
}

ast::DomainDecl Builder::domain(P::DomainStmtContext* c) {
  ast::DomainDecl out;
  for (ParseTree* child : c->children) {
    if (auto* e = dynamic_cast<P::DomainEntryContext*>(child)) {
      if (e->exception) continue;
      ast::DomainEntry entry{ident(e->ID()->getSymbol()), expr(e->expr())};
      if (!one_of(entry.key.name, {"cell", "min", "max", "boundary"}))
        error(e->ID()->getSymbol(), "unknown domain setting '" + entry.key.name +
                                        "' (expected cell, min, max or boundary)");
      if (entry.value) out.entries.push_back(std::move(entry));
    } else if (auto* j = dynamic_cast<P::DomainJunkContext*>(child)) {
      error(j->getStart(), "unexpected " + describe(s_, gidx(j->getStart())) +
                               " in the domain block (expected cell, min, max or boundary)");
    }
  }
  return out;
}

ast::ParticlesDecl Builder::particles(P::ParticlesStmtContext* c) {
  ast::ParticlesDecl out;
  out.name = ident(c->name);
  std::string source = text(c->source);
  auto* args = c->sourceArgs();
  if (source == "lattice") {
    out.source = ast::SetSource::lattice;
    if (!args || args->STRING()) {
      error(args ? args->getStart() : c->source,
            "lattice() takes named arguments: origin = …, size = …, spacing = …");
      return out;
    }
    for (auto* a : args->namedArg()) {
      ast::NamedArg arg{ident(a->ID()->getSymbol()), expr(a->expr())};
      if (!one_of(arg.name.name, {"origin", "size", "spacing"}))
        error(a->ID()->getSymbol(), "unknown lattice argument '" + arg.name.name +
                                        "' (expected origin, size or spacing)");
      if (arg.value) out.args.push_back(std::move(arg));
    }
  } else if (source == "file" || source == "snapshot") {
    out.source = source == "file" ? ast::SetSource::file : ast::SetSource::snapshot;
    if (!args || !args->STRING()) {
      error(args ? args->getStart() : c->source, source + "() takes a file name in double quotes");
      return out;
    }
    out.path = unescape(args->STRING()->getSymbol());
    out.path_range = range(args->STRING()->getSymbol());
  } else {
    error(c->source,
          "unknown particle source '" + source + "' (expected lattice, file or snapshot)");
    return out;
  }
  if (c->gid) {
    if (text(c->gid) != "gid")
      error(c->gid, "unexpected '" + text(c->gid) +
                        "' after the particle source (expected "
                        "'gid = N' or the end of the statement)");
    out.gid = expr(c->expr());
  }
  return out;
}

std::string Builder::unescape(Token* t) {
  std::string raw = text(t);
  std::string out;
  for (std::size_t k = 1; k + 1 < raw.size(); ++k) {
    if (raw[k] != '\\') {
      out += raw[k];
      continue;
    }
    char next = raw[++k];
    if (next != '"' && next != '\\') {
      const Tok& tok = s_.toks[gidx(t)];
      auto col = static_cast<std::uint32_t>(tok.col + k - 1);
      error({s_.file, tok.line, col, tok.line, col + 2}, gidx(t),
            std::string("unknown escape '\\") + next + "' in a string (only \\\" and \\\\)");
    }
    out += next;
  }
  return out;
}

ast::FnDecl Builder::fn(P::FnStmtContext* c) {
  ast::FnDecl out;
  out.name = ident(c->ID()->getSymbol());
  out.params = idents(c->idList());
  out.body = expr(c->expr());
  return out;
}

ast::PairDecl Builder::pair(P::PairStmtContext* c) {
  ast::PairDecl out;
  out.name = ident(c->name);
  out.params = idents(c->idList());
  if (c->shape) {  // else: the summand's shape at each call (sema)
    out.result = shape(c->shape).value_or(Shape::scalar);
    out.result_range = range(c->shape);
  } else {
    out.result = Shape::unknown;
  }
  if (c->ALL()) {
    out.within_kind = ast::WithinKind::all;
  } else {
    out.within = expr(c->within);
    auto* n = out.within ? std::get_if<ast::NameRef>(&out.within->node) : nullptr;
    if (n && n->name == "cell") {
      out.within_kind = ast::WithinKind::cell;
      out.within = nullptr;
    } else {
      out.within_kind = ast::WithinKind::expr;
    }
  }
  out.including_self = c->INCLUDING() != nullptr;
  pair_body(c, out);
  if (c->plus) out.plus = expr(c->plus);
  return out;
}

void Builder::pair_body(P::PairStmtContext* c, ast::PairDecl& out) {
  int before = errors_;
  bool failed_item = false;
  check_separated(c->children);
  for (auto* item : c->pairItem()) {
    if (item->exception) {
      failed_item = true;
    } else if (auto* let = dynamic_cast<P::PairLetContext*>(item)) {
      if (out.sum) error(let->getStart(), "'let' must come before 'sum' in a pair body");
      ast::LetStmt stmt{ident(let->ID()->getSymbol()), expr(let->expr()), range(let)};
      if (stmt.value) out.lets.push_back(std::move(stmt));
    } else if (auto* sum = dynamic_cast<P::PairSumContext*>(item)) {
      if (out.sum) error(sum->getStart(), "a pair body has only one 'sum'");
      ast::ExprPtr e = expr(sum->expr());
      if (!out.sum) out.sum = std::move(e);
    } else {
      error(item->getStart(), "unexpected " + describe(s_, gidx(item->getStart())) +
                                  " in a pair body (expected 'let' or 'sum')");
    }
  }
  if (out.sum) return;
  if (errors_ == before && !failed_item)
    error(c->RBRACE()->getSymbol(), "a pair body needs a 'sum' line before '}'");
  else
    ++errors_;  // already reported; the item is dropped
}

ast::StepDecl Builder::step(P::StepStmtContext* c) {
  ast::StepDecl out;
  check_separated(c->children);
  for (ParseTree* child : c->children) {
    if (auto* e = dynamic_cast<P::EquationContext*>(child)) {
      if (auto eq = equation(e)) out.equations.push_back(std::move(*eq));
    } else if (auto* j = dynamic_cast<P::StepJunkContext*>(child)) {
      error(j->getStart(),
            "unexpected " + describe(s_, gidx(j->getStart())) + " at the start of an equation");
    }
  }
  return out;
}

std::optional<ast::Equation> Builder::equation(P::EquationContext* c) {
  if (c->exception) return std::nullopt;
  ast::Equation out;
  if (c->second) {
    out.name = ident(c->first);
    out.lhs = ident(c->second);
  } else {
    out.lhs = ident(c->first);
  }
  out.rhs = expr(c->rhs);
  if (c->cond) out.where = expr(c->cond);
  if (!out.rhs || (c->cond && !out.where)) return std::nullopt;
  out.range = range(c);
  out.comments = comments_before(gidx(c->getStart()));
  return out;
}

// Items of a block must be separated by a newline or `;`.
void Builder::check_separated(const std::vector<ParseTree*>& children) {
  bool open = false;  // the previous child was an item not yet terminated
  for (ParseTree* child : children) {
    auto* rule = dynamic_cast<antlr4::ParserRuleContext*>(child);
    bool item = rule && !dynamic_cast<P::SepContext*>(rule) &&
                !dynamic_cast<P::ExprContext*>(rule) && !dynamic_cast<P::IdListContext*>(rule);
    if (item && open) error(rule->getStart(), "expected a newline or ';' after the statement");
    if (rule || dynamic_cast<antlr4::tree::TerminalNode*>(child)) open = item;
  }
}

ast::RunDecl Builder::run(P::RunStmtContext* c) {
  ast::RunDecl out;
  if (c->UNTIL()) {
    out.kind = ast::RunKind::until_time;
    if (text(c->ID()->getSymbol()) != "t")
      error(c->ID()->getSymbol(), "expected 't >= …' after 'until'");
  } else {
    out.kind = ast::RunKind::steps;
  }
  out.value = expr(c->expr());
  return out;
}

ast::OutputDecl Builder::output(P::OutputStmtContext* c) {
  ast::OutputDecl out;
  out.every = expr(c->expr());
  if (c->format) {
    out.format = ident(c->format);
    if (!one_of(out.format->name, {"vtk", "vtk_binary", "hdf5", "none"}))
      error(c->format, "unknown output format '" + out.format->name +
                           "' (expected vtk, vtk_binary, hdf5 or none)");
  }
  if (c->FIELDS()) out.fields = idents(c->idList());
  return out;
}

std::optional<Shape> Builder::shape(Token* t) {
  std::string s = text(t);
  if (s == "scalar") return Shape::scalar;
  if (s == "vector") return Shape::vector;
  if (s == "matrix") return Shape::matrix;
  error(t, "unknown shape '" + s + "' (expected scalar, vector or matrix)");
  return std::nullopt;
}

ast::Ident Builder::ident(Token* t) {
  return {text(t), range(t)};
}

std::vector<ast::Ident> Builder::idents(P::IdListContext* c) {
  std::vector<ast::Ident> out;
  if (c)
    for (auto* id : c->ID()) out.push_back(ident(id->getSymbol()));
  return out;
}

SourceRange Builder::range(antlr4::ParserRuleContext* c) {
  std::size_t first = gidx(c->getStart());
  antlr4::Token* stop = c->getStop();
  std::size_t last = stop && stop->getType() != Token::EOF ? gidx(stop) : first;
  if (last < first) last = first;
  return s_.range(first, last);
}

// Full-line `//` comments between the previous statement and token `tok`, oldest first.
std::vector<std::string> Builder::comments_before(std::size_t tok) {
  std::vector<std::string> out;
  for (std::size_t k = tok; k-- > 0;) {
    const Tok& t = s_.toks[k];
    if (t.type == P::NL || t.type == P::BLOCK_COMMENT) continue;
    if (t.type != P::LINE_COMMENT || (k > 0 && s_.toks[k - 1].type != P::NL)) break;
    std::string_view c = s_.text_of(t).substr(2);
    if (!c.empty() && c.front() == ' ') c.remove_prefix(1);
    while (!c.empty() && (c.back() == ' ' || c.back() == '\t' || c.back() == '\r'))
      c.remove_suffix(1);
    out.emplace_back(c);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

void Builder::error(Token* t, std::string message) {
  std::size_t k = gidx(t);
  error(s_.range(s_.toks[k]), k, std::move(message));
}

void Builder::error(SourceRange r, std::size_t span_tok, std::string message) {
  ++errors_;
  s_.error(s_.toks[span_tok].span, r, std::move(message));
}

}  // namespace naut::parse_detail
