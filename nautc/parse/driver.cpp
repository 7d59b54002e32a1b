// Parser driver: each chunk of the pre-scan is parsed on its own with the generated parser.
#include "parse/antlr_bits.hpp"

namespace naut::parse_detail {
namespace {

/// Hands the parser the visible tokens of one chunk, then an EOF at the chunk's terminator.
/// Each token's start index is its index in ParseState::toks (see gidx()).
class ChunkSource : public antlr4::TokenSource {
 public:
  ChunkSource(const ParseState& s, const Chunk& c) : s_(s), next_(c.first), term_(c.term) {}

  std::unique_ptr<antlr4::Token> nextToken() override {
    while (next_ < term_ && s_.toks[next_].hidden) ++next_;
    std::size_t k = next_ < term_ ? next_++ : term_;
    const Tok& t = s_.toks[k];
    auto type = k == term_ ? antlr4::Token::EOF : static_cast<std::size_t>(t.type);
    auto tok = std::make_unique<antlr4::CommonToken>(type);
    tok->setStartIndex(k);
    tok->setStopIndex(k);
    tok->setLine(t.line);
    tok->setCharPositionInLine(t.col - 1);
    line_ = t.line;
    col_ = t.col - 1;
    return tok;
  }
  std::size_t getLine() const override { return line_; }
  std::size_t getCharPositionInLine() override { return col_; }
  antlr4::CharStream* getInputStream() override { return nullptr; }
  std::string getSourceName() override { return "ntl"; }
  antlr4::TokenFactory<antlr4::CommonToken>* getTokenFactory() override {
    return antlr4::CommonTokenFactory::DEFAULT.get();
  }

 private:
  const ParseState& s_;
  std::size_t next_, term_;
  std::size_t line_ = 1, col_ = 0;
};

}  // namespace

void parse_chunks(ParseState& state, ast::Module& module) {
  auto strategy = std::make_shared<ErrorStrategy>(state);
  std::unique_ptr<P> parser;
  Builder builder(state);
  for (const Chunk& chunk : state.chunks) {
    if (chunk.rejected) continue;
    ChunkSource source(state, chunk);
    antlr4::CommonTokenStream stream(&source);
    if (!parser) {
      parser = std::make_unique<P>(&stream);
      parser->removeErrorListeners();
      parser->setErrorHandler(strategy);
    } else {
      parser->setTokenStream(&stream);  // also frees the previous chunk's tree
    }
    strategy->set_chunk(&chunk);
    P::ChunkContext* tree = parser->chunk();
    if (auto item = builder.item(tree->statement())) module.items.push_back(std::move(*item));
    parser->setTokenStream(nullptr);
  }
}

}  // namespace naut::parse_detail
