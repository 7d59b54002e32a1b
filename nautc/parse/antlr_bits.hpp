#pragma once
/// Internal to the parse stage: the ANTLR-facing pieces. Only nautc/parse/*.cpp include this.
#include <antlr4-runtime.h>

#include <optional>

#include "NtlParser.h"
#include "parse/state.hpp"

namespace naut::parse_detail {

using P = ntlgen::NtlParser;

/// The parser's tokens carry their index into ParseState::toks as their start index.
inline std::size_t gidx(const antlr4::Token* t) {
  return t->getStartIndex();
}

/// Reports each syntax error once, in the user's words, and recovers at the next statement
/// boundary: a failing block item (equation, pair-body line, domain entry) skips to the end of
/// its line, a failing top-level statement to the end of its chunk. Never lets ANTLR guess a
/// missing or extra token.
class ErrorStrategy : public antlr4::DefaultErrorStrategy {
 public:
  explicit ErrorStrategy(ParseState& s) : s_(s) {}
  void set_chunk(const Chunk* c) { chunk_ = c; }

  void reportError(antlr4::Parser* p, const antlr4::RecognitionException& e) override;
  void recover(antlr4::Parser* p, std::exception_ptr e) override;
  void sync(antlr4::Parser*) override {}
  antlr4::Token* recoverInline(antlr4::Parser* p) override;

 private:
  struct Site;
  Site site(antlr4::Parser* p, antlr4::Token* off);
  std::string message(antlr4::Parser* p, const antlr4::RecognitionException& e, Site& at);
  void recover_item(antlr4::Parser* p, antlr4::ParserRuleContext* ctx);

  ParseState& s_;
  const Chunk* chunk_ = nullptr;
};

/// Parse tree of one chunk → AST item. Reports what the grammar accepts but the language does
/// not (fixed words, subscripts, callees, separators, pair-body order) and drops an item with
/// such an error; never hands out a null expression.
class Builder {
 public:
  explicit Builder(ParseState& s) : s_(s) {}
  std::optional<ast::Item> item(P::StatementContext* c);

 private:
  bool item_node(P::StatementContext* c, ast::ItemNode& out);
  ast::Dimensions dimensions(P::DimensionsStmtContext* c);
  ast::GlobalDecl global(P::GlobalStmtContext* c);
  ast::FieldDecl field(P::FieldStmtContext* c);
  ast::DomainDecl domain(P::DomainStmtContext* c);
  ast::ParticlesDecl particles(P::ParticlesStmtContext* c);
  ast::FnDecl fn(P::FnStmtContext* c);
  ast::PairDecl pair(P::PairStmtContext* c);
  void pair_body(P::PairStmtContext* c, ast::PairDecl& out);
  ast::StepDecl step(P::StepStmtContext* c);
  std::optional<ast::Equation> equation(P::EquationContext* c);
  ast::RunDecl run(P::RunStmtContext* c);
  ast::OutputDecl output(P::OutputStmtContext* c);
  void check_separated(const std::vector<antlr4::tree::ParseTree*>& children);
  std::optional<Shape> shape(antlr4::Token* t);
  std::string unescape(antlr4::Token* t);

  ast::ExprPtr expr(P::ExprContext* c);
  ast::ExprPtr postfix(P::PostfixContext* c);
  ast::ExprPtr apply_op(ast::ExprPtr base, P::PostfixOpContext* op);
  ast::ExprPtr primary(P::PrimaryContext* c);
  ast::ExprPtr number(antlr4::Token* t);

  ast::Ident ident(antlr4::Token* t);
  std::vector<ast::Ident> idents(P::IdListContext* c);
  SourceRange range(antlr4::ParserRuleContext* c);
  SourceRange range(antlr4::Token* t) { return s_.range(s_.toks[gidx(t)]); }
  std::string text(antlr4::Token* t) { return std::string(s_.text_of(s_.toks[gidx(t)])); }
  std::vector<std::string> comments_before(std::size_t tok);
  void error(antlr4::Token* t, std::string message);
  void error(SourceRange r, std::size_t span_tok, std::string message);

  ParseState& s_;
  int errors_ = 0;
};

}  // namespace naut::parse_detail
