// Removed once the runtime has real sources.
namespace nrt {
int placeholder_symbol() { return 0; }
}  // namespace nrt
