#include "import/xml_expr.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace naut::xml {

SourceRange offset_range(const SourceFile& source, std::uint32_t file, std::size_t begin,
                         std::size_t end) {
  auto locate = [&](std::size_t off, std::uint32_t& line, std::uint32_t& col) {
    const auto& starts = source.line_starts;
    auto it = std::upper_bound(starts.begin(), starts.end(), off);
    std::size_t index = static_cast<std::size_t>(it - starts.begin()) - 1;
    line = static_cast<std::uint32_t>(index + 1);
    col = static_cast<std::uint32_t>(off - starts[index] + 1);
  };
  SourceRange r;
  r.file = file;
  locate(begin, r.line, r.col);
  locate(std::max(begin, end), r.end_line, r.end_col);
  if (r.end_line == r.line && r.end_col <= r.col) r.end_col = r.col + 1;
  return r;
}

SourceRange ValueText::range(std::size_t begin, std::size_t end) const {
  if (source == nullptr || offsets.empty()) return {};
  begin = std::min(begin, offsets.size() - 1);
  end = std::min(std::max(begin, end), offsets.size() - 1);
  return offset_range(*source, file, offsets[begin], offsets[end]);
}

ValueText ValueText::sub(std::size_t begin, std::size_t end) const {
  ValueText out;
  out.file = file;
  out.source = source;
  end = std::min(end, text.size());
  begin = std::min(begin, end);
  out.text = text.substr(begin, end - begin);
  out.offsets.assign(offsets.begin() + static_cast<std::ptrdiff_t>(begin),
                     offsets.begin() + static_cast<std::ptrdiff_t>(end) + 1);
  return out;
}

std::string function_key(const std::string& name) {
  std::string key;
  for (char c : name) key += c == '.' ? '_' : static_cast<char>(std::tolower(c));
  return key;
}

namespace {

bool is_ident_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

struct Token {
  enum class Kind : std::uint8_t { number, ident, op, end };
  Kind kind = Kind::end;
  std::size_t begin = 0, end = 0;
  char op = 0;
};

constexpr int max_depth = 200;

class Parser {
 public:
  Parser(const ValueText& v, Diagnostics& d) : v_(v), diags_(d) {}

  std::optional<OExpr> run(bool allow_tensor) {
    if (!lex()) return std::nullopt;
    if (tokens_.front().kind == Token::Kind::end) {
      error(0, v_.text.size(), "empty value: expected an expression");
      return std::nullopt;
    }
    std::optional<OExpr> e = allow_tensor ? tensor() : expr();
    if (!e || failed_) return std::nullopt;
    const Token& t = peek();
    if (t.kind != Token::Kind::end) {
      if (t.kind == Token::Kind::op && (t.op == '|' || t.op == ';'))
        error(t.begin, t.end,
              std::string("`") + t.op +
                  "` builds a tensor only at the top level of a value, not in an equation or a "
                  "condition (use e_i, e_j, e_k or a constant)");
      else if (t.kind == Token::Kind::op && t.op == ')')
        error(t.begin, t.end, "unbalanced `)`");
      else
        error(t.begin, t.end, "unexpected `" + text(t) + "`: expected an operator");
      return std::nullopt;
    }
    return e;
  }

 private:
  // ------------------------------------------------------------------ lexer
  bool lex() {
    const std::string& s = v_.text;
    std::size_t k = 0;
    while (k < s.size()) {
      char c = s[k];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++k;
      } else if (is_digit(c) || (c == '.' && k + 1 < s.size() && is_digit(s[k + 1]))) {
        if (!lex_number(k)) return false;
      } else if (is_ident_start(c)) {
        std::size_t b = k;
        while (k < s.size() && (is_ident_char(s[k]) ||
                                (s[k] == '.' && k + 1 < s.size() && is_ident_start(s[k + 1]))))
          ++k;
        tokens_.push_back({Token::Kind::ident, b, k, 0});
      } else if (std::string_view("+-*/:%^(),|;").find(c) != std::string_view::npos) {
        tokens_.push_back({Token::Kind::op, k, k + 1, c});
        ++k;
      } else {
        std::string shown = static_cast<unsigned char>(c) < 0x20 || c == 0x7f
                                ? "a control character"
                                : std::string("`").append(1, c).append("`");
        if (static_cast<unsigned char>(c) >= 0x80) shown = "a non-ASCII character";
        error(k, k + 1, "unexpected character " + shown + " in an expression");
        return false;
      }
    }
    tokens_.push_back({Token::Kind::end, s.size(), s.size(), 0});
    return true;
  }

  bool lex_number(std::size_t& k) {
    const std::string& s = v_.text;
    std::size_t b = k;
    while (k < s.size() && is_digit(s[k])) ++k;
    if (k < s.size() && s[k] == '.') {
      ++k;
      while (k < s.size() && is_digit(s[k])) ++k;
    }
    if (k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
      std::size_t e = k + 1;
      if (e < s.size() && (s[e] == '+' || s[e] == '-')) ++e;
      if (e >= s.size() || !is_digit(s[e])) {
        error(b, e, "malformed number `" + s.substr(b, e - b) + "`: expected exponent digits");
        return false;
      }
      k = e;
      while (k < s.size() && is_digit(s[k])) ++k;
    }
    if (k < s.size() && is_ident_start(s[k])) {
      error(b, k + 1, "malformed number `" + s.substr(b, k + 1 - b) + "`");
      return false;
    }
    tokens_.push_back({Token::Kind::number, b, k, 0});
    return true;
  }

  // ------------------------------------------------------------------ parser
  const Token& peek() const { return tokens_[pos_]; }
  bool at_op(char op) const { return peek().kind == Token::Kind::op && peek().op == op; }
  std::string text(const Token& t) const { return v_.text.substr(t.begin, t.end - t.begin); }

  void error(std::size_t b, std::size_t e, std::string msg) {
    if (failed_) return;
    failed_ = true;
    diags_.error(v_.range(b, e), std::move(msg));
  }

  void finish(OExpr& e, std::size_t b, std::size_t end) {
    e.range = v_.range(b, end);
    e.source = v_.text.substr(b, end - b);
    for (const OExpr& a : e.args) e.depth = std::max(e.depth, a.depth + 1);
    if (e.depth > max_depth) error(b, end, "expression nested too deeply");
  }

  std::optional<OExpr> tensor() {
    std::size_t b = peek().begin;
    std::vector<OExpr> elems;
    int rows = 1, cols = 0, row_cols = 0;
    while (!failed_) {
      auto e = expr();
      if (!e) return std::nullopt;
      elems.push_back(std::move(*e));
      ++row_cols;
      if (at_op(';')) {
        ++pos_;
        continue;
      }
      if (rows == 1) cols = row_cols;
      if (row_cols != cols) {
        error(b, tokens_[pos_].begin,
              "tensor row " + std::to_string(rows) + " has " + std::to_string(row_cols) +
                  " columns, but row 1 has " + std::to_string(cols));
        return std::nullopt;
      }
      if (!at_op('|')) break;
      ++pos_;
      ++rows;
      row_cols = 0;
    }
    if (elems.size() == 1) return std::move(elems.front());
    OExpr t;
    t.kind = OExpr::Kind::tensor;
    t.rows = rows;
    t.cols = cols;
    t.args = std::move(elems);
    finish(t, b, tokens_[pos_ - 1].end);
    return t;
  }

  std::optional<OExpr> expr() {
    if (++depth_ > max_depth) {
      error(peek().begin, peek().end, "expression nested too deeply");
      return std::nullopt;
    }
    std::size_t b = peek().begin;
    auto lhs = term();
    while (lhs && !failed_ && (at_op('+') || at_op('-'))) {
      char op = peek().op;
      ++pos_;
      auto rhs = term();
      if (!rhs) return std::nullopt;
      lhs = binary(op, std::move(*lhs), std::move(*rhs), b);
    }
    --depth_;
    return lhs;
  }

  std::optional<OExpr> term() {
    std::size_t b = peek().begin;
    auto lhs = unary();
    while (lhs && !failed_ && (at_op('*') || at_op('/') || at_op(':') || at_op('%'))) {
      char op = peek().op;
      ++pos_;
      auto rhs = unary();
      if (!rhs) return std::nullopt;
      lhs = binary(op, std::move(*lhs), std::move(*rhs), b);
    }
    return lhs;
  }

  std::optional<OExpr> unary() {
    if (++depth_ > max_depth) {
      error(peek().begin, peek().end, "expression nested too deeply");
      return std::nullopt;
    }
    std::size_t b = peek().begin;
    std::optional<OExpr> out;
    if (at_op('-') || at_op('+')) {
      bool neg = peek().op == '-';
      ++pos_;
      auto operand = unary();
      if (!operand) return std::nullopt;
      if (!neg) return operand;
      OExpr n;
      n.kind = OExpr::Kind::negate;
      n.args.push_back(std::move(*operand));
      finish(n, b, tokens_[pos_ - 1].end);
      out = std::move(n);
    } else {
      out = power();
    }
    --depth_;
    return out;
  }

  std::optional<OExpr> power() {
    std::size_t b = peek().begin;
    auto base = primary();
    if (!base || !at_op('^')) return base;
    ++pos_;
    auto exponent = unary();  // right-associative: a^b^c = a^(b^c)
    if (!exponent) return std::nullopt;
    return binary('^', std::move(*base), std::move(*exponent), b);
  }

  OExpr binary(char op, OExpr lhs, OExpr rhs, std::size_t b) {
    OExpr e;
    e.kind = OExpr::Kind::binary;
    e.op = op;
    e.args.push_back(std::move(lhs));
    e.args.push_back(std::move(rhs));
    finish(e, b, tokens_[pos_ - 1].end);
    return e;
  }

  std::optional<OExpr> primary() {
    const Token t = peek();
    if (t.kind == Token::Kind::number) {
      ++pos_;
      return number(t);
    }
    if (t.kind == Token::Kind::ident) {
      ++pos_;
      if (at_op('(')) return call(t);
      OExpr n;
      n.kind = OExpr::Kind::name;
      n.text = text(t);
      finish(n, t.begin, t.end);
      return n;
    }
    if (at_op('(')) {
      ++pos_;
      auto inner = expr();
      if (!inner) return std::nullopt;
      if (!at_op(')')) return expected_close(t.begin);
      ++pos_;
      return inner;
    }
    if (t.kind == Token::Kind::end)
      error(t.begin, t.end, "expected an expression at the end of the value");
    else
      error(t.begin, t.end, "expected an expression, found `" + text(t) + "`");
    return std::nullopt;
  }

  std::optional<OExpr> expected_close(std::size_t open) {
    const Token& t = peek();
    if (t.kind == Token::Kind::end)
      error(open, open + 1, "unbalanced `(`: missing `)`");
    else
      error(t.begin, t.end, "expected `,` or `)`, found `" + text(t) + "`");
    return std::nullopt;
  }

  OExpr number(const Token& t) {
    OExpr n;
    n.kind = OExpr::Kind::number;
    std::string raw = text(t);
    n.number = std::strtod(raw.c_str(), nullptr);
    // .ntl spelling: a digit after every '.', no '+' in the exponent.
    std::string spelled;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '+') continue;
      spelled += raw[k];
      if (raw[k] == '.' && (k + 1 == raw.size() || !is_digit(raw[k + 1]))) spelled += '0';
    }
    n.text = spelled;
    finish(n, t.begin, t.end);
    return n;
  }

  std::optional<OExpr> call(const Token& name) {
    std::size_t open = peek().begin;
    ++pos_;
    OExpr c;
    c.kind = OExpr::Kind::call;
    c.text = text(name);
    c.name_range = v_.range(name.begin, name.end);
    if (!at_op(')')) {
      while (!failed_) {
        auto arg = expr();
        if (!arg) return std::nullopt;
        c.args.push_back(std::move(*arg));
        if (!at_op(',')) break;
        ++pos_;
      }
    }
    if (!at_op(')')) return expected_close(open);
    ++pos_;
    finish(c, name.begin, tokens_[pos_ - 1].end);
    return c;
  }

  const ValueText& v_;
  Diagnostics& diags_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  bool failed_ = false;
};

}  // namespace

std::optional<OExpr> parse_value(const ValueText& value, Diagnostics& diags, bool allow_tensor) {
  Parser p(value, diags);
  return p.run(allow_tensor);
}

}  // namespace naut::xml
