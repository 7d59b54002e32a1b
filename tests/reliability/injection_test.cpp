// Injection: identifiers shaped like C++ keywords, macros or runtime symbols, and file names with
// quotes, backslashes, `#include`, `*/` and `??/` in them, from .ntl and from XML, cannot change
// the generated C++: the case compiles, runs, writes its fields under the names the user gave,
// and opens exactly the file named (relative to the case file, whatever the working directory).
#include <gmock/gmock.h>

#include "rely_util.hpp"

namespace naut::rely {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Names a C++ emitter could trip on: keywords, macros, std names, main, runtime symbols.
const std::vector<std::string> hostile_names = {
    "int",  "class",  "return",  "namespace", "template", "operator", "this",  "delete",
    "auto", "static", "main",    "std",       "nrt",      "NULL",     "errno", "printf",
    "M_PI", "EOF",    "assert",  "state",     "n",        "s",        "x",     "f_x",
    "omp",  "define", "include", "case_",     "_Z3foo",   "D",        "ok_",   "Vec"};

/// A 2-D case with a field for each hostile name (each writes its index + 1), reading the points
/// from `file_literal` (the string as written in .ntl, escapes included).
std::string hostile_case(const std::string& file_literal) {
  std::string s =
      "dimensions 2\nvar dt = 0.1\n\ndomain {\n  cell = 1\n  min = [0, 0]\n  max = [4, 4]\n"
      "  boundary = periodic\n}\n\nparticles p = file(\"" +
      file_literal + "\")\n\n";
  for (const auto& n : hostile_names) s += "field " + n + " = 0\n";
  s += "\nstep {\n";
  for (std::size_t k = 0; k < hostile_names.size(); ++k)
    s += "  " + hostile_names[k] + " = " + std::to_string(k + 1) + "\n";
  s += "}\n\nrun for 2 steps\noutput every 0.1\n";
  return s;
}

TEST(Injection, HostileNamesAndFileNamesCannotChangeTheGeneratedCode) {
  const fs::path d = workdir("injection_ntl");
  // The file name on disk: a quote, a backslash, a #include line part, a comment closer and a
  // trigraph, in a sub-directory of the case's; in .ntl the quote and the backslash are escaped.
  const std::string on_disk = "we\"ird\\ #include <cstdlib> */ \?\?/name.xyz";
  const std::string literal = "we\\\"ird\\\\ #include <cstdlib> */ \?\?/name.xyz";
  fs::create_directories((d / "case" / on_disk).parent_path());
  write(d / "case" / on_disk, "0.5 0.5\n1.5 1.5\n2.5 3.5\n");
  write(d / "case" / "hostile.ntl", hostile_case(literal));
  const Result check = nautc(d, {"check", "case/hostile.ntl"});
  ASSERT_EQ(check.code, 0) << check.err;
  // The generated C++: the file name is one string literal, no name became a directive.
  ASSERT_EQ(nautc(d, {"case/hostile.ntl", "--emit-cpp", "hostile.cpp"}).code, 0);
  const std::string cpp = slurp(d / "hostile.cpp");
  std::istringstream lines(cpp);
  for (std::string line; std::getline(lines, line);) {
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos || line[first] != '#') continue;
    EXPECT_THAT(line, Not(HasSubstr("cstdlib> */"))) << "a directive from the file name";
    EXPECT_THAT(line, Not(HasSubstr("define"))) << line;
  }
  // Build and run from another working directory: the point file is found beside the case.
  const Result build = nautc(d, {"case/hostile.ntl", "-o", "hostile", "--no-native", "--opt", "1"});
  ASSERT_EQ(build.code, 0) << build.err;
  fs::create_directories(d / "elsewhere");
  const Result r = run(d / "elsewhere", (d / "hostile").string(), {"--quiet", "--out", "o"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto files = vtk_outputs(d / "elsewhere" / "o");
  ASSERT_FALSE(files.empty());
  const auto s = load(files.back());
  EXPECT_EQ(s.n, 3u);
  for (std::size_t k = 0; k < hostile_names.size(); ++k) {
    const nrt::io::Array* a = s.find_field(hostile_names[k]);
    ASSERT_NE(a, nullptr) << hostile_names[k];
    for (double v : a->data) EXPECT_EQ(v, double(k + 1)) << hostile_names[k];
  }
}

TEST(Injection, NewlinesAndBadEscapesAreRejectedControlBytesEscaped) {
  const fs::path d = workdir("injection_reject");
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"newline", "a\n#include <x>.xyz"},
      {"bad escape", "a\\n.xyz"},
  };
  for (const auto& [name, literal] : rows) {
    SCOPED_TRACE(name);
    write(d / "bad.ntl", hostile_case(literal));
    const Result r = nautc(d, {"bad.ntl", "-o", "bad", "--no-native"});
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr("bad.ntl:11:"));
    EXPECT_FALSE(fs::exists(d / "bad"));
  }
  // Other control bytes are legal in file names; they reach the C++ as escapes, never raw.
  write(d / "ctl.ntl", hostile_case("a\001b\033\177.xyz"));
  ASSERT_EQ(nautc(d, {"ctl.ntl", "--emit-cpp", "ctl.cpp"}).code, 0);
  const std::string cpp = slurp(d / "ctl.cpp");
  EXPECT_NE(cpp.find("add_points(\"a\\001b\\033\\177.xyz\""), std::string::npos);
  EXPECT_EQ(cpp.find('\x01'), std::string::npos);
  EXPECT_EQ(cpp.find('\x1b'), std::string::npos);
  // Reserved and keyword names are diagnosed, not passed through.
  for (const char* name : {"__x", "step", "sum", "1a", "dim", "time", "output_index"}) {
    SCOPED_TRACE(name);
    write(d / "bad.ntl", hostile_case("p.xyz") + "field " + name + " = 1\n");
    const Result r = nautc(d, {"check", "bad.ntl"});
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr("bad.ntl:"));
  }
}

TEST(Injection, HostileXmlNamesAndFileNamesImportToACaseThatBuilds) {
  const fs::path d = workdir("injection_xml");
  fs::create_directories(d / "in");
  write(d / "in" / "p\"q'r #x.xyz", "0.1 0.1\n0.2 0.3\n");
  // Names that are C++ keywords, .ntl keywords and runtime symbols; an XML comment closer and
  // quotes in the file name (XML escapes them as &quot;).
  std::string fields, eqs;
  for (const std::string n : {"int", "class", "step", "sum", "main", "nrt", "dt2", "field"}) {
    fields += "<" + n + " value=\"0\"/>\n";
    eqs += "<" + n + " value=\"" + n + "=1\"/>\n";  // equations named like the fields
  }
  const std::string xml =
      "<simulation>\n<case>\n<workspace>\n<constants>\n</constants>\n<variables>\n</variables>\n"
      "<particle_system>\n<domain>\n<minimum value=\"-1|-1\"/> <maximum value=\"1|1\"/>\n"
      "<cell_size value=\"0.1\"/> <boundary value=\"periodic|periodic\"/>\n</domain>\n"
      "<grid><gid value=\"0\"/><file value=\"p&quot;q'r #x.xyz\"/></grid>\n</particle_system>\n"
      "<fields>\n" +
      fields + "</fields>\n</workspace>\n<equations>\n" + eqs +
      "</equations>\n</case>\n<parameter_space>\n<simulated_time value=\"0.2\"/>\n"
      "<print_interval value=\"0.1\"/>\n<output_format value=\"ASCII\"/>\n</parameter_space>\n"
      "</simulation>\n";
  write(d / "in" / "h.xml", xml);
  const Result imp = nautc(d, {"import", "in/h.xml", "-o", "in/h.ntl"});
  ASSERT_EQ(imp.code, 0) << imp.err;
  const Result build = nautc(d, {"in/h.ntl", "-o", "h", "--no-native", "--opt", "1"});
  ASSERT_EQ(build.code, 0) << build.err << slurp(d / "in" / "h.ntl");
  const Result r = run(d, (d / "h").string(), {"--quiet", "--out", "o", "--max-steps", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto files = vtk_outputs(d / "o");
  ASSERT_FALSE(files.empty());
  const auto s = load(files.back());
  EXPECT_EQ(s.n, 2u);
  for (const char* name : {"int", "class", "main", "nrt", "step_", "sum_", "field_"}) {
    const nrt::io::Array* a = s.find_field(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->data[0], 1.0) << name;
  }
}

}  // namespace
}  // namespace naut::rely
