// Syntax errors: messages in the user's words and recovery at statement boundaries.
#include "parse/antlr_bits.hpp"

namespace naut::parse_detail {

using antlr4::Token;
using L = P;

namespace {

bool has(const antlr4::misc::IntervalSet& e, std::size_t t) {
  return e.contains(t);
}

bool expects_expression(const antlr4::misc::IntervalSet& e) {
  return has(e, L::NUMBER) && has(e, L::SUB) && has(e, L::LPAREN);
}

bool only_terminators(const antlr4::misc::IntervalSet& e) {
  if (e.isEmpty()) return false;
  for (auto v : e.toList())
    if (auto t = static_cast<std::size_t>(v);
        !(t == Token::EOF || t == L::END || t == L::NL || t == L::SEMI || t == L::RBRACE))
      return false;
  return true;
}

bool infix(std::size_t t) {
  switch (t) {
    case L::ADD:
    case L::SUB:
    case L::MUL:
    case L::DIV:
    case L::POW:
    case L::LT:
    case L::LE:
    case L::GT:
    case L::GE:
    case L::EQ:
    case L::NE:
    case L::AND:
    case L::OR:
    case L::QUESTION:
    case L::COLON:
    case L::DOT:
      return true;
    default:
      return false;
  }
}

bool starts_expression(std::size_t t) {
  switch (t) {
    case L::ID:
    case L::NUMBER:
    case L::TRUE:
    case L::FALSE:
    case L::SUM:
    case L::LPAREN:
    case L::LBRACK:
    case L::SUB:
    case L::NOT:
      return true;
    default:
      return false;
  }
}

std::string expected_name(antlr4::Parser* p, std::size_t t) {
  if (t == Token::EOF || t == L::END) return "the end of the statement";
  switch (t) {
    case L::ID:
      return "a name";
    case L::NUMBER:
      return "a number";
    case L::STRING:
      return "a file name in double quotes";
    case L::NL:
      return "a newline";
    default:
      return p->getVocabulary().getLiteralName(t);
  }
}

// "'a'", "'a' or 'b'", "'a', 'b' or 'c'"; empty if the set is too large to be helpful.
std::string expected_list(antlr4::Parser* p, const antlr4::misc::IntervalSet& e) {
  std::vector<std::string> names;
  for (auto v : e.toList()) {
    auto t = static_cast<std::size_t>(v);
    if (t == Token::EPSILON) continue;
    std::string n = expected_name(p, t);
    if (n.empty()) return {};
    names.push_back(n);
  }
  if (names.empty() || names.size() > 4) return {};
  std::string out = names[0];
  for (std::size_t k = 1; k < names.size(); ++k)
    out += (k + 1 == names.size() ? " or " : ", ") + names[k];
  return out;
}

std::string position(const Tok& t) {
  return std::to_string(t.line) + ":" + std::to_string(t.col);
}

}  // namespace

bool starts_statement(int type) {
  return (type >= L::DIMENSIONS && type <= L::OUTPUT) || type == L::LET || type == L::SUM;
}

std::string describe(const ParseState& s, std::size_t k) {
  const Tok& t = s.toks[k];
  switch (t.type) {
    case tok_eof:
      return "end of file";
    case L::NL:
      return "end of line";
    default:
      break;
  }
  std::string text(s.text_of(t));
  if (text.size() > 24) text = text.substr(0, 21) + "...";
  return quote(text);
}

/// Where an error is reported: the offending token, or the chunk's end.
struct ErrorStrategy::Site {
  std::size_t tok = 0;       ///< index into ParseState::toks (the terminator for the chunk's end)
  bool at_end = false;       ///< the chunk's EOF
  bool end_of_line = false;  ///< at or just before the end of a line
  const Tok* prev = nullptr;
  SourceRange range;  ///< of the offending token
  SourceRange after;  ///< just after the previous token
  std::uint32_t span = 0;
  bool same_line() const { return prev && !at_end && range.line == prev->end_line; }
};

ErrorStrategy::Site ErrorStrategy::site(antlr4::Parser* p, Token* off) {
  Site at;
  auto* stream = p->getTokenStream();
  std::size_t index = off->getTokenIndex();
  while (index > 0 && index != INVALID_INDEX) {  // the previous token that is not a newline
    Token* before = stream->get(--index);
    if (before->getType() == L::END) break;  // the end of the previous statement
    at.prev = &s_.toks[gidx(before)];
    if (at.prev->type != L::NL) break;
  }
  if (at.prev && at.prev->type == L::NL) at.prev = nullptr;
  at.at_end = off->getType() == Token::EOF || off->getType() == L::END;
  at.tok = at.at_end ? chunk_->term : gidx(off);
  const Tok& t = s_.toks[at.tok];
  at.range = s_.range(t);
  at.after = at.prev ? s_.after(*at.prev) : at.range;
  at.span = at.at_end ? chunk_->eof_span : t.span;
  if (at.at_end && !chunk_->forced) at.range = at.after;
  if (!at.at_end && t.type == L::NL) at.range = at.after;
  std::size_t next = stream->get(off->getTokenIndex() + 1)->getType();
  at.end_of_line = at.at_end || t.type == L::NL || next == L::NL || next == L::END;
  return at;
}

void ErrorStrategy::reportError(antlr4::Parser* p, const antlr4::RecognitionException& e) {
  if (inErrorRecoveryMode(p)) return;
  beginErrorCondition(p);
  Token* off = e.getOffendingToken() ? e.getOffendingToken() : p->getCurrentToken();
  Site at = site(p, off);
  std::string msg = message(p, e, at);
  DiagKind kind = DiagKind::plain;
  if (msg.rfind("expected an expression after", 0) == 0 && at.end_of_line)
    kind = DiagKind::dangling;
  s_.error(at.span, at.range, std::move(msg), kind);
}

std::string ErrorStrategy::message(antlr4::Parser* p, const antlr4::RecognitionException& e,
                                   Site& at) {
  antlr4::misc::IntervalSet expected = e.getExpectedTokens();
  const Tok& t = s_.toks[at.tok];
  std::string prev = at.prev ? quote(s_.text_of(*at.prev)) : "the start";
  std::string shown = at.at_end ? describe(s_, chunk_->term) : describe(s_, at.tok);
  if (at.at_end && chunk_->open_brace >= 0 && has(expected, L::RBRACE)) {
    const Tok& o = s_.toks[static_cast<std::size_t>(chunk_->open_brace)];
    return "expected '}' to close '{' opened at " + position(o);
  }
  if (expects_expression(expected)) {
    if (!at.same_line()) at.range = at.after;
    return "expected an expression after " + prev;
  }
  if (!at.at_end && t.bracket >= 0) {
    const Tok& o = s_.toks[static_cast<std::size_t>(t.bracket)];
    std::size_t closer = o.type == L::LPAREN ? L::RPAREN : L::RBRACK;
    if (has(expected, closer))
      return std::string("expected '") + (closer == L::RPAREN ? ")" : "]") + "' to close '" +
             std::string(s_.text_of(o)) + "' opened at " + position(o);
  }
  // SLL prediction ends an expression before an operator with nothing after it: the error
  // then shows at the operator.
  auto* stream = p->getTokenStream();
  if (!at.at_end && infix(static_cast<std::size_t>(t.type)) &&
      !starts_expression(stream->get(e.getOffendingToken()->getTokenIndex() + 1)->getType())) {
    at.range = s_.after(t);
    return std::string(t.type == L::DOT ? "expected a name after "
                                        : "expected an expression after ") +
           shown;
  }
  if (only_terminators(expected)) return "expected a newline or ';' after the statement";
  auto* ctx = dynamic_cast<antlr4::ParserRuleContext*>(e.getCtx());
  if (ctx && ctx->getRuleIndex() == P::RuleStatement && ctx->getStart() == e.getOffendingToken())
    return "unexpected " + shown + " at the start of a statement";
  std::string list = expected_list(p, expected);
  if (!list.empty()) {
    if (!at.same_line()) at.range = at.after;
    return "expected " + list + " after " + prev;
  }
  return "unexpected " + shown + (at.prev ? " after " + prev : "");
}

void ErrorStrategy::recover(antlr4::Parser* p, std::exception_ptr e) {
  auto* ctx = p->getContext();
  std::size_t rule = ctx ? ctx->getRuleIndex() : std::size_t{P::RuleChunk};
  if (rule == P::RuleChunk || rule == P::RuleStatement) {
    std::size_t type;
    while ((type = p->getCurrentToken()->getType()) != Token::EOF && type != L::END) p->consume();
    if (rule == P::RuleChunk && type == L::END) p->consume();
    return;
  }
  if (rule == P::RuleEquation || rule == P::RulePairItem || rule == P::RuleDomainEntry) {
    recover_item(p, ctx);
    return;
  }
  std::rethrow_exception(e);
}

// Skips to the end of the failing block item: its line's end, `;`, or the block's `}`.
void ErrorStrategy::recover_item(antlr4::Parser* p, antlr4::ParserRuleContext* ctx) {
  auto* stream = p->getTokenStream();
  int depth = 0;
  std::size_t start = ctx->getStart()->getTokenIndex();
  std::size_t here = p->getCurrentToken()->getTokenIndex();
  for (std::size_t k = start; k < here; ++k) {
    std::size_t type = stream->get(k)->getType();
    if (type == L::LBRACE) ++depth;
    if (type == L::RBRACE) --depth;
  }
  std::size_t now = p->getCurrentToken()->getType();
  if (here == start && now != Token::EOF && now != L::END) {
    if (p->getCurrentToken()->getType() == L::LBRACE) ++depth;
    p->consume();
  }
  for (;;) {
    std::size_t type = p->getCurrentToken()->getType();
    if (type == Token::EOF || type == L::END) return;
    if (depth <= 0 && (type == L::NL || type == L::SEMI || type == L::RBRACE)) return;
    if (type == L::LBRACE) ++depth;
    if (type == L::RBRACE) --depth;
    p->consume();
  }
}

Token* ErrorStrategy::recoverInline(antlr4::Parser* p) {
  throw antlr4::InputMismatchException(p);
}

}  // namespace naut::parse_detail
