#include "case_runner.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace naut::schemes {

namespace {

/// The test process's scratch directory, removed at exit (kept when NAUT_KEEP_TMP is set).
struct WorkDir {
  fs::path path;
  WorkDir() : path(fs::temp_directory_path() / ("naut_schemes_" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ~WorkDir() {
    std::error_code ec;
    if (!std::getenv("NAUT_KEEP_TMP")) fs::remove_all(path, ec);
  }
};

fs::path work_dir() {
  static const WorkDir dir;
  return dir.path;
}

/// Reads whitespace-separated tokens one at a time.
class Tokens {
 public:
  explicit Tokens(const std::string& text) : in_(text) {}
  bool next(std::string& t) { return static_cast<bool>(in_ >> t); }
  bool number(double& v) {
    std::string t;
    if (!next(t)) return false;
    char* end = nullptr;
    v = std::strtod(t.c_str(), &end);
    return end && *end == '\0';
  }
  bool integer(long& v) {
    double d = 0;
    if (!number(d)) return false;
    v = static_cast<long>(d);
    return true;
  }
  void skip_line() {
    std::string rest;
    std::getline(in_, rest);
  }

 private:
  std::istringstream in_;
};

/// Reads `FIELD FieldData K` arrays (after the keyword) into `store`.
bool read_field(Tokens& tk, std::map<std::string, std::vector<double>>* globals,
                std::map<std::string, Array>* fields, std::string& error) {
  std::string tag;
  long k = 0;
  if (!tk.next(tag) || !tk.integer(k)) return error = "bad FIELD header", false;
  for (long a = 0; a < k; ++a) {
    std::string name, type;
    long comps = 0, tuples = 0;
    if (!tk.next(name) || !tk.integer(comps) || !tk.integer(tuples) || !tk.next(type))
      return error = "bad FIELD array header", false;
    std::vector<double> values(static_cast<std::size_t>(comps * tuples));
    for (double& v : values)
      if (!tk.number(v)) return error = "bad value in FIELD array '" + name + "'", false;
    if (globals) (*globals)[name] = std::move(values);
    if (fields) (*fields)[name] = Array{static_cast<int>(comps), std::move(values)};
  }
  return true;
}

}  // namespace

double Snapshot::global(const std::string& name, int c) const {
  auto it = globals.find(name);
  if (it == globals.end() || static_cast<int>(it->second.size()) <= c) {
    ADD_FAILURE() << "the output has no global '" << name << "'";
    return 0.0;
  }
  return it->second[static_cast<std::size_t>(c)];
}

const Array& Snapshot::field(const std::string& name) const {
  static const Array empty;
  auto it = fields.find(name);
  if (it == fields.end()) {
    ADD_FAILURE() << "the output has no field '" << name << "'";
    return empty;
  }
  return it->second;
}

Snapshot read_vtk(const fs::path& file, std::string& error) {
  Snapshot s;
  std::ifstream in(file, std::ios::binary);
  if (!in) return error = "cannot open " + file.string(), s;
  std::stringstream buf;
  buf << in.rdbuf();
  Tokens tk(buf.str());
  std::string t;
  bool point_data = false;
  while (error.empty() && tk.next(t)) {
    if (t == "BINARY") return error = file.string() + " is binary (run with --format vtk)", s;
    if (t == "FIELD") {
      read_field(tk, point_data ? nullptr : &s.globals, point_data ? &s.fields : nullptr, error);
    } else if (t == "POINTS") {
      long n = 0;
      std::string type;
      if (!tk.integer(n) || !tk.next(type)) return error = "bad POINTS header", s;
      s.points.resize(static_cast<std::size_t>(3 * n));
      for (double& v : s.points)
        if (!tk.number(v)) return error = "bad POINTS value", s;
    } else if (t == "VERTICES" || t == "CELLS") {
      long n = 0, size = 0;
      tk.integer(n);
      tk.integer(size);
      for (long k = 0; k < size; ++k) tk.next(t);
    } else if (t == "POINT_DATA") {
      long n = 0;
      tk.integer(n);
      point_data = true;
    }
  }
  auto it = s.globals.find("time");
  if (it != s.globals.end() && !it->second.empty()) s.time = it->second[0];
  return s;
}

int shell(const std::string& command, std::string& output) {
  output.clear();
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return -1;
  std::array<char, 4096> chunk{};
  std::size_t n = 0;
  while ((n = std::fread(chunk.data(), 1, chunk.size(), p)) > 0) output.append(chunk.data(), n);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string compile_case(const std::string& name) {
  static std::map<std::string, std::string> built;
  if (auto it = built.find(name); it != built.end()) return it->second;
  const fs::path source = fs::path(SCHEME_CASES) / (name + ".ntl");
  const fs::path exe = work_dir() / name;
  std::string log;
  if (!fs::exists(NAUTC)) {
    ADD_FAILURE() << "nautc not found at " << NAUTC << " (build the nautc target first)";
    return built[name] = "";
  }
  const std::string cmd = std::string(NAUTC) + " " + source.string() + " -o " + exe.string();
  const int rc = shell(cmd, log);
  if (rc != 0 || !fs::exists(exe)) {
    ADD_FAILURE() << "compiling " << source << " failed (exit " << rc << "):\n$ " << cmd << "\n"
                  << log;
    return built[name] = "";
  }
  return built[name] = exe.string();
}

CaseRun run_case(const std::string& name, const std::string& args) {
  CaseRun run;
  const std::string exe = compile_case(name);
  if (exe.empty()) return run;
  static int serial = 0;
  const fs::path out = work_dir() / (name + "_out" + std::to_string(++serial));
  fs::remove_all(out);
  const std::string cmd = exe + " --out " + out.string() + " --format vtk --quiet " + args;
  const int rc = shell(cmd, run.log);
  if (rc != 0) {
    ADD_FAILURE() << "running " << name << " failed (exit " << rc << "):\n$ " << cmd << "\n"
                  << run.log;
    return run;
  }
  std::vector<std::pair<long, fs::path>> files;
  const std::regex step(R"(step_(\d+)\.vtk)");
  if (fs::exists(out))
    for (const auto& e : fs::directory_iterator(out)) {
      std::smatch m;
      const std::string f = e.path().filename().string();
      if (std::regex_match(f, m, step)) files.emplace_back(std::stol(m[1]), e.path());
    }
  std::sort(files.begin(), files.end());
  for (auto& f : files) run.outputs.push_back(f.second);
  if (run.outputs.empty()) {
    ADD_FAILURE() << name << " wrote no step_*.vtk into " << out << ":\n" << run.log;
    return run;
  }
  run.ok = true;
  return run;
}

Snapshot CaseRun::at(std::size_t k) const {
  if (k >= outputs.size()) {
    ADD_FAILURE() << "no output " << k << " (there are " << outputs.size() << ")";
    return {};
  }
  std::string error;
  Snapshot s = read_vtk(outputs[k], error);
  if (!error.empty()) ADD_FAILURE() << "reading " << outputs[k] << ": " << error;
  return s;
}

Snapshot CaseRun::last() const {
  return outputs.empty() ? at(0) : at(outputs.size() - 1);
}

}  // namespace naut::schemes
