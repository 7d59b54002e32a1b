// read_snapshot (dispatch on the file type; .h5 checked in a child process first) and read_points
// (whitespace-separated point files).
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <functional>

#include <fmt/format.h>

#include "h5_module.hpp"
#include "io_detail.hpp"

namespace nrt::io {
namespace {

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

/// In the forked child: default action for crash signals and SIGALRM (unblocked), no core file,
/// stderr on /dev/null, and a real-time timer that kills the child after `bound_ms`.
void prepare_child(long bound_ms) {
  const rlimit no_core{0, 0};  // a crash here must not leave a core file behind
  setrlimit(RLIMIT_CORE, &no_core);
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM}) std::signal(sig, SIG_DFL);
  sigset_t alarm_only;
  sigemptyset(&alarm_only);
  sigaddset(&alarm_only, SIGALRM);
  sigprocmask(SIG_UNBLOCK, &alarm_only, nullptr);
  const int null = open("/dev/null", O_WRONLY);
  if (null >= 0) dup2(null, STDERR_FILENO);
  itimerval timer{};
  timer.it_value.tv_sec = bound_ms / 1000;
  timer.it_value.tv_usec = static_cast<suseconds_t>(bound_ms % 1000 * 1000);
  setitimer(ITIMER_REAL, &timer, nullptr);
}

}  // namespace

namespace detail {

/// How long the child may read a file of `file_bytes`: 60 s plus 1 s per 4 MiB.
long child_read_bound_ms(std::uintmax_t file_bytes) {
  constexpr std::uintmax_t per_second = 4u << 20;  // 4 MiB/s: far below any local disk
  const std::uintmax_t extra = std::min<std::uintmax_t>(file_bytes / per_second, 1u << 20);
  return 60'000 + static_cast<long>(extra) * 1000;
}

/// Runs `work` (true: the file read, false: a clean Error the real read will give again) in a
/// forked child killed by SIGALRM after `bound_ms`. nullopt if the child finished either way (or
/// fork() failed: then the caller reads in-process as before), else an Error naming `path` and
/// how the child ended: "timed out", "crashed ...: segmentation fault", or the signal or status.
std::optional<Error> run_read_in_child(const std::string& path, const std::function<bool()>& work,
                                       long bound_ms) {
  const pid_t pid = fork();
  if (pid < 0) return std::nullopt;
  if (pid == 0) {
    prepare_child(bound_ms);
    _exit(work() ? 0 : 3);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return std::nullopt;
  if (WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 3))
    return std::nullopt;
  const std::string head = fmt::format("{} is not a readable restart file", path);
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    return Error{
        fmt::format("{} (reading it timed out: the HDF5 library had not finished after {} s)", head,
                    (bound_ms + 999) / 1000)};
  if (WIFSIGNALED(status) && signal_text(WTERMSIG(status)))
    return Error{fmt::format("{} (the HDF5 library crashed reading it: {})", head,
                             signal_text(WTERMSIG(status)))};
  return Error{fmt::format("{} (reading it in a child process ended with {} {})", head,
                           WIFSIGNALED(status) ? "signal" : "exit status",
                           WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status))};
}

}  // namespace detail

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

/// libhdf5 1.10 itself crashes on some corrupted files (tests/fuzz/known_crashes/), and a hang
/// would hang the restart. So the whole read (every attribute and dataset, and the close) runs
/// first in a forked child (run_read_in_child) with a time limit that grows with the file's size.
std::optional<Error> check_h5_in_child(const std::string& path, const std::string& group) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  return detail::run_read_in_child(
      path, [&] { return std::holds_alternative<Snapshot>(detail::read_h5(path, group)); },
      detail::child_read_bound_ms(ec ? 0 : bytes));
}

std::variant<Snapshot, Error> read_h5_checked(const std::string& path, const std::string& group) {
  if (auto e = detail::check_readable(path)) return *e;
  std::string why;  // the module is loaded here, not in the child (h5_module.hpp)
  if (!detail::h5_module(&why)) return Error{fmt::format("cannot read '{}': {}", path, why)};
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
