#include "driver/files.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace naut::driver {

namespace fs = std::filesystem;

namespace {
std::string reason(int err) {
  return std::strerror(err);
}
}  // namespace

ReadResult read_text_file(const std::string& path) {
  ReadResult r;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    r.error = "cannot read '" + path + "': " + reason(errno);
    return r;
  }
  if (S_ISDIR(st.st_mode)) {
    r.error = "cannot read '" + path + "': it is a directory";
    return r;
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    r.error = "cannot read '" + path + "': " + reason(errno);
    return r;
  }
  std::string text;
  char buf[65536];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, got);
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) {
    r.error = "cannot read '" + path + "': " + reason(err);
    return r;
  }
  r.text = std::move(text);
  return r;
}

std::string write_file_atomic(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return "cannot write '" + path + "': " + reason(errno);
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int err = errno;
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    return "cannot write '" + path + "': " + reason(ok ? errno : err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    return "cannot write '" + path + "': " + reason(e);
  }
  return "";
}

std::string copy_file_atomic(const std::string& from, const std::string& to) {
  const std::string tmp = to + ".tmp." + std::to_string(::getpid());
  std::error_code ec;
  fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, ec);
  if (ec) return "cannot write '" + to + "': " + ec.message();
  fs::rename(tmp, to, ec);
  if (ec) {
    fs::remove(tmp);
    return "cannot write '" + to + "': " + ec.message();
  }
  return "";
}

std::string make_directories(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec && !fs::is_directory(dir)) return "cannot create directory '" + dir + "': " + ec.message();
  return "";
}

std::string digest(const std::vector<std::string_view>& parts) {
  // Two independent 64-bit FNV-1a lanes over the length-prefixed parts.
  std::uint64_t a = 0xcbf29ce484222325ULL, b = 0x84222325cbf29ce4ULL;
  auto eat = [&](unsigned char c) {
    a = (a ^ c) * 0x100000001b3ULL;
    b = (b ^ static_cast<unsigned char>(c + 0x5b)) * 0x100000001b3ULL;
    b ^= b >> 29;
  };
  for (auto part : parts) {
    std::uint64_t n = part.size();
    for (int k = 0; k < 8; ++k) eat(static_cast<unsigned char>(n >> (8 * k)));
    for (char c : part) eat(static_cast<unsigned char>(c));
  }
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return out;
}

Layout find_layout() {
  Layout l;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  fs::path bin = ec ? fs::current_path(ec) : exe.parent_path();
  l.bin_dir = bin.string();
  fs::path prefix = bin.parent_path();
  l.runtime_dir = (prefix / "share" / "nauticle" / "runtime").string();
  l.lib_dir = (prefix / "share" / "nauticle" / "lib").string();
  l.libnrt = (prefix / "lib" / "libnrt.a").string();
  l.mpi_lib_dir = (prefix / "lib" / "mpi").string();
  if (const char* mpi = std::getenv("NAUTC_MPI_LIB_DIR"); mpi && *mpi) l.mpi_lib_dir = mpi;
  return l;
}

std::string cache_root() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return (fs::path(xdg) / "nauticle").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".cache" / "nauticle").string();
  return "/tmp/nauticle-cache-" + std::to_string(::getuid());
}

std::string parent_dir(const std::string& path) {
  fs::path p = fs::path(path).parent_path();
  return p.empty() ? "." : p.string();
}

std::string file_stem(const std::string& path) {
  return fs::path(path).stem().string();
}

std::vector<std::string> list_files(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_regular_file(ec)) out.push_back(fs::relative(it->path(), dir, ec).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace naut::driver
