// libFuzzer target: the point-file reader (nrt::io::read_points). The first byte picks the
// dimension (1, 2 or 3); the rest is the file.
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>

#include "fuzz_common.hpp"
#include "nrt/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 256 * 1024) return -1;
  static const std::string path = naut::fuzz::scratch_path(".xyz");
  const int dim = 1 + data[0] % 3;
  if (!naut::fuzz::write_bytes(path, data + 1, size - 1)) return 0;
  auto got = nrt::io::read_points(path, dim);
  if (auto* p = std::get_if<nrt::io::Points>(&got)) {
    if (p->n == 0 || p->xyz.size() != p->n * static_cast<std::size_t>(dim)) __builtin_trap();
  } else if (std::get<nrt::io::Error>(got).message.empty()) {
    __builtin_trap();
  }
  return 0;
}
