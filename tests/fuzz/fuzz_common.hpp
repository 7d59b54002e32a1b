#pragma once
// Shared by the fuzz targets: a per-process scratch file for the readers that take a path. (The
// front-end targets run on naut::with_big_stack, diag/big_stack.hpp: the front end recurses on
// nested input, and ASan frames are large.)
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace naut::fuzz {

/// A file path unique to this process under $TMPDIR (or /tmp), ending in `suffix`.
inline std::string scratch_path(const std::string& suffix) {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp && *tmp ? tmp : "/tmp") + "/naut-fuzz-" + std::to_string(getpid()) +
         suffix;
}

/// Writes `size` bytes to `path` (truncating); false on failure.
inline bool write_bytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = size == 0 || std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

}  // namespace naut::fuzz
