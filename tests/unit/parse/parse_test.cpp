// Parser unit tests: every statement, every AST node kind, their ranges.
#include <gtest/gtest.h>

#include "parse_helpers.hpp"

namespace naut::test {
namespace {

using namespace ast;

std::string expr_of(const std::string& e) {
  auto p = parse("const x = " + e + "\n");
  EXPECT_EQ(p->errors(), "") << e;
  if (p->module.items.empty()) return "<none>";
  return dump(item<GlobalDecl>(*p, 0).items.at(0).value);
}

TEST(Parse, DocumentCaseParsesCleanly) {
  auto p = parse(doc_case(), "cases/particle_damper.ntl");
  EXPECT_EQ(p->errors(), "");
  EXPECT_EQ(p->module.items.size(), 14u);
  EXPECT_EQ(p->module.name, "particle_damper");
  EXPECT_EQ(p->module.file, p->file);
}

TEST(Parse, DimensionsUseSeed) {
  auto p = parse("dimensions 2\nuse dem\nseed 42\n");
  ASSERT_EQ(p->errors(), "");
  ASSERT_EQ(p->module.items.size(), 3u);
  EXPECT_EQ(item<Dimensions>(*p, 0).value, 2);
  EXPECT_EQ(where(p->module.items[0].range), "1:1-1:13");
  EXPECT_EQ(item<Use>(*p, 1).module.name, "dem");
  EXPECT_EQ(where(item<Use>(*p, 1).module.range), "2:5-2:8");
  EXPECT_EQ(dump(item<Seed>(*p, 2).value), "42");
  EXPECT_EQ(where(p->module.items[2].range), "3:1-3:8");
}

TEST(Parse, Globals) {
  auto p = parse("const R = 0.004\nparam mu = 0.1\nvar dt = 5e-4, A = 0, V = -1\n");
  ASSERT_EQ(p->errors(), "");
  const auto& c = item<GlobalDecl>(*p, 0);
  EXPECT_EQ(c.kind, GlobalKind::const_);
  ASSERT_EQ(c.items.size(), 1u);
  EXPECT_EQ(c.items[0].name.name, "R");
  EXPECT_EQ(where(c.items[0].name.range), "1:7-1:8");
  EXPECT_EQ(as<NumberLit>(c.items[0].value).spelling, "0.004");
  EXPECT_EQ(item<GlobalDecl>(*p, 1).kind, GlobalKind::param);
  const auto& v = item<GlobalDecl>(*p, 2);
  EXPECT_EQ(v.kind, GlobalKind::var);
  ASSERT_EQ(v.items.size(), 3u);
  EXPECT_EQ(v.items[1].name.name, "A");
  EXPECT_EQ(dump(v.items[2].value), "(neg 1)");
  EXPECT_EQ(where(p->module.items[2].range), "3:1-3:29");
}

TEST(Parse, Fields) {
  auto p = parse(
      "field a : vector = 0\nfield m = 1\nfield n : vector = r antisymmetric\n"
      "field M : matrix = [[1, 0], [0, 1]]\nfield s : scalar = id\n");
  ASSERT_EQ(p->errors(), "");
  const auto& a = item<FieldDecl>(*p, 0);
  EXPECT_EQ(a.name.name, "a");
  EXPECT_EQ(a.shape, Shape::vector);
  EXPECT_FALSE(a.antisymmetric);
  EXPECT_FALSE(item<FieldDecl>(*p, 1).shape.has_value());
  EXPECT_TRUE(item<FieldDecl>(*p, 2).antisymmetric);
  EXPECT_EQ(item<FieldDecl>(*p, 3).shape, Shape::matrix);
  EXPECT_EQ(dump(item<FieldDecl>(*p, 3).init), "[[1 0] [0 1]]");
  EXPECT_EQ(item<FieldDecl>(*p, 4).shape, Shape::scalar);
}

TEST(Parse, Domain) {
  auto p = parse(
      "domain {\n  cell = 0.01\n  min = [-1, -1]\n  max = [1, 1]\n"
      "  boundary = [periodic, cutoff]\n}\ndomain { cell = 1  boundary = symmetric }\n");
  ASSERT_EQ(p->errors(), "");
  const auto& d = item<DomainDecl>(*p, 0);
  ASSERT_EQ(d.entries.size(), 4u);
  EXPECT_EQ(d.entries[0].key.name, "cell");
  EXPECT_EQ(where(d.entries[0].key.range), "2:3-2:7");
  EXPECT_EQ(dump(d.entries[1].value), "[(neg 1) (neg 1)]");
  EXPECT_EQ(dump(d.entries[3].value), "[periodic cutoff]");
  EXPECT_TRUE(std::holds_alternative<NameRef>(as<VectorLit>(d.entries[3].value).elems[0]->node));
  EXPECT_EQ(where(p->module.items[0].range), "1:1-6:2");
  const auto& one_line = item<DomainDecl>(*p, 1);
  ASSERT_EQ(one_line.entries.size(), 2u);
  EXPECT_EQ(dump(one_line.entries[1].value), "symmetric");
  EXPECT_TRUE(std::holds_alternative<NameRef>(one_line.entries[1].value->node));
}

TEST(Parse, Particles) {
  auto p = parse(
      "particles w = lattice(origin = [0, 0], size = [1, 1], spacing = 0.1) gid = 2\n"
      "particles f = file(\"pts/a \\\"b\\\" \\\\c.xyz\")\n"
      "particles s = snapshot(\"out/step_000010.vtk\")\n");
  ASSERT_EQ(p->errors(), "");
  const auto& w = item<ParticlesDecl>(*p, 0);
  EXPECT_EQ(w.name.name, "w");
  EXPECT_EQ(w.source, SetSource::lattice);
  ASSERT_EQ(w.args.size(), 3u);
  EXPECT_EQ(w.args[0].name.name, "origin");
  EXPECT_EQ(w.args[2].name.name, "spacing");
  EXPECT_EQ(where(w.args[1].name.range), "1:40-1:44");
  EXPECT_EQ(dump(w.gid), "2");
  const auto& f = item<ParticlesDecl>(*p, 1);
  EXPECT_EQ(f.source, SetSource::file);
  EXPECT_EQ(f.path, "pts/a \"b\" \\c.xyz");
  EXPECT_EQ(where(f.path_range), "2:20-2:41");
  EXPECT_EQ(f.gid, nullptr);
  EXPECT_TRUE(f.args.empty());
  const auto& s = item<ParticlesDecl>(*p, 2);
  EXPECT_EQ(s.source, SetSource::snapshot);
  EXPECT_EQ(s.path, "out/step_000010.vtk");
}

TEST(Parse, Fn) {
  auto p = parse("fn lerp(a, b, s) = a + (b - a) * s\nfn one() = 1\n");
  ASSERT_EQ(p->errors(), "");
  const auto& f = item<FnDecl>(*p, 0);
  EXPECT_EQ(f.name.name, "lerp");
  ASSERT_EQ(f.params.size(), 3u);
  EXPECT_EQ(f.params[2].name, "s");
  EXPECT_EQ(where(f.params[1].range), "1:12-1:13");
  EXPECT_EQ(dump(f.body), "(+ a (* (- b a) s))");
  EXPECT_TRUE(item<FnDecl>(*p, 1).params.empty());
}

TEST(Parse, Pair) {
  auto p = parse(
      "pair sfm(v, R, A) : vector within cell {\n"
      "  let overlap = R[i] + R[j] - d_ij\n"
      "  sum A[i] * overlap * n_ij\n"
      "} plus (v0 - v) / tau\n"
      "pair g(m) : scalar within all including self { sum m[j] }\n"
      "pair h(R) : matrix within R[i] + R[j] {\n  sum outer(r_ij, r_ij)\n}\n");
  ASSERT_EQ(p->errors(), "");
  const auto& s = item<PairDecl>(*p, 0);
  EXPECT_EQ(s.name.name, "sfm");
  ASSERT_EQ(s.params.size(), 3u);
  EXPECT_EQ(s.result, Shape::vector);
  EXPECT_EQ(where(s.result_range), "1:21-1:27");
  EXPECT_EQ(s.within_kind, WithinKind::cell);
  EXPECT_EQ(s.within, nullptr);
  EXPECT_FALSE(s.including_self);
  ASSERT_EQ(s.lets.size(), 1u);
  EXPECT_EQ(s.lets[0].name.name, "overlap");
  EXPECT_EQ(where(s.lets[0].range), "2:3-2:35");
  EXPECT_EQ(dump(s.lets[0].value), "(- (+ R[i] R[j]) d_ij)");
  EXPECT_EQ(dump(s.sum), "(* (* A[i] overlap) n_ij)");
  EXPECT_EQ(dump(s.plus), "(/ (- v0 v) tau)");
  EXPECT_EQ(where(p->module.items[0].range), "1:1-4:22");
  const auto& g = item<PairDecl>(*p, 1);
  EXPECT_EQ(g.within_kind, WithinKind::all);
  EXPECT_TRUE(g.including_self);
  EXPECT_EQ(g.plus, nullptr);
  const auto& h = item<PairDecl>(*p, 2);
  EXPECT_EQ(h.result, Shape::matrix);
  EXPECT_EQ(h.within_kind, WithinKind::expr);
  EXPECT_EQ(dump(h.within), "(+ R[i] R[j])");
}

TEST(Parse, StepEquations) {
  auto p = parse(
      "step {\n"
      "  contact: a = dem.hertz(v, R) / mass\n"
      "  v = euler(v, a, dt) where gid == 1; r = euler(r, v, dt)\n"
      "  dt = 0.5 * dt\n"
      "}\n");
  ASSERT_EQ(p->errors(), "");
  const auto& s = item<StepDecl>(*p, 0);
  ASSERT_EQ(s.equations.size(), 4u);
  const Equation& e = s.equations[0];
  ASSERT_TRUE(e.name.has_value());
  EXPECT_EQ(e.name->name, "contact");
  EXPECT_EQ(where(e.name->range), "2:3-2:10");
  EXPECT_EQ(e.lhs.name, "a");
  EXPECT_EQ(where(e.lhs.range), "2:12-2:13");
  EXPECT_EQ(dump(e.rhs), "(/ (call dem.hertz v R) mass)");
  EXPECT_EQ(e.where, nullptr);
  EXPECT_EQ(where(e.range), "2:3-2:38");
  EXPECT_FALSE(s.equations[1].name.has_value());
  EXPECT_EQ(dump(s.equations[1].where), "(== gid 1)");
  EXPECT_EQ(where(s.equations[1].range), "3:3-3:37");
  EXPECT_EQ(s.equations[2].lhs.name, "r");
  EXPECT_EQ(s.equations[3].lhs.name, "dt");
  EXPECT_EQ(where(p->module.items[0].range), "1:1-5:2");
}

TEST(Parse, EmptyBlocksAndBlankLines) {
  auto p = parse("\n\nstep {\n\n}\ndomain {}\n\n\n");
  ASSERT_EQ(p->errors(), "");
  ASSERT_EQ(p->module.items.size(), 2u);
  EXPECT_TRUE(item<StepDecl>(*p, 0).equations.empty());
  EXPECT_TRUE(item<DomainDecl>(*p, 1).entries.empty());
}

TEST(Parse, BracesAndPlusMayStartTheNextLine) {
  auto p = parse(
      "step\n{\n  a = 1\n}\npair f(a) : scalar within cell\n\n{\n  sum a[j]\n}\n"
      "  plus a\ndomain\n{ cell = 1 }\n");
  ASSERT_EQ(p->errors(), "");
  ASSERT_EQ(p->module.items.size(), 3u);
  EXPECT_EQ(item<StepDecl>(*p, 0).equations.size(), 1u);
  EXPECT_EQ(dump(item<PairDecl>(*p, 1).plus), "a");
  EXPECT_EQ(where(p->module.items[1].range), "5:1-10:9");
}

TEST(Parse, RunAndOutput) {
  auto p = parse(
      "run until t >= 1\nrun for 100 steps\noutput every 10*dt as vtk_binary fields a, v\n"
      "output every 0.1\noutput every 1 fields rho\noutput every 1 as none\n");
  ASSERT_EQ(p->errors(), "");
  EXPECT_EQ(item<RunDecl>(*p, 0).kind, RunKind::until_time);
  EXPECT_EQ(dump(item<RunDecl>(*p, 0).value), "1");
  EXPECT_EQ(item<RunDecl>(*p, 1).kind, RunKind::steps);
  EXPECT_EQ(dump(item<RunDecl>(*p, 1).value), "100");
  const auto& o = item<OutputDecl>(*p, 2);
  EXPECT_EQ(dump(o.every), "(* 10 dt)");
  ASSERT_TRUE(o.format.has_value());
  EXPECT_EQ(o.format->name, "vtk_binary");
  EXPECT_EQ(where(o.format->range), "3:23-3:33");
  ASSERT_EQ(o.fields.size(), 2u);
  EXPECT_EQ(o.fields[1].name, "v");
  EXPECT_EQ(where(o.fields[1].range), "3:44-3:45");
  EXPECT_FALSE(item<OutputDecl>(*p, 3).format.has_value());
  EXPECT_TRUE(item<OutputDecl>(*p, 3).fields.empty());
  EXPECT_EQ(item<OutputDecl>(*p, 4).fields.size(), 1u);
  EXPECT_EQ(item<OutputDecl>(*p, 5).format->name, "none");
}

TEST(Parse, Precedence) {
  EXPECT_EQ(expr_of("1 + 2 * 3"), "(+ 1 (* 2 3))");
  EXPECT_EQ(expr_of("a - b - c"), "(- (- a b) c)");
  EXPECT_EQ(expr_of("a / b * c"), "(* (/ a b) c)");
  EXPECT_EQ(expr_of("-x^2"), "(neg (^ x 2))");
  EXPECT_EQ(expr_of("a^b^c"), "(^ a (^ b c))");
  EXPECT_EQ(expr_of("2^-3"), "(^ 2 (neg 3))");
  EXPECT_EQ(expr_of("-a * b"), "(* (neg a) b)");
  EXPECT_EQ(expr_of("- - a"), "(neg (neg a))");
  EXPECT_EQ(expr_of("a + 1 < b * 2"), "(< (+ a 1) (* b 2))");
  EXPECT_EQ(expr_of("not a < b and c"), "(and (not (< a b)) c)");
  EXPECT_EQ(expr_of("a or b and c"), "(or a (and b c))");
  EXPECT_EQ(expr_of("a and b or c and d"), "(or (and a b) (and c d))");
  EXPECT_EQ(expr_of("a ? b : c ? d : e"), "(? a b (? c d e))");
  EXPECT_EQ(expr_of("a or b ? 1 : 2"), "(? (or a b) 1 2)");
  EXPECT_EQ(expr_of("x < 1 ? y + 1 : z"), "(? (< x 1) (+ y 1) z)");
  EXPECT_EQ(expr_of("a <= b == c"), "(== (<= a b) c)");
  EXPECT_EQ(expr_of("a >= b != c > d"), "(> (!= (>= a b) c) d)");
  EXPECT_EQ(expr_of("(1 + 2) * 3"), "(* (+ 1 2) 3)");
  EXPECT_EQ(expr_of("-v.x^2"), "(neg (^ (. v x) 2))");
  EXPECT_EQ(expr_of("not not true"), "(not (not true))");
}

TEST(Parse, Postfix) {
  EXPECT_EQ(expr_of("dem.hertz(v, om)"), "(call dem.hertz v om)");
  EXPECT_EQ(expr_of("dem.E0"), "(. dem E0)");
  EXPECT_EQ(expr_of("v.x"), "(. v x)");
  EXPECT_EQ(expr_of("a.b.c"), "(. (. a b) c)");
  EXPECT_EQ(expr_of("normalize(v).y"), "(. (call normalize v) y)");
  EXPECT_EQ(expr_of("(a + b).x"), "(. (+ a b) x)");
  EXPECT_EQ(expr_of("identity()"), "(call identity)");
  EXPECT_EQ(expr_of("sum(a * m)"), "(call sum (* a m))");
  EXPECT_EQ(expr_of("max(a, b)"), "(call max a b)");
  EXPECT_EQ(expr_of("R[i] + R[j]"), "(+ R[i] R[j])");
  EXPECT_EQ(expr_of("v[j].x"), "(. v[j] x)");
  EXPECT_EQ(expr_of("[[a, b], [c, d]]"), "[[a b] [c d]]");
  EXPECT_EQ(expr_of("if(c, a, b)"), "(call if c a b)");
}

TEST(Parse, IAndJAreNamesOutsideSubscripts) {
  EXPECT_EQ(expr_of("i + j"), "(+ i j)");
  auto p = parse("const i = 1\nfield j = i\n");
  EXPECT_EQ(p->errors(), "");
  EXPECT_EQ(item<GlobalDecl>(*p, 0).items[0].name.name, "i");
}

TEST(Parse, NumbersKeepSpelling) {
  auto p = parse("var a = 12, b = 1.5, c = .5, d = 1e-3, e = 2.06E6, f = 1., g = 0.1\n");
  ASSERT_EQ(p->errors(), "");
  const auto& g = item<GlobalDecl>(*p, 0);
  const char* spelled[] = {"12", "1.5", ".5", "1e-3", "2.06E6", "1.", "0.1"};
  const double values[] = {12, 1.5, 0.5, 1e-3, 2.06e6, 1, 0.1};
  ASSERT_EQ(g.items.size(), 7u);
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(as<NumberLit>(g.items[k].value).spelling, spelled[k]);
    EXPECT_EQ(as<NumberLit>(g.items[k].value).value, values[k]);
  }
}

TEST(Parse, Booleans) {
  EXPECT_EQ(expr_of("true and false"), "(and true false)");
  auto p = parse("const b = true\n");
  EXPECT_TRUE(as<BoolLit>(item<GlobalDecl>(*p, 0).items[0].value).value);
}

TEST(Parse, NewlinesInsideBracketsAndSemicolons) {
  auto p = parse(
      "const v = [1,\n  2,\n\n  3]\nconst w = f(a,\n  b) + (c\n  - d); const z = 1\n"
      "particles p = lattice(\n  origin = [0, 0],\n  size = [1, 1],\n  spacing = 0.1\n)\n");
  ASSERT_EQ(p->errors(), "");
  ASSERT_EQ(p->module.items.size(), 4u);
  EXPECT_EQ(dump(item<GlobalDecl>(*p, 0).items[0].value), "[1 2 3]");
  EXPECT_EQ(where(p->module.items[0].range), "1:1-4:5");
  EXPECT_EQ(dump(item<GlobalDecl>(*p, 1).items[0].value), "(+ (call f a b) (- c d))");
  EXPECT_EQ(item<GlobalDecl>(*p, 2).items[0].name.name, "z");
  EXPECT_EQ(item<ParticlesDecl>(*p, 3).args.size(), 3u);
}

TEST(Parse, BlockComments) {
  auto p = parse("const a = /* one */ 1 /* two\nlines */ + 2\n/* alone */\nconst b = 3\n");
  ASSERT_EQ(p->errors(), "");
  ASSERT_EQ(p->module.items.size(), 2u);
  EXPECT_EQ(dump(item<GlobalDecl>(*p, 0).items[0].value), "(+ 1 2)");
  EXPECT_EQ(dump(item<GlobalDecl>(*p, 1).items[0].value), "3");
}

TEST(Parse, CommentsAttachToItemsAndEquations) {
  auto p = parse(
      "// header\n//\n//  indented\n\nconst a = 1 // trailing, not kept\n"
      "// about b\nconst b = f(\n  // inside, not kept\n  1)\n"
      "step {\n  // first\n  x = 1\n  y = 2 // trailing\n\n  // third\n  z = 3\n  // "
      "dangling\n}\n");
  ASSERT_EQ(p->errors(), "");
  ASSERT_EQ(p->module.items.size(), 3u);
  EXPECT_EQ(p->module.items[0].comments, (std::vector<std::string>{"header", "", " indented"}));
  EXPECT_EQ(p->module.items[1].comments, (std::vector<std::string>{"about b"}));
  EXPECT_TRUE(p->module.items[2].comments.empty());
  const auto& s = item<StepDecl>(*p, 2);
  EXPECT_EQ(s.equations[0].comments, (std::vector<std::string>{"first"}));
  EXPECT_TRUE(s.equations[1].comments.empty());
  EXPECT_EQ(s.equations[2].comments, (std::vector<std::string>{"third"}));
}

TEST(Parse, CrLfLineEnds) {
  auto p = parse("dimensions 2\r\n// c\r\nconst a = 1\r\nstep {\r\n  a = 2\r\n}\r\n");
  ASSERT_EQ(p->errors(), "");
  ASSERT_EQ(p->module.items.size(), 3u);
  EXPECT_EQ(p->module.items[1].comments, (std::vector<std::string>{"c"}));
  EXPECT_EQ(where(p->module.items[1].range), "3:1-3:12");
}

// Every expression node kind with its range.
TEST(Parse, ExpressionRanges) {
  auto p = parse(
      "pair q(X) : scalar within cell {\n"
      "  sum -X[j] + (a ? dem.f(b, 2.5) : [true, c.x]) * 3\n"
      "}\n");
  ASSERT_EQ(p->errors(), "");
  const ExprPtr& sum = item<PairDecl>(*p, 0).sum;
  EXPECT_EQ(where(sum->range), "2:7-2:52");
  const auto& add = as<Binary>(sum);
  EXPECT_EQ(add.op, BinaryOp::add);
  const auto& neg = as<Unary>(add.lhs);
  EXPECT_EQ(where(add.lhs->range), "2:7-2:12");
  EXPECT_EQ(as<PairRef>(neg.operand).side, Side::j);
  EXPECT_EQ(where(neg.operand->range), "2:8-2:12");
  const auto& mul = as<Binary>(add.rhs);
  EXPECT_EQ(where(add.rhs->range), "2:15-2:52");
  EXPECT_EQ(where(mul.lhs->range), "2:15-2:48");  // the parentheses are included
  const auto& cond = as<Conditional>(mul.lhs);
  EXPECT_EQ(where(cond.cond->range), "2:16-2:17");
  EXPECT_EQ(as<NameRef>(cond.cond).name, "a");
  const auto& call = as<Call>(cond.then_expr);
  EXPECT_EQ(call.callee, "dem.f");
  EXPECT_EQ(where(call.callee_range), "2:20-2:25");
  EXPECT_EQ(where(cond.then_expr->range), "2:20-2:33");
  EXPECT_EQ(where(call.args[1]->range), "2:29-2:32");
  EXPECT_EQ(as<NumberLit>(call.args[1]).spelling, "2.5");
  const auto& vec = as<VectorLit>(cond.else_expr);
  EXPECT_EQ(where(cond.else_expr->range), "2:36-2:47");
  EXPECT_EQ(where(vec.elems[0]->range), "2:37-2:41");
  EXPECT_TRUE(as<BoolLit>(vec.elems[0]).value);
  const auto& mem = as<Member>(vec.elems[1]);
  EXPECT_EQ(where(vec.elems[1]->range), "2:43-2:46");
  EXPECT_EQ(where(mem.member_range), "2:45-2:46");
  EXPECT_EQ(where(mem.base->range), "2:43-2:44");
  EXPECT_EQ(where(mul.rhs->range), "2:51-2:52");
}

TEST(Parse, MultiLineExpressionRange) {
  auto p = parse("const a = max(1,\n    2)\n");
  ASSERT_EQ(p->errors(), "");
  EXPECT_EQ(where(item<GlobalDecl>(*p, 0).items[0].value->range), "1:11-2:7");
}

TEST(Parse, KeywordsAreNotNames) {
  auto p = parse("const steps = 1\n");
  EXPECT_EQ(p->errors(),
            "t.ntl:1:7: error: expected a name after 'const'\n"
            "  const steps = 1\n"
            "        ^~~~~\n");
}

TEST(Parse, EmptyAndCommentOnlyFiles) {
  EXPECT_TRUE(parse("")->module.items.empty());
  auto p = parse("// nothing\n/* here */\n\n");
  EXPECT_EQ(p->errors(), "");
  EXPECT_TRUE(p->module.items.empty());
}

TEST(Parse, UnknownFileIdIsAnError) {
  SourceManager sm;
  Diagnostics d(sm);
  auto m = parse_module(7, d);
  EXPECT_TRUE(d.has_errors());
  EXPECT_TRUE(m.items.empty());
}

}  // namespace
}  // namespace naut::test
