// read_snapshot (dispatch on the file type; .h5 checked in a child process first) and read_points
// (whitespace-separated point files).
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>

#include <fmt/format.h>

#include "io_detail.hpp"

namespace nrt::io {
namespace {

bool ends_with_h5(std::string_view path) {
  return path.ends_with(".h5") || path.ends_with(".hdf5");
}

std::vector<std::string_view> split_columns(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  while (k < line.size()) {
    while (k < line.size() && space(line[k])) ++k;
    const std::size_t start = k;
    while (k < line.size() && !space(line[k])) ++k;
    if (k > start) out.push_back(line.substr(start, k - start));
  }
  return out;
}

/// One line of a point file; appends `dim` coordinates or returns the message (without location).
std::optional<std::string> point_line(std::string_view line, int dim, std::size_t& columns,
                                      std::size_t& first_line, std::size_t line_no,
                                      std::vector<double>& xyz) {
  const auto cols = split_columns(line);
  if (cols.empty()) return std::nullopt;
  const auto d = static_cast<std::size_t>(dim);
  if (cols.size() != d && cols.size() != 3)
    return dim == 3 ? fmt::format("expected 3 columns, found {}", cols.size())
                    : fmt::format("expected {} or 3 columns, found {}", dim, cols.size());
  if (columns == 0) {
    columns = cols.size();
    first_line = line_no;
  } else if (cols.size() != columns) {
    return fmt::format("{} columns, but line {} has {}", cols.size(), first_line, columns);
  }
  for (std::size_t c = 0; c < cols.size(); ++c) {
    bool out_of_range = false;
    const auto v = detail::parse_double(cols[c], out_of_range);
    if (out_of_range) return fmt::format("number out of range '{}'", detail::printable(cols[c]));
    if (!v) return fmt::format("expected a number, found '{}'", detail::printable(cols[c]));
    if (!std::isfinite(*v))
      return fmt::format("non-finite coordinate '{}'", detail::printable(cols[c]));
    if (c < d) xyz.push_back(*v);
  }
  return std::nullopt;
}

const char* signal_text(int sig) {
  switch (sig) {
    case SIGSEGV:
      return "segmentation fault";
    case SIGBUS:
      return "bus error";
    case SIGFPE:
      return "floating-point exception";
    case SIGILL:
      return "illegal instruction";
    default:
      return nullptr;
  }
}

/// libhdf5 1.10 itself crashes on some corrupted files (tests/fuzz/known_crashes/). So the whole
/// read (every attribute and dataset, and the close) runs first in a forked child with the
/// default action for crash signals, no core file and stderr on /dev/null; nullopt if the child
/// finished (the file read, or a clean Error the real read will give again), else an Error saying
/// how it died. Without fork() (EAGAIN) the file is read in this process as before.
std::optional<Error> check_h5_in_child(const std::string& path, const std::string& group) {
  const pid_t pid = fork();
  if (pid < 0) return std::nullopt;
  if (pid == 0) {
    const rlimit no_core{0, 0};  // a crash here must not leave a core file behind
    setrlimit(RLIMIT_CORE, &no_core);
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) dup2(null, STDERR_FILENO);
    const auto got = detail::read_h5(path, group);
    _exit(std::holds_alternative<Snapshot>(got) ? 0 : 3);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return std::nullopt;
  if (WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 3))
    return std::nullopt;
  const std::string head = fmt::format("{} is not a readable restart file", path);
  if (WIFSIGNALED(status) && signal_text(WTERMSIG(status)))
    return Error{fmt::format("{} (the HDF5 library crashed reading it: {})", head,
                             signal_text(WTERMSIG(status)))};
  return Error{fmt::format("{} (reading it in a child process ended with {} {})", head,
                           WIFSIGNALED(status) ? "signal" : "exit status",
                           WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status))};
}

std::variant<Snapshot, Error> read_h5_checked(const std::string& path, const std::string& group) {
  if (auto e = detail::check_readable(path)) return *e;
  if (auto e = check_h5_in_child(path, group)) return *e;
  return detail::read_h5(path, group);
}

}  // namespace

std::variant<Points, Error> read_points(const std::string& path, int dim) {
  if (dim < 1 || dim > 3)
    return Error{fmt::format("{}: dimension {} (expected 1, 2 or 3)", path, dim)};
  auto file = detail::read_whole_file(path);
  if (auto* e = std::get_if<Error>(&file)) return *e;
  const std::string_view text = std::get<std::string>(file);
  Points points;
  std::size_t columns = 0, first_line = 0, line_no = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    ++line_no;
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    if (auto message = point_line(line, dim, columns, first_line, line_no, points.xyz))
      return Error{fmt::format("{}:{}: {}", path, line_no, *message)};
  }
  points.n = points.xyz.size() / static_cast<std::size_t>(dim);
  if (points.n == 0) return Error{fmt::format("{}: no points", path)};
  return points;
}

std::variant<Snapshot, Error> read_snapshot(const std::string& path) {
  const auto colon = path.rfind(':');
  if (colon != std::string::npos && ends_with_h5(std::string_view(path).substr(0, colon)))
    return read_h5_checked(path.substr(0, colon), path.substr(colon + 1));
  if (ends_with_h5(path)) return read_h5_checked(path, "");
  auto file = detail::read_whole_file(path);
  if (auto* e = std::get_if<Error>(&file)) return *e;
  const std::string& bytes = std::get<std::string>(file);
  if (bytes.starts_with("\x89HDF\r\n")) return read_h5_checked(path, "");
  return detail::read_vtk(path, bytes);
}

}  // namespace nrt::io
