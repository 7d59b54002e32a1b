// Shared pieces of nrt::io: atomic files, directories, names, number formatting, snapshot helpers.
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cstdlib>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <set>

#include <fmt/format.h>

#include "io_detail.hpp"

namespace nrt::io {
namespace detail {

std::string errno_text(int err) {
  char buf[256] = {0};
  // GNU strerror_r may return a static string instead of filling buf.
  auto result = strerror_r(err, buf, sizeof buf);
  if constexpr (std::is_same_v<decltype(result), char*>) {
    return result;
  } else {
    return result == 0 ? std::string(buf) : fmt::format("error {}", err);
  }
}

namespace {

bool valid_name(std::string_view name) {
  if (name.empty() || name.size() > 200) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.';
  });
}

std::optional<Error> check_name(std::string_view path, std::string_view what, std::string_view name,
                                std::set<std::string, std::less<>>& seen) {
  if (!valid_name(name))
    return Error{
        fmt::format("cannot write '{}': invalid {} name '{}'", path, what, printable(name))};
  if (name.starts_with("__"))
    return Error{fmt::format("cannot write '{}': {} name '{}' starts with '__' (reserved)", path,
                             what, name)};
  if (!seen.emplace(name).second)
    return Error{
        fmt::format("cannot write '{}': {} name '{}' is reserved or used twice", path, what, name)};
  return std::nullopt;
}

std::optional<Error> check_globals(std::string_view path, std::string_view what,
                                   const std::vector<Global>& globals,
                                   std::set<std::string, std::less<>> seen) {
  for (const Global& g : globals) {
    if (auto e = check_name(path, what, g.name, seen)) return e;
    if (g.components < 1 || g.components > 9)
      return Error{fmt::format("cannot write '{}': {} '{}' has {} components (expected 1 to 9)",
                               path, what, g.name, g.components)};
  }
  return std::nullopt;
}

}  // namespace

std::optional<Error> check_snapshot(const SnapshotView& s, std::string_view path) {
  if (s.dim < 1 || s.dim > 3)
    return Error{fmt::format("cannot write '{}': dimension {} (expected 1, 2 or 3)", path, s.dim)};
  if (s.n > 0 && (!s.r || !s.id || !s.gid))
    return Error{fmt::format("cannot write '{}': missing r, id or gid array", path)};
  if (s.n > 0x7fffffff)
    return Error{fmt::format("cannot write '{}': {} particles (at most 2^31-1)", path, s.n)};
  std::set<std::string, std::less<>> seen{"r", "id", "gid"};
  for (const ArrayView& a : s.fields) {
    if (auto e = check_name(path, "field", a.name, seen)) return e;
    const bool kind_ok = a.components == 1 || a.components == 3 || a.components == 9;
    if (!kind_ok || a.dim_components != dim_components_of(a.components, s.dim))
      return Error{fmt::format("cannot write '{}': field '{}' has components {}/{} in {}-D", path,
                               a.name, a.components, a.dim_components, s.dim)};
    if (s.n > 0 && !a.data)
      return Error{fmt::format("cannot write '{}': field '{}' has no data", path, a.name)};
  }
  if (auto e = check_globals(path, "global", s.globals, {"time", "step"})) return e;
  return check_globals(path, "state", s.state, {"dim", "output_index"});
}

std::optional<Error> check_readable(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{fmt::format("cannot open '{}': {}", path, errno_text(errno))};
  struct stat st {};
  const bool dir = fstat(fd, &st) == 0 && S_ISDIR(st.st_mode);
  ::close(fd);
  if (dir) return Error{fmt::format("cannot read '{}': {}", path, errno_text(EISDIR))};
  return std::nullopt;
}

std::variant<std::string, Error> read_whole_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{fmt::format("cannot open '{}': {}", path, errno_text(errno))};
  struct stat st {};
  if (fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    const int err = S_ISDIR(st.st_mode) ? EISDIR : errno;
    ::close(fd);
    return Error{fmt::format("cannot read '{}': {}", path, errno_text(err))};
  }
  std::string data(S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size) : 0, '\0');
  std::size_t size = 0;
  for (;;) {
    if (size == data.size()) data.resize(std::max<std::size_t>(2 * size, 1 << 16));
    const ssize_t got = ::read(fd, data.data() + size, data.size() - size);
    if (got == 0) break;
    if (got < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      return Error{fmt::format("cannot read '{}': {}", path, errno_text(err))};
    }
    size += static_cast<std::size_t>(got);
  }
  ::close(fd);
  data.resize(size);
  return data;
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

std::optional<Error> AtomicFile::open(const std::string& path) {
  path_ = path;
  tmp_ = fmt::format("{}.tmp.{}", path, ::getpid());
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int err = errno;
    tmp_.clear();
    return Error{fmt::format("cannot write '{}': {}", path, errno_text(err))};
  }
  return std::nullopt;
}

void AtomicFile::write(std::string_view bytes) {
  buffer_.append(bytes);
  maybe_flush();
}

void AtomicFile::maybe_flush() {
  if (buffer_.size() >= (1u << 20)) flush();
}

bool AtomicFile::flush() {
  std::size_t done = 0;
  while (error_ == 0 && done < buffer_.size()) {
    const ssize_t put = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (put < 0 && errno == EINTR) continue;
    if (put <= 0)
      error_ = put < 0 ? errno : EIO;
    else
      done += static_cast<std::size_t>(put);
  }
  buffer_.clear();
  return error_ == 0;
}

// Writing to a temporary and renaming it is what makes a killed process never leave a
// truncated file; fsync only adds durability against power loss and costs ~40 ms per file,
// so it is opt-in: NRT_FSYNC=1.
static bool durable_writes() {
  static const bool on = [] {
    const char* v = std::getenv("NRT_FSYNC");
    return v != nullptr && v[0] == '1';
  }();
  return on;
}

std::optional<Error> AtomicFile::commit() {
  if (fd_ < 0) return Error{fmt::format("cannot write '{}': not open", path_)};
  if (flush() && durable_writes() && ::fsync(fd_) != 0) error_ = errno;
  if (::close(fd_) != 0 && error_ == 0) error_ = errno;
  fd_ = -1;
  if (error_ == 0 && ::rename(tmp_.c_str(), path_.c_str()) != 0) error_ = errno;
  if (error_ != 0) return Error{fmt::format("cannot write '{}': {}", path_, errno_text(error_))};
  tmp_.clear();
  sync_parent_directory(path_);
  return std::nullopt;
}

void sync_parent_directory(const std::string& path) {
  if (!durable_writes()) return;
  const auto slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "."
                          : slash == 0               ? "/"
                                                     : path.substr(0, slash);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

int sync_file(const std::string& path) {
  if (!durable_writes()) return 0;
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return errno;
  const int rc = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  return rc;
}

std::optional<double> parse_double(std::string_view token, bool& out_of_range) {
  out_of_range = false;
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (end != token.data() + token.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    out_of_range = true;
    return std::nullopt;
  }
  if (ec != std::errc{}) return std::nullopt;
  return v;
}

std::string printable(std::string_view token) {
  std::string out;
  for (char c : token.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (token.size() > 40) out += "...";
  return out;
}

void append_double(std::string& out, double v) {
  fmt::format_to(std::back_inserter(out), "{}", v);
}

void append_be64(std::string& out, std::uint64_t v) {
  for (int shift = 56; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xff);
}

void append_be32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xff);
}

std::uint64_t load_be(const char* p, int bytes) {
  std::uint64_t v = 0;
  for (int k = 0; k < bytes; ++k) v = (v << 8) | static_cast<unsigned char>(p[k]);
  return v;
}

void pad_tuple(const double* in, int components, int dim, double* padded) {
  std::fill(padded, padded + components, 0.0);
  if (components == 9) {
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b) padded[3 * a + b] = in[dim * a + b];
  } else {
    std::copy(in, in + dim_components_of(components, dim), padded);
  }
}

void unpad_tuple(const double* padded, int components, int dim, double* out) {
  if (components == 9) {
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b) out[dim * a + b] = padded[3 * a + b];
  } else {
    std::copy(padded, padded + dim_components_of(components, dim), out);
  }
}

}  // namespace detail

SnapshotView Snapshot::view() const {
  SnapshotView v;
  v.case_name = case_name;
  v.dim = dim;
  v.time = time;
  v.step = step;
  v.output_index = output_index;
  v.n = n;
  v.r = r.data();
  v.id = id.data();
  v.gid = gid.data();
  for (const Array& a : fields) v.fields.push_back(a.view());
  v.globals = globals;
  v.state = state;
  return v;
}

namespace {
template <class T>
const T* find_named(const std::vector<T>& items, std::string_view name) {
  for (const T& item : items)
    if (item.name == name) return &item;
  return nullptr;
}
}  // namespace

const Array* Snapshot::find_field(std::string_view name) const {
  return find_named(fields, name);
}
const Global* Snapshot::find_global(std::string_view name) const {
  return find_named(globals, name);
}
const Global* Snapshot::find_state(std::string_view name) const {
  return find_named(state, name);
}

std::string step_name(std::int64_t output_index, std::string_view extension) {
  return fmt::format("step_{:06d}{}", output_index, extension);
}

std::optional<Error> ensure_directory(const std::string& dir) {
  if (dir.empty()) return std::nullopt;
  struct stat st {};
  for (std::size_t pos = 1;; ++pos) {
    pos = dir.find('/', pos);
    const std::string prefix = dir.substr(0, pos);
    if (::mkdir(prefix.c_str(), 0755) != 0 && errno != EEXIST)
      return Error{
          fmt::format("cannot create output directory '{}': {}", dir, detail::errno_text(errno))};
    if (pos == std::string::npos) break;
  }
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    return Error{
        fmt::format("cannot create output directory '{}': {}", dir, detail::errno_text(ENOTDIR))};
  return std::nullopt;
}

int remove_stale_temporaries(const std::string& dir) {
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return 0;
  int removed = 0;
  while (const dirent* e = ::readdir(d)) {
    const std::string_view name(e->d_name);
    const std::size_t at = name.rfind(".tmp.");
    if (at == std::string_view::npos || at == 0) continue;
    const std::string_view digits = name.substr(at + 5);
    long pid = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
    if (ec != std::errc{} || end != digits.data() + digits.size() || pid <= 0) continue;
    if (pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    if (::unlink((dir + "/" + std::string(name)).c_str()) == 0) ++removed;
  }
  ::closedir(d);
  return removed;
}

std::optional<Error> write_file_atomic(const std::string& path, std::string_view bytes) {
  detail::AtomicFile file;
  if (auto e = file.open(path)) return e;
  file.write(bytes);
  return file.commit();
}

}  // namespace nrt::io
