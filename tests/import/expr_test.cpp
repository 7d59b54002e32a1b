// Expressions of the original syntax → .ntl: precedence, tensor literals, every catalogue
// function (through a field value or an equation of a small 2-D or 3-D case).
#include "import_util.hpp"

namespace naut::test {
namespace {

const std::string fields2d =
    "<s value=\"1\"/><u value=\"0|0\"/><w value=\"1|2\"/><M value=\"1;0|0;1\"/>\n";

/// The printed right-hand side of the single equation `s=EXPR` (or `LHS=EXPR`).
std::string equation(const std::string& rhs, const std::string& lhs = "s") {
  ImportResult r = run_import(
      wrap2d("<k value=\"2\"/>\n", fields2d, "<e value=\"" + lhs + "=" + rhs + "\"/>\n"));
  if (!r.ok) return "ERROR " + first_line(r.diagnostics);
  std::size_t b = r.ntl.find("  e: ");
  return r.ntl.substr(b + 5 + lhs.size() + 3, r.ntl.find('\n', b) - b - 8 - lhs.size());
}

TEST(ImportExpr, PrecedenceFollowsTheOriginal) {
  EXPECT_EQ(equation("1+2*3^2^k"), "1 + 2 * 3 ^ 2 ^ k");
  EXPECT_EQ(equation("(1+2)*3"), "(1 + 2) * 3");
  EXPECT_EQ(equation("-s^2"), "-s ^ 2");
  EXPECT_EQ(equation("(-s)^2"), "(-s) ^ 2");
  EXPECT_EQ(equation("2*-s"), "2 * -s");
  EXPECT_EQ(equation("1-(2-3)"), "1 - (2 - 3)");
  EXPECT_EQ(equation("+s"), "s");
  EXPECT_EQ(equation("s/k/2"), "s / k / 2");
  EXPECT_EQ(equation("1.5e+3+2.E-1+.5"), "1.5e3 + 2.0E-1 + .5");
}

TEST(ImportExpr, ElementWiseOperators) {
  EXPECT_EQ(equation("u:w", "u"), "emul(u, w)");
  EXPECT_EQ(equation("u%w", "u"), "ediv(u, w)");
  EXPECT_EQ(equation("s:k"), "s * k");
  EXPECT_EQ(equation("u%k", "u"), "u / k");
  EXPECT_EQ(equation("M*u", "u"), "M * u");
}

TEST(ImportExpr, TransposedVectorProducts) {
  EXPECT_EQ(equation("transpose(u)*w"), "dot(u, w)");
  EXPECT_EQ(equation("-transpose(u)*w"), "-dot(u, w)");
  EXPECT_EQ(equation("transpose(u+w)*e_i"), "dot(u + w, e_x)");
  EXPECT_EQ(equation("u*transpose(w)", "M"), "outer(u, w)");
  EXPECT_EQ(equation("transpose(transpose(u))", "u"), "u");
  EXPECT_EQ(equation("transpose(M)", "M"), "transpose(M)");
  EXPECT_EQ(equation("transpose(u)*M*w"), "dot(transpose(M) * u, w)");
  EXPECT_EQ(equation("transpose(u)", "u"),
            "ERROR case.xml:21:13: error: a transposed vector has no .ntl equivalent here (only "
            "transpose(a)*b, a*transpose(b) and transpose(transpose(a)) do)");
  EXPECT_EQ(equation("u*w"),
            "ERROR case.xml:21:13: error: `*` is a matrix product: a vector times a vector does "
            "not fit (use `:` for the element-wise product, or transpose(a)*b for the dot "
            "product)");
}

TEST(ImportExpr, ComparisonsAndLogicBecomeOperators) {
  EXPECT_EQ(equation("if(lt(s,1),1,0)"), "if(s < 1, 1, 0)");
  EXPECT_EQ(equation("if(and(gt(s,1),lte(s,2)),1,0)"), "if(s > 1 and s <= 2, 1, 0)");
  EXPECT_EQ(equation("if(or(gte(s,1),eq(s,2)),1,0)"), "if(s >= 1 or s == 2, 1, 0)");
  EXPECT_EQ(equation("if(not(neq(s,1)),1,0)"), "if(not s != 1, 1, 0)");
  EXPECT_EQ(equation("if(xor(lt(s,1),gt(s,2)),1,0)"), "if(s < 1 != (s > 2), 1, 0)");
  // booleans used as numbers, numbers used as booleans
  EXPECT_EQ(equation("gt(s,0)*2"), "if(s > 0, 1, 0) * 2");
  EXPECT_EQ(equation("if(and(s,true),1,0)"), "if(s != 0 and true, 1, 0)");
  EXPECT_EQ(equation("if(1,2,3)"), "if(true, 2, 3)");
  EXPECT_EQ(equation("false+s"), "0 + s");
}

TEST(ImportExpr, ComponentsAndMatrices) {
  EXPECT_EQ(equation("elem(r,0,0)"), "r.x");
  EXPECT_EQ(equation("elem(r,1,0)"), "r.y");
  EXPECT_EQ(equation("elem(u+w,1,0)"), "(u + w).y");
  EXPECT_EQ(equation("elem(M,1,0)"), "elem(M, 1, 0)");
  EXPECT_EQ(equation("elem(transpose(u),0,1)"), "u.y");
  EXPECT_EQ(equation("elem(s,0,0)"), "s");
  EXPECT_EQ(equation("elem(r,2,0)"),
            "ERROR case.xml:21:13: error: elem(vector, 2, 0) is out of range (indices are "
            "0-based)");
  EXPECT_EQ(equation("elem(M,1,k-1)"), "elem(M, 1, 1)");
  EXPECT_EQ(equation("elem(M,k,0)"),
            "ERROR case.xml:21:13: error: elem(matrix, 2, 0) is out of range (indices are "
            "0-based)");
  EXPECT_EQ(equation("determinant(M)+trace(M)"), "det(M) + trace(M)");
  EXPECT_EQ(equation("inverse(M)*identity(2)", "M"), "inverse(M) * identity()");
  EXPECT_EQ(equation("M^2", "M"), "M * M");
  EXPECT_EQ(equation("magnitude(u)+magnitude(s)"), "norm(u) + abs(s)");
  EXPECT_EQ(equation("e_i+e_j", "u"), "e_x + e_y");
  EXPECT_EQ(equation("e.i", "u"), "e_x");
  EXPECT_EQ(equation("e_k", "u"),
            "ERROR case.xml:21:13: error: `e_k` needs 3 dimensions, but the case has 2");
  EXPECT_EQ(equation("identity(3)", "M"),
            "ERROR case.xml:21:22: error: identity(3) does not fit a 2-dimensional case");
}

TEST(ImportExpr, MathFunctions) {
  EXPECT_EQ(equation("abs(s)+sqrt(s)+exp(s)+log(s)"), "abs(s) + sqrt(s) + exp(s) + log(s)");
  EXPECT_EQ(equation("sin(s)+cos(s)+tan(s)+asin(s)+acos(s)+atan(s)"),
            "sin(s) + cos(s) + tan(s) + asin(s) + acos(s) + atan(s)");
  EXPECT_EQ(equation("sinh(s)+cosh(s)+tanh(s)+sgn(s)+floor(s)"),
            "sinh(s) + cosh(s) + tanh(s) + sign(s) + floor(s)");
  EXPECT_EQ(equation("cot(s)+acot(s)+coth(s)"), "1 / tan(s) + atan(1 / s) + 1 / tanh(s)");
  EXPECT_EQ(equation("trunc(s)"), "sign(s) * floor(abs(s))");
  EXPECT_EQ(equation("atan2(s,1)+min(s,1)+max(s,2)+mod(s,3)"),
            "atan2(s, 1) + min(s, 1) + max(s, 2) + mod(s, 3)");
  EXPECT_EQ(equation("rand(0,1)"), "rand(0, 1)");
  EXPECT_EQ(equation("ABS(s)+Sqrt(s)"), "abs(s) + sqrt(s)");  // case-insensitive
}

TEST(ImportExpr, ReductionsAndIntegrators) {
  EXPECT_EQ(equation("fsum(s)+fmean(s)+fmax(s)+fmin(s)"), "sum(s) + mean(s) + max(s) + min(s)");
  EXPECT_EQ(equation("fsum(u)", "u"), "sum(u)");
  EXPECT_EQ(equation("euler(s,1,dt)"), "euler(s, 1, dt)");
  EXPECT_EQ(equation("predictor(s,1,dt)+corrector(s,1,dt)"),
            "predictor(s, 1, dt) + corrector(s, 1, dt)");
  EXPECT_EQ(equation("verlet_r(r,u,w,dt)", "r"), "verlet_r(r, u, w, dt)");
  EXPECT_EQ(equation("verlet_v(u,w,dt)", "u"), "verlet_v(u, w, dt)");
  EXPECT_EQ(equation("fmax(u)"),
            "ERROR case.xml:21:18: error: `fmax` takes a scalar, not a vector");
}

TEST(ImportExpr, InteractionsMapToLibraryModules) {
  EXPECT_EQ(equation("sph.L0(s,1,1,Wp32220,0.1)"), "sph.L0(s, 1, 1, Wp32220, 0.1)");
  EXPECT_EQ(equation("sph_L0(s,1,1,Wp32220,0.1)"), "sph.L0(s, 1, 1, Wp32220, 0.1)");
  EXPECT_EQ(equation("SPH_l0(s,1,1,Wp32220,0.1)"), "sph.L0(s, 1, 1, Wp32220, 0.1)");
  EXPECT_EQ(equation("sph_G00(s,1,1,Wp22220,0.1)", "u"), "sph.G00(s, 1, 1, Wp22220, 0.1)");
  EXPECT_EQ(equation("sph_G00(u,1,1,Wp22220,0.1)", "M"), "sph.G00(u, 1, 1, Wp22220, 0.1)");
  EXPECT_EQ(equation("sph_D11(u,1,1,Wp22220,0.1)"), "sph.D11(u, 1, 1, Wp22220, 0.1)");
  EXPECT_EQ(equation("sph_D(M,1,1,Wp22220,0.1)", "u"), "sph.D(M, 1, 1, Wp22220, 0.1)");
  EXPECT_EQ(equation("sph_L1(s,s,1,1,Wp52220,0.1)"), "sph.L1(s, s, 1, 1, Wp52220, 0.1)");
  EXPECT_EQ(equation("sph_S(s,1,1,4,0.1)"), "sph.S(s, 1, 1, Wp32220, 0.1)");  // index → name
  EXPECT_EQ(equation("neighbors(0.1)"), "sph.neighbors(0.1)");
  EXPECT_EQ(equation("dem.l(u,s,s,s,s,s,s)", "u"), "dem.l2d(u, s, s, s, s, s, s)");
  EXPECT_EQ(equation("dem_a(u,s,s,s,s,s,s)"), "dem.a2d(u, s, s, s, s, s, s)");
  EXPECT_EQ(equation("sfm(u,u,s,s,s,s,s,s,s,s)", "u"), "sfm.sfm(u, u, s, s, s, s, s, s, s, s)");
  EXPECT_EQ(equation("nbody(s,1)", "u"), "gravity.nbody(s, 1)");
  EXPECT_EQ(equation("dvm(s,0.1)", "u"), "dvm.dvm(s, 0.1)");
  EXPECT_EQ(equation("md(1,1,0.1)", "u"), "md.md(1, 1, 0.1)");
  EXPECT_EQ(equation("dvm(s,0.1)", "u").substr(0, 5), "dvm.d");
  EXPECT_EQ(equation("sph_S(s,1,1,s,0.1)"),
            "ERROR case.xml:21:25: error: the kernel argument of `sph_s` must be a kernel name "
            "(Wp22210 … Wp52230, We21010 … We21030) or its index 0–11");
}

TEST(ImportExpr, InteractionsLibImplementsFor2dOnly) {
  Parts p;
  p.domain =
      "<minimum value=\"-1|-1|-1\"/><maximum value=\"1|1|1\"/><cell_size value=\"0.5\"/>"
      "<boundary value=\"0|0|0\"/>";
  p.grids =
      "<grid><gid value=\"0\"/><gpos value=\"0|0|0\"/><gsize value=\"1|1|1\"/>"
      "<gip_dist value=\"0.5\"/></grid>";
  p.fields = "<w value=\"0|0|0\"/>";
  p.equations = "<e value=\"w=dvm(w,0.1)+e.k\"/>";
  ImportResult r = run_import(build(p));
  EXPECT_EQ(first_line(r.diagnostics),
            "case.xml:14:13: error: `dvm` is implemented (lib/dvm.ntl) for 2-dimensional cases "
            "only");
}

TEST(ImportExpr, UseStatementsFollowTheInteractionsUsed) {
  ImportResult r = run_import(wrap2d("", fields2d,
                                     "<a value=\"u=sfm(u,u,s,s,s,s,s,s,s,s)+dvm(s,1)\"/>\n"
                                     "<b value=\"s=sph.L0(s,1,1,Wp32220,0.1)\"/>\n"));
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_NE(body(r.ntl).find("dimensions 2\n\nuse sfm\nuse dvm\nuse sph\n"), std::string::npos)
      << r.ntl;
}

TEST(ImportExpr, TensorLiteralsOnlyAtTheTopLevelOfAValue) {
  ImportResult r = run_import(wrap2d("<c value=\"1|2\"/><m value=\"1;2|3;4\"/>\n",
                                     "<f value=\"if(gt(gid,1.5),2,0)|0\"/>\n", ""));
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_NE(r.ntl.find("const c = [1, 2]\nconst m = [[1, 2], [3, 4]]\n"), std::string::npos);
  EXPECT_NE(r.ntl.find("field f : vector = [if(gid > 1.5, 2, 0), 0]\n"), std::string::npos);
  EXPECT_EQ(equation("1|2", "u"),
            "ERROR case.xml:21:14: error: `|` builds a tensor only at the top level of a value, "
            "not in an equation or a condition (use e_i, e_j, e_k or a constant)");
  ImportResult row = run_import(wrap2d("<c value=\"1;2\"/>\n", "", ""));
  EXPECT_EQ(first_line(row.diagnostics),
            "case.xml:5:11: error: a row vector (`a;b;c`) has no .ntl equivalent: write the "
            "column vector `a|b|c`");
  ImportResult three = run_import(wrap2d("<c value=\"1|2|3\"/>\n", "", ""));
  EXPECT_EQ(first_line(three.diagnostics),
            "case.xml:5:11: error: a 3×1 tensor does not fit a 2-dimensional case (vectors have 2 "
            "components, matrices 2×2)");
  ImportResult ragged = run_import(wrap2d("<c value=\"1;2|3\"/>\n", "", ""));
  EXPECT_EQ(first_line(ragged.diagnostics),
            "case.xml:5:11: error: tensor row 2 has 1 columns, but row 1 has 2");
}

TEST(ImportExpr, UnknownAndUntranslatableFunctions) {
  EXPECT_EQ(equation("foo(s)"), "ERROR case.xml:21:13: error: unknown function `foo`");
  EXPECT_EQ(equation("eigval(M)"), "ERROR case.xml:21:13: error: `eigval` has no .ntl equivalent");
  EXPECT_EQ(equation("int1(s,dt)"),
            "ERROR case.xml:21:13: error: `int1` belongs to the 2016 form, which the importer does "
            "not read");
  EXPECT_EQ(equation("grad(s)"),
            "ERROR case.xml:21:13: error: `grad` was never implemented by the original");
  EXPECT_EQ(equation("nope+1"), "ERROR case.xml:21:13: error: unknown name `nope`");
  EXPECT_EQ(equation("trunc(rand(0,1))"),
            "ERROR case.xml:21:13: error: `trunc` of an expression that calls rand() cannot be "
            "translated");
}

TEST(ImportExpr, ArgumentCountsAreChecked) {
  EXPECT_EQ(equation("euler(s,dt)"),
            "ERROR case.xml:21:13: error: `euler` takes 3 arguments, but 2 are given");
  EXPECT_EQ(equation("sqrt(s,1)"),
            "ERROR case.xml:21:13: error: `sqrt` takes 1 argument, but 2 are given");
  EXPECT_EQ(equation("if(gt(s,1),2)"),
            "ERROR case.xml:21:13: error: `if` takes 3 arguments (condition, then, else), but 2 "
            "are given");
  EXPECT_EQ(equation("sph_L0(s,1,1,Wp32220)"),
            "ERROR case.xml:21:13: error: `sph_L0` takes 5 arguments, but 4 are given");
}

TEST(ImportExpr, DeepInputIsRejectedNotOverflowed) {
  std::string sum = "s", parens = "s", neg = "s", pow = "s";
  for (int k = 0; k < 100000; ++k) sum += "+1";
  for (int k = 0; k < 1000; ++k) parens = "(" + parens + ")", neg = "-" + neg;
  for (int k = 0; k < 5000; ++k) pow += "^s";
  for (const std::string& e : {sum, parens, neg, pow})
    EXPECT_THAT(equation(e), ::testing::HasSubstr("error: expression nested too deeply"))
        << e.substr(0, 20);
  std::string ok = "s";
  for (int k = 0; k < 150; ++k) ok += "+1";
  EXPECT_EQ(equation(ok).substr(0, 9), "s + 1 + 1");
}

TEST(ImportExpr, SyntaxErrorsPointIntoTheValue) {
  EXPECT_EQ(equation("(s+1"), "ERROR case.xml:21:13: error: unbalanced `(`: missing `)`");
  EXPECT_EQ(equation("s+1)"), "ERROR case.xml:21:16: error: unbalanced `)`");
  EXPECT_EQ(equation("s+"),
            "ERROR case.xml:21:15: error: expected an expression at the end of "
            "the value");
  EXPECT_EQ(equation("s 1"), "ERROR case.xml:21:15: error: unexpected `1`: expected an operator");
  EXPECT_EQ(equation("s#1"),
            "ERROR case.xml:21:14: error: unexpected character `#` in an expression");
  EXPECT_EQ(equation("2R"), "ERROR case.xml:21:13: error: malformed number `2R`");
  EXPECT_EQ(equation("1e"),
            "ERROR case.xml:21:13: error: malformed number `1e`: expected "
            "exponent digits");
  EXPECT_EQ(equation("s&lt;1"),
            "ERROR case.xml:21:14: error: unexpected character `<` in an expression");
}

}  // namespace
}  // namespace naut::test
