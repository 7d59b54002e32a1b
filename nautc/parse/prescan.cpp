// The token pre-scan (state.hpp): everything the parser should never have to deal with.
#include <cstdio>

#include "NtlLexer.h"
#include "parse/state.hpp"

namespace naut::parse_detail {
namespace {

using L = ntlgen::NtlLexer;

constexpr std::uint8_t prec_neg = 8, prec_not = 4;

bool top_keyword(int t) {
  return t >= L::DIMENSIONS && t <= L::OUTPUT;
}
bool operand_end(int t) {
  return t == L::ID || t == L::NUMBER || t == L::STRING || t == L::RPAREN || t == L::RBRACK ||
         t == L::TRUE || t == L::FALSE;
}
bool skippable(int t) {
  return t == L::NL || t == L::LINE_COMMENT || t == L::BLOCK_COMMENT || t == L::ERROR_CHAR ||
         t == L::UNTERMINATED_COMMENT;
}
// Binding strength of a binary operator (higher binds tighter), 0 if `t` is none.
std::uint8_t binary_prec(int t) {
  switch (t) {
    case L::QUESTION:
      return 1;
    case L::OR:
      return 2;
    case L::AND:
      return 3;
    case L::LT:
    case L::LE:
    case L::GT:
    case L::GE:
    case L::EQ:
    case L::NE:
      return 5;
    case L::ADD:
    case L::SUB:
      return 6;
    case L::MUL:
    case L::DIV:
      return 7;
    case L::POW:
      return 9;
    default:
      return 0;
  }
}
char closer_of(int open) {
  return open == L::LPAREN ? ')' : ']';
}

// "'$'" for printable ASCII, the character for valid UTF-8, else the byte value.
std::string show_char(std::string_view text, Tok& t) {
  unsigned char c = static_cast<unsigned char>(text[t.start]);
  if (c >= 0x21 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
  int len = c >= 0xf0 && c < 0xf5 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
  if (c >= 0xf5) len = 0;
  bool ok = len > 0 && t.start + len <= text.size();
  for (int k = 1; ok && k < len; ++k)
    ok = (static_cast<unsigned char>(text[t.start + k]) & 0xc0) == 0x80;
  if (ok) {
    t.end_col = t.col + 1;  // one character wide on screen
    return quote(text.substr(t.start, len));
  }
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", c);
  return std::string("(byte ") + buf + ")";
}

std::string char_hint(char c) {
  switch (c) {
    case '!':
      return " (use 'not', or '!=' to compare)";
    case '&':
      return " (use 'and')";
    case '|':
      return " (use 'or')";
    case '%':
      return " (use mod(a, b))";
    case '#':
      return " (comments start with '//')";
    case '\'':
      return " (strings use double quotes)";
    default:
      return "";
  }
}

class Prescan {
 public:
  explicit Prescan(ParseState& s) : s_(s) { levels_.push_back({-1, {}}); }
  void run();

 private:
  struct Level {
    std::int32_t open;
    std::vector<std::uint8_t> pending;  ///< unclosed prefix / right-associative operators
  };

  bool bad_token(std::size_t k);
  void newline(std::size_t k);
  void boundary(std::size_t k);
  void bracket(std::size_t k);
  void close_bracket(std::size_t k);
  void operator_token(std::size_t k);
  void unclosed(SourceRange at);
  void push_pending(std::uint8_t prec);
  void pop_pending_above(std::uint8_t prec);
  void count_operator(std::size_t k);
  void check_depth(std::size_t k);
  void start_chunk(std::size_t k);
  void end_chunk(std::size_t term, bool forced);
  void reject(std::size_t k, std::string message);
  std::size_t next_significant(std::size_t k);

  ParseState& s_;
  std::vector<Level> levels_;  ///< [0] is outside any bracket
  std::vector<std::int32_t> braces_;
  std::size_t pending_total_ = 0;
  std::uint32_t span_ = 0;
  std::size_t span_ops_ = 0;
  int prev_ = -1;           ///< previous significant token
  bool line_start_ = true;  ///< no significant token since the last visible newline
  bool in_chunk_ = false;
  Chunk chunk_;
  std::size_t next_cache_ = 0;
};

void Prescan::run() {
  for (std::size_t k = 0; k < s_.toks.size(); ++k) {
    Tok& t = s_.toks[k];
    t.span = span_;
    t.bracket = levels_.size() > 1 ? levels_.back().open : -1;
    t.brace = braces_.empty() ? -1 : braces_.back();
    if (t.type == tok_eof) {
      if (levels_.size() > 1) unclosed(prev_ >= 0 ? s_.after(s_.toks[prev_]) : s_.range(t));
      if (in_chunk_) end_chunk(k, false);
      return;
    }
    if (t.hidden || bad_token(k)) continue;
    if (t.type == L::NL) {
      newline(k);
      continue;
    }
    if (t.type == L::SEMI || t.type == L::LBRACE || t.type == L::RBRACE) {
      if (levels_.size() > 1) unclosed(s_.after(s_.toks[prev_]));
      t.bracket = -1;
      if (!in_chunk_ && t.type != L::SEMI) start_chunk(k);  // `;;` is an empty statement
      boundary(k);
    } else {
      if (in_chunk_ && !braces_.empty() && line_start_ && top_keyword(t.type)) {
        chunk_.open_brace = braces_.back();
        braces_.clear();
        t.brace = -1;
        t.span = ++span_;
        end_chunk(k, true);
      }
      if (!in_chunk_) start_chunk(k);
      if (t.type == L::LPAREN || t.type == L::LBRACK)
        bracket(k);
      else if (t.type == L::RPAREN || t.type == L::RBRACK)
        close_bracket(k);
      else
        operator_token(k);
    }
    prev_ = static_cast<int>(k);
    line_start_ = false;
  }
}

// Reports and hides tokens the parser must not see; true if `k` was one.
bool Prescan::bad_token(std::size_t k) {
  Tok& t = s_.toks[k];
  switch (t.type) {
    case L::ERROR_CHAR: {
      std::string shown = show_char(s_.text, t);
      s_.error_at(k, "unknown character " + shown + char_hint(s_.text[t.start]));
      break;
    }
    case L::UNTERMINATED_STRING:
      s_.error_at(k, "unterminated string");
      break;
    case L::UNTERMINATED_COMMENT:
      s_.error(t.span, {s_.file, t.line, t.col, t.line, t.col + 2}, "unterminated comment");
      break;
    case L::BAD_NUMBER:
      s_.error_at(
          k, "malformed number '" + std::string(s_.text_of(t)) + "': the exponent needs digits");
      break;
    default:
      return false;
  }
  t.hidden = true;
  return true;
}

std::size_t Prescan::next_significant(std::size_t k) {
  if (next_cache_ > k) return next_cache_;
  std::size_t n = k + 1;
  while (n < s_.toks.size() && (skippable(s_.toks[n].type) || s_.toks[n].hidden)) ++n;
  next_cache_ = n;
  return n;
}

void Prescan::newline(std::size_t k) {
  Tok& t = s_.toks[k];
  if (levels_.size() == 1 && in_chunk_) {
    std::size_t n = next_significant(k);
    int nt = n < s_.toks.size() ? s_.toks[n].type : tok_eof;
    if (nt == L::LBRACE || nt == L::PLUS) {
      t.hidden = true;  // `step` / `{` on the next line, `}` / `plus E` on the next line
      return;
    }
  }
  if (levels_.size() > 1) {
    std::size_t n = next_significant(k);
    int nt = n < s_.toks.size() ? s_.toks[n].type : tok_eof;
    if (!(top_keyword(nt) || nt == L::LET || nt == L::LBRACE || nt == L::RBRACE)) {
      t.hidden = true;  // a newline inside ( ) or [ ] continues the statement
      return;
    }
    unclosed(s_.after(s_.toks[prev_]));
    t.bracket = -1;
  }
  if (in_chunk_ && braces_.empty()) {
    boundary(k);
    end_chunk(k, false);
  } else {
    boundary(k);
  }
  line_start_ = true;
}

// A statement boundary (newline, `;`, `{`, `}` outside brackets).
void Prescan::boundary(std::size_t k) {
  Tok& t = s_.toks[k];
  if (t.type == L::LBRACE) {
    braces_.push_back(static_cast<std::int32_t>(k));
    check_depth(k);
  } else if (t.type == L::RBRACE && !braces_.empty()) {
    braces_.pop_back();
  }
  ++span_;
  span_ops_ = 0;
  levels_[0].pending.clear();
  pending_total_ = 0;
  if (t.type == L::SEMI && in_chunk_ && braces_.empty()) end_chunk(k, false);
}

void Prescan::bracket(std::size_t k) {
  levels_.push_back({static_cast<std::int32_t>(k), {}});
  count_operator(k);
  check_depth(k);
}

void Prescan::close_bracket(std::size_t k) {
  const Tok& t = s_.toks[k];
  const char* open = t.type == L::RPAREN ? "(" : "[";
  if (levels_.size() == 1) {
    s_.error_at(
        k, "unexpected '" + std::string(s_.text_of(t)) + "' without a matching '" + open + "'");
    return;
  }
  int want = t.type == L::RPAREN ? L::LPAREN : L::LBRACK;
  std::size_t match = levels_.size() - 1;
  while (match > 0 && s_.toks[levels_[match].open].type != want) --match;
  if (match != levels_.size() - 1) {
    const Tok& o = s_.toks[levels_.back().open];
    s_.error_at(k, std::string("expected '") + closer_of(o.type) + "' to close '" +
                       std::string(s_.text_of(o)) + "' opened at " + std::to_string(o.line) + ":" +
                       std::to_string(o.col));
    if (match == 0) return;  // nothing to close: ignore it
  }
  while (levels_.size() > match) {
    pending_total_ -= levels_.back().pending.size();
    levels_.pop_back();
  }
}

// Reports the innermost unclosed bracket at `at` and forgets all open brackets.
void Prescan::unclosed(SourceRange at) {
  const Tok& o = s_.toks[levels_.back().open];
  s_.error(o.span, at,
           std::string("expected '") + closer_of(o.type) + "' to close '" +
               std::string(s_.text_of(o)) + "' opened at " + std::to_string(o.line) + ":" +
               std::to_string(o.col));
  // The error belongs to the statement's span (where the bracket was opened) as well.
  s_.diags.back().span = s_.toks[levels_[1].open].span;
  levels_.resize(1);
  pending_total_ = levels_[0].pending.size();
}

void Prescan::operator_token(std::size_t k) {
  int t = s_.toks[k].type;
  bool after_operand = prev_ >= 0 && operand_end(s_.toks[prev_].type);
  std::uint8_t p = binary_prec(t);
  if ((t == L::SUB && !after_operand) || t == L::NOT) {
    push_pending(t == L::NOT ? prec_not : prec_neg);
    count_operator(k);
    check_depth(k);
  } else if (t == L::POW || t == L::QUESTION) {
    pop_pending_above(p);
    push_pending(p);
    count_operator(k);
    check_depth(k);
  } else if (p > 0) {
    pop_pending_above(p);
    count_operator(k);
  } else if (t == L::COLON) {
    pop_pending_above(1);
  } else if (t == L::COMMA || t == L::ASSIGN) {
    pending_total_ -= levels_.back().pending.size();
    levels_.back().pending.clear();
  } else if (t == L::DOT) {
    count_operator(k);
  }
}

void Prescan::push_pending(std::uint8_t prec) {
  levels_.back().pending.push_back(prec);
  ++pending_total_;
}

void Prescan::pop_pending_above(std::uint8_t prec) {
  auto& pending = levels_.back().pending;
  while (!pending.empty() && pending.back() > prec) {
    pending.pop_back();
    --pending_total_;
  }
}

void Prescan::count_operator(std::size_t k) {
  if (++span_ops_ == static_cast<std::size_t>(s_.opts.max_operators) + 1)
    reject(k, "expression too long (more than " + std::to_string(s_.opts.max_operators) +
                  " operators)");
}

void Prescan::check_depth(std::size_t k) {
  std::size_t depth = braces_.size() + (levels_.size() - 1) + pending_total_;
  if (depth > static_cast<std::size_t>(s_.opts.max_depth))
    reject(k, "expression nested too deeply (more than " + std::to_string(s_.opts.max_depth) +
                  " levels)");
}

void Prescan::reject(std::size_t k, std::string message) {
  if (chunk_.rejected) return;
  chunk_.rejected = true;
  s_.error_at(k, std::move(message));
}

void Prescan::start_chunk(std::size_t k) {
  chunk_ = Chunk{};
  chunk_.first = static_cast<std::uint32_t>(k);
  in_chunk_ = true;
}

void Prescan::end_chunk(std::size_t term, bool forced) {
  chunk_.term = static_cast<std::uint32_t>(term);
  chunk_.forced = forced;
  chunk_.eof_span = forced ? span_ - 1 : s_.toks[term].span;
  if (!forced && s_.toks[term].type == tok_eof && !braces_.empty())
    chunk_.open_brace = braces_.back();
  s_.chunks.push_back(chunk_);
  in_chunk_ = false;
  braces_.clear();
}

}  // namespace

void prescan(ParseState& state) {
  Prescan(state).run();
}

}  // namespace naut::parse_detail
