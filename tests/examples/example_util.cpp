#include "example_util.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>

namespace naut::examples {

namespace {
const std::string work_root = EXAMPLES_WORK;
}  // namespace

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

Result shell(const fs::path& dir, const std::string& command) {
  const std::string full = "cd " + quote(dir.string()) + " && (" + command + ") 2>&1";
  Result r;
  FILE* pipe = popen(full.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) r.out += buffer;
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path fresh_copy(const std::string& name, const std::string& work_name) {
  const fs::path dir = fs::path(work_root) / work_name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(fs::path(EXAMPLES_DIR) / name)) {
    // the sources and input points, not outputs a user may have left in the folder
    if (e.is_regular_file()) fs::copy(e.path(), dir / e.path().filename());
  }
  return dir;
}

Result nautc(const fs::path& dir, const std::string& args) {
  const std::string cache = (fs::path(work_root) / "cache").string();
  return shell(dir, "XDG_CACHE_HOME=" + quote(cache) + " " + quote(NAUTC_PATH) + " " + args);
}

bool compile(const fs::path& dir, const std::string& ntl, const std::string& exe,
             const std::string& flags) {
  const Result r = nautc(dir, quote(ntl) + " -o " + quote(exe) + " " + flags);
  EXPECT_EQ(r.code, 0) << "nautc " << ntl << " failed:\n" << r.out;
  return r.code == 0;
}

std::optional<Summary> parse_summary(const std::string& output) {
  static const std::regex line(
      R"((\d+) particles, (\d+) steps, ([-+0-9.eE]+) s simulated in ([-+0-9.eE]+) s wall)");
  std::smatch m;
  std::optional<Summary> found;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), line);
       it != std::sregex_iterator(); ++it) {
    m = *it;
    found = Summary{std::stol(m[1]), std::stol(m[2]), std::stod(m[3]), std::stod(m[4])};
  }
  return found;
}

std::vector<fs::path> outputs(const fs::path& out_dir) {
  std::vector<fs::path> v;
  if (fs::is_directory(out_dir))
    for (const auto& e : fs::directory_iterator(out_dir))
      if (e.path().extension() == ".vtk") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  EXPECT_FALSE(v.empty()) << "no output in " << out_dir;
  return v;
}

nrt::io::Snapshot read(const fs::path& file) {
  auto got = nrt::io::read_snapshot(file.string());
  if (auto* e = std::get_if<nrt::io::Error>(&got)) {
    ADD_FAILURE() << e->message;
    return {};
  }
  return std::get<nrt::io::Snapshot>(std::move(got));
}

double global(const nrt::io::Snapshot& s, const std::string& name) {
  const nrt::io::Global* g = s.find_global(name);
  EXPECT_NE(g, nullptr) << "no global " << name << " in the output";
  return g ? g->value[0] : std::nan("");
}

const nrt::io::Array* field(const nrt::io::Snapshot& s, const std::string& name) {
  const nrt::io::Array* a = s.find_field(name);
  EXPECT_NE(a, nullptr) << "no field " << name << " in the output";
  return a;
}

}  // namespace naut::examples
