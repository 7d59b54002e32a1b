// The reference lexer: the file's bytes → compact tokens (state.hpp) with the generated NtlLexer.
// lex() (fast_lex.cpp) must agree with it; tests compare the two.
#include <antlr4-runtime.h>

#include "NtlLexer.h"
#include "parse/state.hpp"

namespace naut::parse_detail {
namespace {

/// Feeds the lexer one code point per byte (Latin-1), so that any byte sequence lexes (no UTF-8
/// decoding errors) and ANTLR's character positions are byte offsets and byte columns.
class ByteStream : public antlr4::ANTLRInputStream {
 public:
  explicit ByteStream(std::string_view bytes) {
    _data.resize(bytes.size());
    for (std::size_t k = 0; k < bytes.size(); ++k)
      _data[k] = static_cast<char32_t>(static_cast<unsigned char>(bytes[k]));
  }
};

}  // namespace

void lex_reference(ParseState& state) {
  ByteStream input(state.text);
  ntlgen::NtlLexer lexer(&input);
  lexer.removeErrorListeners();
  state.toks.clear();
  for (;;) {
    std::unique_ptr<antlr4::Token> t = lexer.nextToken();
    Tok tok;
    if (t->getType() == antlr4::Token::EOF) {
      tok.type = tok_eof;
      tok.start = tok.stop = static_cast<std::uint32_t>(state.text.size());
      tok.line = static_cast<std::uint32_t>(t->getLine());
      tok.col = static_cast<std::uint32_t>(t->getCharPositionInLine()) + 1;
      tok.end_line = tok.line;
      tok.end_col = tok.col + 1;
      state.toks.push_back(tok);
      return;
    }
    tok.type = static_cast<int>(t->getType());
    tok.start = static_cast<std::uint32_t>(t->getStartIndex());
    tok.stop = static_cast<std::uint32_t>(t->getStopIndex()) + 1;
    tok.line = static_cast<std::uint32_t>(t->getLine());
    tok.col = static_cast<std::uint32_t>(t->getCharPositionInLine()) + 1;
    tok.hidden = t->getChannel() != antlr4::Token::DEFAULT_CHANNEL;
    end_position(state.text, tok, ntlgen::NtlLexer::NL);
    state.toks.push_back(tok);
  }
}

}  // namespace naut::parse_detail
