// Removed once the ast stage has real sources (printer, clone).
namespace naut::ast {
int placeholder_symbol() { return 0; }
}  // namespace naut::ast
