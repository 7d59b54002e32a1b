// Command-line parsing of a case executable: `--flag VALUE` or `--flag=VALUE`.
#include "cli.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include <fmt/format.h>

#include "nrt/driver.hpp"

namespace nrt::cli {
namespace {

std::optional<double> to_double(std::string_view s) {
  if (s.empty()) return std::nullopt;
  std::string tmp(s);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(tmp.c_str(), &end);
  if (end != tmp.c_str() + tmp.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

template <class Int>
std::optional<Int> to_int(std::string_view s) {
  Int v{};
  if (s.empty()) return std::nullopt;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

bool valid_param_name(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
          c == '.'))
      return false;
  return !(s[0] >= '0' && s[0] <= '9');
}

std::optional<Format> to_format(std::string_view s) {
  if (s == "vtk") return Format::vtk;
  if (s == "vtk-binary" || s == "vtk_binary") return Format::vtk_binary;
  if (s == "hdf5") return Format::hdf5;
  if (s == "none") return Format::none;
  return std::nullopt;
}

/// One flag with its value: returns an error or "".
std::string apply(std::string_view flag, std::string_view value, Options& o) {
  auto bad = [&](std::string_view what) {
    return fmt::format("{} expects {}, got '{}'", flag, what, value);
  };
  if (flag == "--out") {
    if (value.empty()) return bad("a directory");
    o.out = std::string(value);
  } else if (flag == "--format") {
    o.format = to_format(value);
    if (!o.format) return bad("vtk, vtk-binary, hdf5 or none");
  } else if (flag == "--threads") {
    auto v = to_int<int>(value);
    if (!v || *v < 1) return bad("a positive integer");
    o.threads = *v;
  } else if (flag == "--seed") {
    auto v = to_int<std::uint64_t>(value);
    if (!v) return bad("a non-negative integer");
    o.seed = *v;
  } else if (flag == "--end-time") {
    auto v = to_double(value);
    if (!v || *v < 0) return bad("a non-negative number");
    o.end_time = *v;
  } else if (flag == "--max-steps") {
    auto v = to_int<std::int64_t>(value);
    if (!v || *v < 0) return bad("a non-negative integer");
    o.max_steps = *v;
  } else if (flag == "--set") {
    const auto eq = value.find('=');
    if (eq == std::string_view::npos) return bad("NAME=VALUE");
    const std::string_view name = value.substr(0, eq);
    if (!valid_param_name(name)) return fmt::format("--set: '{}' is not a parameter name", name);
    auto v = to_double(value.substr(eq + 1));
    if (!v) return fmt::format("--set {}: '{}' is not a number", name, value.substr(eq + 1));
    o.sets.emplace_back(std::string(name), *v);
  } else if (flag == "--restart") {
    if (value.empty()) return bad("a file");
    o.restart = std::string(value);
  } else {
    return fmt::format("unknown option '{}'", flag);
  }
  return {};
}

}  // namespace

std::string parse(int argc, char** argv, Options& o) {
  for (int k = 1; k < argc; ++k) {
    std::string_view arg = argv[k];
    if (arg == "--help" || arg == "-h") {
      o.help = true;
      continue;
    }
    if (arg == "--quiet" || arg == "-q") {
      o.quiet = true;
      continue;
    }
    if (!arg.starts_with("--")) return fmt::format("unexpected argument '{}'", arg);
    std::string_view flag = arg, value;
    const auto eq = arg.find('=');
    const bool inline_value = eq != std::string_view::npos;
    if (inline_value) {
      flag = arg.substr(0, eq);
      value = arg.substr(eq + 1);
    }
    static constexpr std::string_view known[] = {"--out",  "--format",   "--threads",
                                                 "--seed", "--end-time", "--max-steps",
                                                 "--set",  "--restart"};
    bool is_known = false;
    for (auto f : known) is_known = is_known || f == flag;
    if (!is_known) return fmt::format("unknown option '{}'", flag);
    if (!inline_value) {
      if (k + 1 >= argc) return fmt::format("{} needs a value", flag);
      value = argv[++k];
    }
    if (std::string e = apply(flag, value, o); !e.empty()) return e;
  }
  return {};
}

std::string usage(const std::string& program, const std::vector<StateBase::ParamValue>& params) {
  std::string u = fmt::format(
      "usage: {} [--out DIR] [--format vtk|vtk-binary|hdf5|none] [--threads N] [--seed S]\n"
      "       [--end-time T] [--max-steps N] [--set NAME=VALUE ...] [--restart FILE] [--quiet]\n"
      "       [--help]\n"
      "  --out DIR          output directory (default: CASE_out, CASE = the case's name)\n"
      "  --format F         output format (default: the case's)\n"
      "  --threads N        OpenMP threads (default: OMP_NUM_THREADS or all cores); waiting\n"
      "                     threads spin GOMP_SPINCOUNT={} times, then sleep (unless\n"
      "                     OMP_WAIT_POLICY or GOMP_SPINCOUNT is set)\n"
      "  --seed S           random seed (default: the case's)\n"
      "  --end-time T       stop at simulated time T instead of the case's end\n"
      "  --max-steps N      stop after N steps of this run\n"
      "  --set NAME=VALUE   override a param (repeatable)\n"
      "  --restart FILE     continue from an output of this case (.vtk, or .h5[:step_NNNNNN])\n"
      "  --quiet            no progress on stderr\n",
      program, default_spin_count);
  if (params.empty()) {
    u += "params: none\n";
  } else {
    u += "params:";
    for (const auto& p : params) u += fmt::format(" {}={}", p.name, p.value);
    u += "\n";
  }
  return u;
}

}  // namespace nrt::cli
