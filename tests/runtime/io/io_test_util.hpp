#pragma once
// Helpers for the nrt::io tests: temporary directories, snapshots full of awkward doubles, bitwise
// comparison, small file utilities and running /usr/bin/python3.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "nrt/io.hpp"

namespace nrt::io::test {

/// A fresh directory under /tmp, removed with everything in it at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "nrt_io_XXXXXX").string();
    path_ = ::mkdtemp(pattern.data()) ? pattern : std::string();
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

/// Random finite doubles over the whole exponent range (subnormals included) plus special cases.
inline double awkward_double(std::mt19937_64& rng, std::size_t k) {
  static const double specials[] = {0.0,
                                    -0.0,
                                    0.1,
                                    -1.0 / 3.0,
                                    5e-324,
                                    2.2250738585072014e-308,
                                    1.7976931348623157e308,
                                    -1e-300,
                                    123456789.123456789};
  if (k < std::size(specials)) return specials[k];
  for (;;) {
    const double v = std::bit_cast<double>(rng());
    if (std::isfinite(v)) return v;
  }
}

/// A snapshot in `dim` dimensions with n particles, a scalar, a vector and a matrix field,
/// globals of every shape and runtime state.
inline Snapshot make_snapshot(int dim, std::size_t n, std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::size_t k = 0;
  auto next = [&] { return awkward_double(rng, k++); };
  Snapshot s;
  s.case_name = "dam_break";
  s.dim = dim;
  s.time = 0.30000000000000004;
  s.step = 123456789012LL;
  s.output_index = 42;
  s.n = n;
  const auto d = static_cast<std::size_t>(dim);
  for (std::size_t i = 0; i < n * d; ++i) s.r.push_back(next());
  for (std::size_t i = 0; i < n; ++i) {
    s.id.push_back(static_cast<std::int64_t>(i * 7919) + (std::int64_t{1} << 40));
    s.gid.push_back(static_cast<std::int32_t>(i % 5) - 2);
  }
  const std::pair<const char*, int> kinds[] = {{"rho", 1}, {"v", 3}, {"sigma", 9}};
  for (auto [name, components] : kinds) {
    Array a{name, components, components == 1 ? 1 : components == 3 ? dim : dim * dim, {}};
    for (std::size_t i = 0; i < n * static_cast<std::size_t>(a.dim_components); ++i)
      a.data.push_back(next());
    s.fields.push_back(std::move(a));
  }
  const std::pair<const char*, int> globals[] = {{"dt", 1}, {"g", dim}, {"M", dim * dim}};
  for (auto [name, components] : globals) {
    Global g{name, components, {}};
    for (int c = 0; c < components; ++c) g.value[static_cast<std::size_t>(c)] = next();
    s.globals.push_back(g);
  }
  s.state.push_back(Global{"next_output", 1, {0.4}});
  s.state.push_back(Global{"user_dt", 1, {1e-3}});
  return s;
}

inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

inline void expect_same_doubles(const std::vector<double>& a, const std::vector<double>& b,
                                const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k)
    ASSERT_TRUE(same_bits(a[k], b[k])) << what << "[" << k << "]: " << a[k] << " vs " << b[k];
}

inline void expect_same_globals(const std::vector<Global>& a, const std::vector<Global>& b,
                                const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (const Global& g : a) {
    auto it = std::find_if(b.begin(), b.end(), [&](const Global& h) { return h.name == g.name; });
    ASSERT_NE(it, b.end()) << what << " " << g.name;
    ASSERT_EQ(g.components, it->components) << g.name;
    for (std::size_t c = 0; c < static_cast<std::size_t>(g.components); ++c)
      ASSERT_TRUE(same_bits(g.value[c], it->value[c])) << what << " " << g.name << "[" << c << "]";
  }
}

/// Every piece of two snapshots, bit for bit (fields and globals matched by name).
inline void expect_same(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.case_name, b.case_name);
  EXPECT_EQ(a.dim, b.dim);
  EXPECT_TRUE(same_bits(a.time, b.time));
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.output_index, b.output_index);
  ASSERT_EQ(a.n, b.n);
  expect_same_doubles(a.r, b.r, "r");
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.gid, b.gid);
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (const Array& f : a.fields) {
    const Array* g = b.find_field(f.name);
    ASSERT_NE(g, nullptr) << f.name;
    EXPECT_EQ(f.components, g->components) << f.name;
    EXPECT_EQ(f.dim_components, g->dim_components) << f.name;
    expect_same_doubles(f.data, g->data, f.name);
  }
  expect_same_globals(a.globals, b.globals, "globals");
  expect_same_globals(a.state, b.state, "state");
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The error message of a reader result, or "" if it succeeded.
template <class T>
std::string error_of(const std::variant<T, Error>& result) {
  const Error* e = std::get_if<Error>(&result);
  return e ? e->message : std::string();
}

/// Runs `script` with /usr/bin/python3; returns exit code, output (stdout + stderr) in `out`.
inline int run_python(const std::string& script_path, std::string& out) {
  const std::string cmd = "/usr/bin/python3 " + script_path + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  char buf[4096];
  for (std::size_t got; (got = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, got);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// True if /usr/bin/python3 can import `module`.
inline bool python_has(const std::string& module) {
  const std::string cmd = "/usr/bin/python3 -c 'import " + module + "' >/dev/null 2>&1";
  return ::access("/usr/bin/python3", X_OK) == 0 && std::system(cmd.c_str()) == 0;
}

}  // namespace nrt::io::test
