#include "sema_test_util.hpp"

#include <atomic>
#include <cassert>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "parse/parse.hpp"

namespace naut::test {

std::vector<std::string> Analysis::messages(Severity s) const {
  std::vector<std::string> out;
  for (const auto& d : diags->all())
    if (d.severity == s) out.push_back(d.message);
  return out;
}

const ast::Symbol& Analysis::symbol(const std::string& name) const {
  const int k = program.find(name);
  assert(k >= 0 && "test: no such symbol");
  return program.symbols[static_cast<std::size_t>(k)];
}

const ast::Expr& Analysis::rhs(std::size_t k) const { return *program.step->equations.at(k).rhs; }

std::unique_ptr<Analysis> analyze_text(
    const std::string& text, const std::vector<std::pair<std::string, std::string>>& modules) {
  static std::atomic<int> counter{0};
  auto a = std::make_unique<Analysis>();
  a->diags = std::make_unique<Diagnostics>(a->sources);
  SemaOptions opts;
  if (!modules.empty()) {
    auto dir = std::filesystem::temp_directory_path() /
               ("naut_sema_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(dir);
    for (const auto& [name, body] : modules) std::ofstream(dir / (name + ".ntl")) << body;
    opts.case_dir = dir.string();
  }
  const auto file = a->sources.add("case.ntl", text);
  a->program.modules.push_back(parse_module(file, *a->diags));
  a->program.modules.back().name = "case";
  a->ok = analyze(a->program, a->sources, *a->diags, opts);
  if (!opts.case_dir.empty()) std::filesystem::remove_all(opts.case_dir);
  return a;
}

std::string case_2d(const std::string& body) {
  return "dimensions 2\n"
         "domain {\n  cell = 0.1\n  min = [0, 0]\n  max = [1, 1]\n  boundary = periodic\n}\n"
         "particles p = lattice(origin = [0, 0], size = [1, 1], spacing = 0.1)\n"
         "run until t >= 1\n" +
         body;
}

std::string case_3d(const std::string& body) {
  return "dimensions 3\n"
         "domain {\n  cell = 0.1\n  min = [0, 0, 0]\n  max = [1, 1, 1]\n  boundary = periodic\n}\n"
         "particles p = lattice(origin = [0, 0, 0], size = [1, 1, 1], spacing = 0.1)\n"
         "run until t >= 1\n" +
         body;
}

bool has(const std::vector<std::string>& haystack, const std::string& needle) {
  for (const auto& h : haystack)
    if (h.find(needle) != std::string::npos) return true;
  return false;
}

}  // namespace naut::test
