// Bad input: each class of mistake gives one exact `CASE.xml:LINE:COL: error: …` and no module.
#include <regex>

#include "import_util.hpp"

namespace naut::test {
namespace {

/// The diagnostics of a failing import (the test fails if it succeeds).
std::string errors_of(const std::string& xml, const std::string& path = "case.xml") {
  ImportResult r = run_import(xml, path);
  EXPECT_FALSE(r.ok) << r.ntl;
  EXPECT_TRUE(r.module.items.empty());
  return r.diagnostics;
}
std::string first_error(const Parts& p) {
  return first_line(errors_of(build(p)));
}

TEST(ImportErrors, MalformedXmlGivesPugixmlsPosition) {
  EXPECT_EQ(errors_of("<simulation>\n  <case>\n  </simulation>\n"),
            "case.xml:3:5: error: malformed XML: start-end tags mismatch\n"
            "    </simulation>\n"
            "      ^\n");
  EXPECT_EQ(first_line(errors_of("<simulation>\n<case><a value=\"1/></case>\n")),
            "case.xml:2:17: error: malformed XML: error parsing element attribute");
  EXPECT_EQ(first_line(errors_of("")),
            "case.xml:1:1: error: malformed XML: no document element found");
}

TEST(ImportErrors, PositionsAreRightAfterAByteOrderMark) {
  Parts p;
  p.constants = "<a value=\"nope\"/>";
  EXPECT_EQ(first_line(errors_of("\xEF\xBB\xBF" + build(p))),
            "case.xml:5:11: error: unknown name `nope`");
  EXPECT_EQ(first_line(errors_of("\xEF\xBB\xBF<simulation>\n<case>\n</simulation>")),
            "case.xml:3:3: error: malformed XML: start-end tags mismatch");
}

TEST(ImportErrors, WrongRootAndUnknownTags) {
  EXPECT_EQ(first_line(errors_of("<?xml version=\"1.0\"?>\n<case/>\n")),
            "case.xml:2:2: error: the top-level element is <case>, expected <simulation>");
  Parts p;
  p.constants = "<a value=\"1\"/>";
  std::string xml = build(p);
  xml.replace(xml.find("<variables>"), 11, "<variable>");
  xml.replace(xml.find("</variables>"), 12, "</variable>");
  EXPECT_EQ(first_line(errors_of(xml)),
            "case.xml:6:2: error: unknown tag <variable> in <workspace> (expected <constants>, "
            "<variables>, <particle_system>, <fields>)");
  EXPECT_EQ(first_line(errors_of("<simulation><function_space/></simulation>")),
            "case.xml:1:14: error: unknown tag <function_space> in <simulation> (expected "
            "<initial_condition>, <case>, <parameter_space>); <function_space> belongs to the 2016 "
            "form, which the importer does not read");
  p = Parts{};
  p.domain += "<minimum value=\"1\"/><size value=\"1\"/>";
  std::string d = errors_of(build(p));
  EXPECT_THAT(d, ::testing::HasSubstr(
                     "case.xml:8:107: error: repeated <minimum> in <domain>: give it once\n"));
  EXPECT_THAT(d, ::testing::HasSubstr(
                     "case.xml:8:127: error: unknown tag <size> in <domain> (expected <minimum>, "
                     "<maximum>, <cell_size>, <boundary>)\n"));
}

TEST(ImportErrors, AttributesAndContent) {
  Parts p;
  p.fields = "<s value=\"0\"/>";
  p.equations = "<e value=\"s=1\" conditon=\"gt(s,0)\"/>";
  EXPECT_EQ(first_error(p), "case.xml:14:2: error: unknown attribute `conditon` on <e>");
  p.equations = "<e valu=\"s=1\"/>";
  EXPECT_EQ(first_error(p), "case.xml:14:2: error: unknown attribute `valu` on <e>");
  p.equations = "<e condition=\"1\"/>";
  EXPECT_EQ(first_error(p), "case.xml:14:2: error: <e> has no `value` attribute");
  p.equations = "<e value=\"s=1\">text</e>";
  EXPECT_EQ(first_error(p), "case.xml:14:2: error: unexpected text inside <e>: `text`");
  p.equations = "<e value=\"s=1\" value=\"s=2\"/>";
  EXPECT_EQ(first_error(p), "case.xml:14:2: error: repeated attribute `value` on <e>");
  p = Parts{};
  p.fields = "<s value=\"0\" symmetric=\"no\"/>";
  EXPECT_EQ(first_error(p), "case.xml:11:33: error: `symmetric` must be true or false, not `no`");
}

TEST(ImportErrors, NumbersWhereNumbersAreRequired) {
  Parts p;
  p.domain =
      "<minimum value=\"abc|0\"/><maximum value=\"1|1\"/><cell_size value=\"0.1\"/>"
      "<boundary value=\"0|0\"/>";
  EXPECT_EQ(first_error(p),
            "case.xml:8:25: error: <minimum> must be a constant number: unknown "
            "name `abc`");
  p = Parts{};
  p.fields = "<f value=\"1\"/>";
  p.grids = "<grid><gid value=\"f\"/><file value=\"x.xyz\"/></grid>";
  EXPECT_EQ(first_error(p),
            "case.xml:9:19: error: <gid> must be a constant number: the field `f` "
            "has no single value");
  p.grids = "<grid><gid value=\"1.5\"/><file value=\"x.xyz\"/></grid>";
  EXPECT_EQ(first_error(p), "case.xml:9:19: error: <gid> must be a whole number");
  p = Parts{};
  p.params =
      "<simulated_time value=\"1\"/><print_interval value=\"1\"/>"
      "<output_format value=\"TEXT\"/>";
  EXPECT_EQ(first_error(p),
            "case.xml:16:94: error: <output_format> must be a constant number: "
            "unknown name `TEXT`");
  p.params =
      "<simulated_time value=\"1\"/><print_interval value=\"1\"/>"
      "<output_format value=\"2\"/>";
  EXPECT_EQ(first_error(p), "case.xml:16:94: error: <output_format> must be ASCII or BINARY");
  p = Parts{};
  p.domain =
      "<minimum value=\"-1|-1\"/><maximum value=\"1|1\"/><cell_size value=\"0.1\"/>"
      "<boundary value=\"0|3\"/>";
  EXPECT_EQ(first_error(p),
            "case.xml:8:96: error: <boundary> values are periodic (0), symmetric "
            "(1) or cutoff (2), not 3");
}

TEST(ImportErrors, OneDimensionalCasesAreRefused) {
  Parts p;
  p.domain =
      "<minimum value=\"-10\"/><maximum value=\"10\"/><cell_size value=\"0.1\"/>"
      "<boundary value=\"0\"/>";
  EXPECT_EQ(first_error(p),
            "case.xml:8:25: error: a 1-dimensional case: the importer translates 2- and "
            "3-dimensional cases only (in the original a 1-D position is a 1×1 tensor, "
            "indistinguishable from a scalar)");
}

TEST(ImportErrors, MissingRequiredEntries) {
  EXPECT_EQ(first_line(errors_of("<simulation><parameter_space/></simulation>")),
            "case.xml:1:2: error: missing <case> in <simulation>");
  Parts p;
  p.domain = "<minimum value=\"-1|-1\"/><maximum value=\"1|1\"/><boundary value=\"0|0\"/>";
  EXPECT_EQ(first_error(p), "case.xml:8:2: error: missing <cell_size> in <domain>");
  p = Parts{};
  p.params = "<print_interval value=\"1\"/>";
  EXPECT_EQ(first_error(p), "case.xml:16:2: error: missing <simulated_time> in <parameter_space>");
  p = Parts{};
  p.grids = "";
  EXPECT_EQ(first_error(p),
            "case.xml:7:2: error: no <grid> in <particle_system>: the case has no particles");
  p.grids = "<grid><gid value=\"0\"/><gpos value=\"0|0\"/><gsize value=\"1|1\"/></grid>";
  EXPECT_EQ(first_error(p), "case.xml:9:2: error: missing <gip_dist> in <grid>");
  std::string xml = build(Parts{});
  xml.replace(xml.find("<domain>"), xml.find("</domain>") + 9 - xml.find("<domain>"), "");
  EXPECT_EQ(first_line(errors_of(xml)),
            "case.xml:7:2: error: missing <domain> in <particle_system>");
}

TEST(ImportErrors, PointFiles) {
  TempDir dir;
  std::string path = (dir.path() / "case.xml").string();
  Parts p;
  p.grids = "<grid><gid value=\"0\"/><file value=\"people.xyz\"/></grid>";
  EXPECT_EQ(first_line(errors_of(build(p), path)),
            path + ":9:36: error: cannot read the point file `people.xyz` (looked for `" +
                (dir.path() / "people.xyz").string() + "`)");
  write_file(dir.path() / "people.xyz", "0 0\n1\n");
  EXPECT_EQ(first_line(errors_of(build(p), path)),
            path +
                ":9:36: error: point file `people.xyz`, line 2: expected at least 2 numbers, "
                "found 1");
  write_file(dir.path() / "people.xyz", "# nothing\n\n");
  EXPECT_EQ(first_line(errors_of(build(p), path)),
            path + ":9:36: error: point file `people.xyz` has no points");
}

TEST(ImportErrors, Equations) {
  Parts p;
  p.constants = "<L value=\"1\"/>";
  p.fields = "<s value=\"0\"/>";
  p.equations = "<e value=\"s+1\"/>";
  EXPECT_EQ(first_error(p), "case.xml:14:11: error: an equation needs exactly one `=` (`LHS=RHS`)");
  p.equations = "<e value=\"s=1=2\"/>";
  EXPECT_EQ(first_error(p), "case.xml:14:14: error: an equation needs exactly one `=` (`LHS=RHS`)");
  p.equations = "<e value=\"L=2\"/>";
  EXPECT_EQ(first_error(p), "case.xml:14:11: error: cannot assign the constant `L`");
  p.equations = "<e value=\"q=2\"/>";
  EXPECT_EQ(first_error(p), "case.xml:14:11: error: unknown symbol `q` on the left of `=`");
  p.equations = "<e value=\"gid=2\"/>";
  EXPECT_EQ(first_error(p), "case.xml:14:11: error: cannot assign the built-in `gid`");
  p.equations = "<e value=\"s=r\"/>";
  EXPECT_EQ(first_error(p),
            "case.xml:14:13: error: cannot assign a vector to `s`, which is a "
            "scalar");
  p.equations = "<e value=\"s=1\" condition=\"gt(s,0)|1\"/>";
  EXPECT_EQ(first_error(p),
            "case.xml:14:34: error: `|` builds a tensor only at the top level of "
            "a value, not in an equation or a condition (use e_i, e_j, e_k or a "
            "constant)");
}

TEST(ImportErrors, DeclarationOrderAndBuiltins) {
  Parts p;
  p.constants = "<a value=\"b\"/><b value=\"1\"/>";
  EXPECT_EQ(first_error(p),
            "case.xml:5:11: error: `b` is used before it is declared (the "
            "original reads <constants>, <variables>, <particle_system>, <fields> "
            "in this order)");
  p.constants = "<a value=\"gid\"/>";
  EXPECT_EQ(first_error(p), "case.xml:5:11: error: `gid` is not available in <constants>");
  p.constants = "<pi value=\"3\"/>";
  EXPECT_EQ(first_error(p),
            "case.xml:5:2: error: `pi` is a built-in name of the original format; "
            "it cannot be declared");
  p.constants = "<a value=\"a+1\"/>";
  EXPECT_EQ(first_error(p),
            "case.xml:5:11: error: `a` is used before it is declared (the "
            "original reads <constants>, <variables>, <particle_system>, <fields> "
            "in this order)");
}

TEST(ImportErrors, EveryErrorIsReportedNotOnlyTheFirst) {
  Parts p;
  p.fields = "<s value=\"0\"/>";
  p.equations = "<a value=\"s=foo(1)\"/><b value=\"s=bar\"/><c value=\"s=sqrt()\"/>";
  ImportResult r = run_import(build(p));
  EXPECT_FALSE(r.ok);
  auto l = lines(r.diagnostics);
  std::vector<std::string> errors;
  for (const auto& x : l)
    if (x.starts_with("case.xml:")) errors.push_back(x);
  EXPECT_EQ(errors, (std::vector<std::string>{
                        "case.xml:14:13: error: unknown function `foo`",
                        "case.xml:14:34: error: unknown name `bar`",
                        "case.xml:14:52: error: `sqrt` takes 1 argument, but 0 are given"}));
}

TEST(ImportErrors, HostileNamesNeverReachTheOutputUnchecked) {
  Parts p;
  p.constants =
      "<class value=\"1\"/><main value=\"2\"/><a-b value=\"3\"/>"
      "<sum value=\"4\"/><t value=\"5\"/><__x value=\"6\"/><e_x value=\"7\"/>"
      "<a_b value=\"8\"/>";
  p.fields = "<x-y value=\"class+main+sum+t+__x+e_x+a_b\"/>";
  p.equations = "<int value=\"x-y=1\"/>";
  ImportResult lhs = run_import(build(p));
  // The original looks the left side up by name, so `x-y=1` assigns the field `x-y`.
  ASSERT_TRUE(lhs.ok) << lhs.diagnostics;
  EXPECT_THAT(lines(lhs.ntl), ::testing::Contains("  int: x_y = 1"));
  p.equations = "<int value=\"a.c=1\"/>";
  p.constants =
      "<class value=\"1\"/><main value=\"2\"/><a-b value=\"3\"/>"
      "<sum value=\"4\"/><t value=\"5\"/><__x value=\"6\"/><e_x value=\"7\"/>"
      "<a_b value=\"8\"/>";
  p.variables = "<a.c value=\"1\"/>";
  ImportResult r = run_import(build(p));
  ASSERT_TRUE(r.ok) << r.diagnostics;
  std::string rep = report_lines(r.report);
  EXPECT_THAT(rep, ::testing::HasSubstr("5: constant `a-b` renamed `a_b`: `a-b` is not a valid "
                                        ".ntl name\n"));
  EXPECT_THAT(rep, ::testing::HasSubstr("5: constant `sum` renamed `sum_`: `sum` is a keyword in "
                                        ".ntl\n"));
  EXPECT_THAT(rep, ::testing::HasSubstr("5: constant `t` renamed `t_`: `t` is the built-in time "
                                        "in .ntl\n"));
  EXPECT_THAT(rep, ::testing::HasSubstr("5: constant `__x` renamed `_x`: names starting with `__` "
                                        "are reserved\n"));
  EXPECT_THAT(rep, ::testing::HasSubstr("5: constant `e_x` renamed `e_x_`: `e_x` is a built-in "
                                        "name in .ntl\n"));
  EXPECT_THAT(rep, ::testing::HasSubstr("5: constant `a_b` renamed `a_b_2`: `a_b` is already "
                                        "taken\n"));
  EXPECT_THAT(rep, ::testing::HasSubstr("6: variable `a.c` renamed `a_c`: `a.c` is not a valid "
                                        ".ntl name\n"));
  EXPECT_THAT(rep, ::testing::HasSubstr("11: field `x-y` renamed `x_y`: `x-y` is not a valid .ntl "
                                        "name\n"));
  EXPECT_THAT(rep, ::testing::Not(::testing::HasSubstr("equation name `int`")));  // fine in .ntl
  std::string b = body(r.ntl);
  EXPECT_THAT(b, ::testing::HasSubstr("const class = 1\nconst main = 2\nconst a_b = 3\n"
                                      "const sum_ = 4\nconst t_ = 5\nconst _x = 6\n"
                                      "const e_x_ = 7\nconst a_b_2 = 8\n"));
  EXPECT_THAT(b, ::testing::HasSubstr("var a_c = 1\n"));
  EXPECT_THAT(b, ::testing::HasSubstr("field x_y : scalar = class + main + sum_ + t_ + _x + e_x_ + "
                                      "a_b_2\n"));
  EXPECT_THAT(b, ::testing::HasSubstr("  int: a_c = 1\n"));
  // Every identifier-like word of the output is a valid identifier: no `-`, `.`-joined user
  // names or `#` anywhere outside comments and module-qualified calls.
  std::regex bad_char("[#\\\\\"']");
  EXPECT_FALSE(std::regex_search(b, bad_char)) << b;
  // Tag names XML itself rejects never get this far.
  EXPECT_EQ(first_line(errors_of("<simulation><case><workspace><constants>\n"
                                 "<#include value=\"1\"/></constants></workspace></case>"
                                 "</simulation>")),
            "case.xml:2:2: error: malformed XML: could not determine tag type");
}

TEST(ImportErrors, NothingFromTheXmlEndsACommentOrAStringEarly) {
  // Nothing from the XML can end a `//` comment of the output early.
  Parts inject;
  inject.variables = "<T value=\"0\"/><!-- a\xE2\x80\xA8step { } \x0c b -->";
  inject.equations = "<time value=\"T=T+&#13;dt\"/>";
  ImportResult ir = run_import(build(inject));
  ASSERT_TRUE(ir.ok) << ir.diagnostics;
  for (const std::string& line : lines(ir.ntl))
    EXPECT_TRUE(line.empty() || line.starts_with("//") ||
                line.find("step {") == std::string::npos || line == "step {")
        << line;
  EXPECT_EQ(ir.ntl.find('\r'), std::string::npos);
  EXPECT_EQ(ir.ntl.find('\x0c'), std::string::npos);
  EXPECT_EQ(ir.ntl.find("\xE2\x80\xA8"), std::string::npos);
  EXPECT_THAT(ir.ntl, ::testing::HasSubstr("// a step { }   b\n"));
  Parts path;
  path.grids = "<grid><gid value=\"0\"/><file value=\"a&#10;b.xyz\"/></grid>";
  EXPECT_EQ(first_error(path), "case.xml:9:36: error: the file name contains a control character");
  Parts hash;
  hash.constants = "<x value=\"#include &lt;cstdlib&gt;\"/>";
  EXPECT_EQ(first_error(hash), "case.xml:5:11: error: unexpected character `#` in an expression");
}

}  // namespace
}  // namespace naut::test
