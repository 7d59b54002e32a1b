// Parser driver: the pre-scan's chunks are parsed one by one with the `chunk` rule, in batches
// that share one token stream (to keep the per-statement overhead low).
#include "parse/antlr_bits.hpp"

namespace naut::parse_detail {
namespace {

constexpr std::size_t batch_tokens = 1 << 16;

/// A token source for the interface only: TokenStream::getTokenSource() must return one.
class NoSource : public antlr4::TokenSource {
 public:
  std::unique_ptr<antlr4::Token> nextToken() override {
    return std::make_unique<antlr4::CommonToken>(antlr4::Token::EOF);
  }
  std::size_t getLine() const override { return 0; }
  std::size_t getCharPositionInLine() override { return 0; }
  antlr4::CharStream* getInputStream() override { return nullptr; }
  std::string getSourceName() override { return "ntl"; }
  antlr4::TokenFactory<antlr4::CommonToken>* getTokenFactory() override {
    return antlr4::CommonTokenFactory::DEFAULT.get();
  }
};

/// The parser's input: the visible tokens of chunks [first, last), each followed by END (at
/// the chunk's terminator), then EOF; all in one array (no allocation per token). Each token's
/// start index is its index in ParseState::toks (see gidx()).
class BatchStream : public antlr4::TokenStream {
 public:
  BatchStream(const ParseState& s, std::size_t first, std::size_t last) {
    std::size_t n = 1;
    for (std::size_t c = first; c < last; ++c)
      for (std::size_t k = s.chunks[c].first; k <= s.chunks[c].term; ++k)
        n += k == s.chunks[c].term || !s.toks[k].hidden;
    toks_.reserve(n);
    for (std::size_t c = first; c < last; ++c) {
      const Chunk& chunk = s.chunks[c];
      for (std::size_t k = chunk.first; k < chunk.term; ++k)
        if (!s.toks[k].hidden) add(s, static_cast<std::size_t>(s.toks[k].type), k);
      add(s, P::END, chunk.term);
    }
    add(s, antlr4::Token::EOF, s.toks.size() - 1);
  }

  antlr4::Token* LT(ssize_t k) override {
    if (k == 0) return nullptr;
    if (k < 0) return static_cast<ssize_t>(p_) + k < 0 ? nullptr : &toks_[p_ + k];
    return &toks_[std::min(p_ + static_cast<std::size_t>(k) - 1, toks_.size() - 1)];
  }
  antlr4::Token* get(std::size_t index) const override {
    return const_cast<antlr4::CommonToken*>(&toks_[std::min(index, toks_.size() - 1)]);
  }
  antlr4::TokenSource* getTokenSource() const override { return &source_; }
  std::string getText(const antlr4::misc::Interval&) override { return {}; }
  std::string getText() override { return {}; }
  std::string getText(antlr4::RuleContext*) override { return {}; }
  std::string getText(antlr4::Token*, antlr4::Token*) override { return {}; }
  void consume() override {
    if (p_ + 1 < toks_.size()) ++p_;
  }
  std::size_t LA(ssize_t i) override {
    antlr4::Token* t = LT(i);
    return t ? t->getType() : antlr4::Token::INVALID_TYPE;
  }
  ssize_t mark() override { return 0; }
  void release(ssize_t) override {}
  std::size_t index() override { return p_; }
  void seek(std::size_t index) override { p_ = std::min(index, toks_.size() - 1); }
  std::size_t size() override { return toks_.size(); }
  std::string getSourceName() const override { return "ntl"; }

 private:
  void add(const ParseState& s, std::size_t type, std::size_t k) {
    const Tok& t = s.toks[k];
    antlr4::CommonToken& tok = toks_.emplace_back(type);
    tok.setStartIndex(k);
    tok.setStopIndex(k);
    tok.setLine(t.line);
    tok.setCharPositionInLine(t.col - 1);
    tok.setTokenIndex(toks_.size() - 1);
  }

  std::vector<antlr4::CommonToken> toks_;
  std::size_t p_ = 0;
  mutable NoSource source_;
};

}  // namespace

void parse_chunks(ParseState& state, ast::Module& module) {
  std::vector<Chunk> kept;  // the chunks to parse, contiguous for BatchSource
  for (const Chunk& c : state.chunks)
    if (!c.rejected) kept.push_back(c);
  state.chunks.swap(kept);

  auto strategy = std::make_shared<ErrorStrategy>(state);
  std::unique_ptr<P> parser;
  Builder builder(state);
  for (std::size_t first = 0; first < state.chunks.size();) {
    std::size_t last = first, tokens = 0;
    while (last < state.chunks.size() && (last == first || tokens < batch_tokens)) {
      tokens += state.chunks[last].term - state.chunks[last].first + 1;
      ++last;
    }
    BatchStream stream(state, first, last);
    if (!parser) {
      parser = std::make_unique<P>(&stream);
      parser->removeErrorListeners();
      parser->setErrorHandler(strategy);
      parser->getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(
          antlr4::atn::PredictionMode::SLL);
    } else {
      parser->setTokenStream(&stream);
    }
    for (std::size_t k = first; k < last; ++k) {
      strategy->set_chunk(&state.chunks[k]);
      try {
        P::ChunkContext* tree = parser->chunk();
        if (auto item = builder.item(tree->statement())) module.items.push_back(std::move(*item));
      } catch (const antlr4::RuntimeException& e) {  // not expected: recovery ends every chunk
        state.error_at(state.chunks[k].first,
                       std::string("internal compiler error while parsing: ") + e.what());
      }
      parser->getTreeTracker().reset();  // the tree is done with
      while (stream.LT(-1) && stream.LT(-1)->getType() != P::END &&
             stream.LA(1) != antlr4::Token::EOF)
        stream.consume();  // stay in step with the chunks (recovery always ends at END)
    }
    parser->setTokenStream(nullptr);
    first = last;
  }
}

}  // namespace naut::parse_detail
