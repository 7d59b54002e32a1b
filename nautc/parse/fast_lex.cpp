// The lexer: a hand-written equivalent of Ntl.g4's lexer rules (NtlLexer is too slow for very
// large files). tests/unit/parse/lexer_test.cpp checks that both agree token for token.
#include <string_view>
#include <unordered_map>

#include "NtlLexer.h"
#include "parse/state.hpp"

namespace naut::parse_detail {
namespace {

using L = ntlgen::NtlLexer;

int keyword_or_id(std::string_view word) {
  static const std::unordered_map<std::string_view, int> keywords = {{"dimensions", L::DIMENSIONS},
                                                                     {"use", L::USE},
                                                                     {"seed", L::SEED},
                                                                     {"const", L::CONST},
                                                                     {"param", L::PARAM},
                                                                     {"var", L::VAR},
                                                                     {"field", L::FIELD},
                                                                     {"domain", L::DOMAIN},
                                                                     {"particles", L::PARTICLES},
                                                                     {"fn", L::FN},
                                                                     {"pair", L::PAIR},
                                                                     {"step", L::STEP},
                                                                     {"run", L::RUN},
                                                                     {"output", L::OUTPUT},
                                                                     {"let", L::LET},
                                                                     {"sum", L::SUM},
                                                                     {"within", L::WITHIN},
                                                                     {"including", L::INCLUDING},
                                                                     {"self", L::SELF},
                                                                     {"plus", L::PLUS},
                                                                     {"where", L::WHERE},
                                                                     {"until", L::UNTIL},
                                                                     {"every", L::EVERY},
                                                                     {"as", L::AS},
                                                                     {"fields", L::FIELDS},
                                                                     {"and", L::AND},
                                                                     {"or", L::OR},
                                                                     {"not", L::NOT},
                                                                     {"true", L::TRUE},
                                                                     {"false", L::FALSE},
                                                                     {"for", L::FOR},
                                                                     {"steps", L::STEPS},
                                                                     {"all", L::ALL}};
  auto it = keywords.find(word);
  return it == keywords.end() ? static_cast<int>(L::ID) : it->second;
}

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_id_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_id_char(char c) {
  return is_id_start(c) || is_digit(c);
}

class Lexer {
 public:
  explicit Lexer(std::string_view text) : s_(text) {}

  /// The next token's type and end offset, from offset `p` (which is not at the end).
  int next(std::size_t p, std::size_t& end) const {
    char c = s_[p];
    if (is_id_start(c)) {
      end = p + 1;
      while (end < s_.size() && is_id_char(s_[end])) ++end;
      return keyword_or_id(s_.substr(p, end - p));
    }
    if (is_digit(c) || (c == '.' && at(p + 1) && is_digit(s_[p + 1]))) return number(p, end);
    if (c == '"') return string(p, end);
    if (c == '\n' || (c == '\r' && at(p + 1) && s_[p + 1] == '\n')) {
      end = p + (c == '\r' ? 2 : 1);
      return L::NL;
    }
    if (c == ' ' || c == '\t' || c == '\f' || c == '\r') {
      end = p + 1;
      while (end < s_.size() &&
             (s_[end] == ' ' || s_[end] == '\t' || s_[end] == '\f' || s_[end] == '\r'))
        ++end;
      return L::WS;
    }
    if (c == '/' && at(p + 1) && (s_[p + 1] == '/' || s_[p + 1] == '*')) return comment(p, end);
    return punctuation(p, end);
  }

 private:
  bool at(std::size_t p) const { return p < s_.size(); }

  int number(std::size_t p, std::size_t& end) const {
    std::size_t q = p;
    while (at(q) && is_digit(s_[q])) ++q;
    if (at(q) && s_[q] == '.') {
      ++q;
      while (at(q) && is_digit(s_[q])) ++q;
    }
    end = q;
    if (!at(q) || (s_[q] != 'e' && s_[q] != 'E')) return L::NUMBER;
    std::size_t e = q + 1;
    if (at(e) && (s_[e] == '+' || s_[e] == '-')) ++e;
    if (at(e) && is_digit(s_[e])) {
      while (at(e) && is_digit(s_[e])) ++e;
      end = e;
      return L::NUMBER;
    }
    end = e;
    return L::BAD_NUMBER;
  }

  int string(std::size_t p, std::size_t& end) const {
    std::size_t q = p + 1;
    while (at(q)) {
      char c = s_[q];
      if (c == '"') {
        end = q + 1;
        return L::STRING;
      }
      if (c == '\r' || c == '\n') break;
      if (c == '\\') {
        if (!at(q + 1) || s_[q + 1] == '\r' || s_[q + 1] == '\n') {
          ++q;  // a trailing backslash belongs to the unterminated string
          break;
        }
        q += 2;
        continue;
      }
      ++q;
    }
    end = q;
    return L::UNTERMINATED_STRING;
  }

  int comment(std::size_t p, std::size_t& end) const {
    if (s_[p + 1] == '/') {
      end = p + 2;
      while (at(end) && s_[end] != '\n' && s_[end] != '\r') ++end;
      return L::LINE_COMMENT;
    }
    std::size_t close = s_.find("*/", p + 2);
    if (close == std::string_view::npos) {
      end = s_.size();
      return L::UNTERMINATED_COMMENT;
    }
    end = close + 2;
    return L::BLOCK_COMMENT;
  }

  int punctuation(std::size_t p, std::size_t& end) const {
    char c = s_[p];
    end = p + 1;
    if (at(p + 1) && s_[p + 1] == '=') {
      end = p + 2;
      switch (c) {
        case '<':
          return L::LE;
        case '>':
          return L::GE;
        case '=':
          return L::EQ;
        case '!':
          return L::NE;
        default:
          end = p + 1;
      }
    }
    switch (c) {
      case '<':
        return L::LT;
      case '>':
        return L::GT;
      case '+':
        return L::ADD;
      case '-':
        return L::SUB;
      case '*':
        return L::MUL;
      case '/':
        return L::DIV;
      case '^':
        return L::POW;
      case '?':
        return L::QUESTION;
      case ':':
        return L::COLON;
      case '=':
        return L::ASSIGN;
      case ',':
        return L::COMMA;
      case '.':
        return L::DOT;
      case ';':
        return L::SEMI;
      case '(':
        return L::LPAREN;
      case ')':
        return L::RPAREN;
      case '[':
        return L::LBRACK;
      case ']':
        return L::RBRACK;
      case '{':
        return L::LBRACE;
      case '}':
        return L::RBRACE;
      default:
        return L::ERROR_CHAR;
    }
  }

  std::string_view s_;
};

}  // namespace

void lex(ParseState& state) {
  std::string_view s = state.text;
  Lexer lexer(s);
  state.toks.clear();
  state.toks.reserve(s.size() / 4 + 16);
  std::uint32_t line = 1, col = 1;
  std::size_t p = 0;
  while (p < s.size()) {
    std::size_t end = p;
    int type = lexer.next(p, end);
    if (type != L::WS) {
      Tok t;
      t.type = type;
      t.start = static_cast<std::uint32_t>(p);
      t.stop = static_cast<std::uint32_t>(end);
      t.line = line;
      t.col = col;
      t.hidden = type == L::LINE_COMMENT || type == L::BLOCK_COMMENT;
      state.toks.push_back(t);
    }
    for (; p < end; ++p) {  // advance the position; a token's end is where it leaves off
      if (s[p] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    if (type != L::WS) end_position(s, state.toks.back(), L::NL);
  }
  Tok eof;
  eof.type = tok_eof;
  eof.start = eof.stop = static_cast<std::uint32_t>(s.size());
  eof.line = eof.end_line = line;
  eof.col = col;
  eof.end_col = col + 1;
  state.toks.push_back(eof);
}

}  // namespace naut::parse_detail
