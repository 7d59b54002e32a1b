// The printer on hand-built ASTs (as the XML importer makes them: empty number spellings, no
// ranges): conventional text, minimal parentheses, exact numbers.
#include <gtest/gtest.h>

#include <random>

#include "../parse/parse_helpers.hpp"

namespace naut::test {
namespace {

using namespace ast;

ExprPtr n(double v) {
  return make_expr(NumberLit{v, ""}, {});
}
ExprPtr id(const std::string& s) {
  return make_expr(NameRef{s, -1}, {});
}
ExprPtr bin(BinaryOp op, ExprPtr a, ExprPtr b) {
  return make_expr(Binary{op, std::move(a), std::move(b)}, {});
}
ExprPtr neg(ExprPtr a) {
  return make_expr(Unary{UnaryOp::neg, std::move(a)}, {});
}
ExprPtr not_(ExprPtr a) {
  return make_expr(Unary{UnaryOp::not_, std::move(a)}, {});
}
ExprPtr cond(ExprPtr c, ExprPtr a, ExprPtr b) {
  return make_expr(Conditional{std::move(c), std::move(a), std::move(b)}, {});
}
ExprPtr call(const std::string& f, std::vector<ExprPtr> args) {
  Call c;
  c.callee = f;
  c.args = std::move(args);
  return make_expr(std::move(c), {});
}
ExprPtr member(ExprPtr base, const std::string& m) {
  return make_expr(Member{std::move(base), m, {}}, {});
}
template <class... E>
ExprPtr vec(E... e) {
  VectorLit v;
  (v.elems.push_back(std::move(e)), ...);
  return make_expr(std::move(v), {});
}
std::vector<ExprPtr> args(ExprPtr a, ExprPtr b) {
  std::vector<ExprPtr> out;
  out.push_back(std::move(a));
  out.push_back(std::move(b));
  return out;
}

using B = BinaryOp;

TEST(Printer, NumbersWithoutSpellingRoundTripExactly) {
  EXPECT_EQ(print_expr(*n(3)), "3");
  EXPECT_EQ(print_expr(*n(0.1)), "0.1");
  EXPECT_EQ(print_expr(*n(1e-7)), "1e-07");
  EXPECT_EQ(print_expr(*n(1e20)), "1e+20");
  EXPECT_EQ(print_expr(*n(2.06e6)), "2060000");
  EXPECT_EQ(print_expr(*n(1.0 / 3)), "0.3333333333333333");
  EXPECT_EQ(print_expr(*n(-2.5)), "-2.5");
  std::mt19937_64 rng(5);
  for (int k = 0; k < 2000; ++k) {
    double v = std::ldexp(static_cast<double>(rng() >> 11), static_cast<int>(rng() % 200) - 150);
    auto p = parse("const x = " + print_expr(*n(v)) + "\n");
    ASSERT_EQ(p->errors(), "");
    const auto& lit = as<NumberLit>(item<GlobalDecl>(*p, 0).items[0].value);
    ASSERT_EQ(lit.value, v) << lit.spelling;
  }
}

TEST(Printer, SpellingWins) {
  EXPECT_EQ(print_expr(*make_expr(NumberLit{0.001, "1e-3"}, {})), "1e-3");
}

TEST(Printer, MinimalParentheses) {
  EXPECT_EQ(print_expr(*bin(B::sub, id("a"), bin(B::sub, id("b"), id("c")))), "a - (b - c)");
  EXPECT_EQ(print_expr(*bin(B::sub, bin(B::sub, id("a"), id("b")), id("c"))), "a - b - c");
  EXPECT_EQ(print_expr(*bin(B::mul, bin(B::add, id("a"), id("b")), id("c"))), "(a + b) * c");
  EXPECT_EQ(print_expr(*bin(B::add, id("a"), bin(B::mul, id("b"), id("c")))), "a + b * c");
  EXPECT_EQ(print_expr(*bin(B::pow, bin(B::pow, id("a"), id("b")), id("c"))), "(a ^ b) ^ c");
  EXPECT_EQ(print_expr(*bin(B::pow, id("a"), bin(B::pow, id("b"), id("c")))), "a ^ b ^ c");
  EXPECT_EQ(print_expr(*neg(bin(B::pow, id("x"), n(2)))), "-x ^ 2");
  EXPECT_EQ(print_expr(*bin(B::pow, neg(id("x")), n(2))), "(-x) ^ 2");
  EXPECT_EQ(print_expr(*bin(B::pow, n(-2), n(2))), "(-2) ^ 2");
  EXPECT_EQ(print_expr(*bin(B::pow, n(2), neg(id("x")))), "2 ^ -x");
  EXPECT_EQ(print_expr(*bin(B::mul, neg(id("a")), id("b"))), "-a * b");
  EXPECT_EQ(print_expr(*neg(bin(B::mul, id("a"), id("b")))), "-(a * b)");
  EXPECT_EQ(print_expr(*neg(neg(id("a")))), "- -a");
  EXPECT_EQ(print_expr(*neg(n(-1))), "- -1");
  EXPECT_EQ(print_expr(*bin(B::eq, bin(B::add, id("a"), not_(id("b"))), id("c"))),
            "a + (not b) == c");
  EXPECT_EQ(print_expr(*bin(B::and_, not_(id("a")), id("b"))), "not a and b");
  EXPECT_EQ(print_expr(*not_(bin(B::and_, id("a"), id("b")))), "not (a and b)");
  EXPECT_EQ(print_expr(*not_(bin(B::lt, id("a"), id("b")))), "not a < b");
  EXPECT_EQ(print_expr(*bin(B::or_, id("a"), bin(B::and_, id("b"), id("c")))), "a or b and c");
  EXPECT_EQ(print_expr(*bin(B::and_, bin(B::or_, id("a"), id("b")), id("c"))), "(a or b) and c");
  EXPECT_EQ(print_expr(*cond(id("a"), id("b"), cond(id("c"), id("d"), id("e")))),
            "a ? b : c ? d : e");
  EXPECT_EQ(print_expr(*cond(cond(id("a"), id("b"), id("c")), id("d"), id("e"))),
            "(a ? b : c) ? d : e");
  EXPECT_EQ(print_expr(*bin(B::add, cond(id("a"), id("b"), id("c")), n(1))), "(a ? b : c) + 1");
  EXPECT_EQ(print_expr(*member(bin(B::add, id("a"), id("b")), "x")), "(a + b).x");
  EXPECT_EQ(print_expr(*member(neg(id("v")), "x")), "(-v).x");
  EXPECT_EQ(print_expr(*member(n(1), "x")), "(1).x");
}

TEST(Printer, PostfixAndLiterals) {
  EXPECT_EQ(print_expr(*call("dem.hertz", args(id("v"), bin(B::mul, n(2), id("R"))))),
            "dem.hertz(v, 2 * R)");
  EXPECT_EQ(print_expr(*call("identity", {})), "identity()");
  EXPECT_EQ(print_expr(*vec(vec(n(1), n(0)), vec(n(0), n(1)))), "[[1, 0], [0, 1]]");
  EXPECT_EQ(print_expr(*make_expr(PairRef{"R", Side::j, -1}, {})), "R[j]");
  EXPECT_EQ(print_expr(*make_expr(BoolLit{false}, {})), "false");
  EXPECT_EQ(print_expr(*member(id("v"), "y")), "v.y");
}

// Random expression trees print as text that parses back to the same tree.
ExprPtr random_expr(std::mt19937& rng, int depth) {
  int pick = static_cast<int>(rng() % (depth > 0 ? 12 : 4));
  switch (pick) {
    case 0:
      return n(static_cast<double>(rng() % 1000) / 8 - (rng() % 4 == 0 ? 100 : 0));
    case 1:
      return id(std::string(1, static_cast<char>('a' + rng() % 5)));
    case 2:
      return make_expr(BoolLit{rng() % 2 == 0}, {});
    case 3:
      return make_expr(PairRef{"X", rng() % 2 ? Side::i : Side::j, -1}, {});
    case 4:
      return neg(random_expr(rng, depth - 1));
    case 5:
      return not_(random_expr(rng, depth - 1));
    case 6:
      return cond(random_expr(rng, depth - 1), random_expr(rng, depth - 1),
                  random_expr(rng, depth - 1));
    case 7:
      return call("f", args(random_expr(rng, depth - 1), random_expr(rng, depth - 1)));
    case 8:
      return member(random_expr(rng, depth - 1), "x");
    case 9:
      return vec(random_expr(rng, depth - 1), random_expr(rng, depth - 1));
    default:
      return bin(static_cast<BinaryOp>(rng() % 13), random_expr(rng, depth - 1),
                 random_expr(rng, depth - 1));
  }
}

// A negative literal reads back as the negation of a positive one.
void negate_literals(Expr& e) {
  if (auto* lit = std::get_if<NumberLit>(&e.node); lit && lit->value < 0) {
    e.node = Unary{UnaryOp::neg, n(-lit->value)};
    return;
  }
  std::visit(
      [](auto& node) {
        using T = std::decay_t<decltype(node)>;
        if constexpr (std::is_same_v<T, Unary>) negate_literals(*node.operand);
        if constexpr (std::is_same_v<T, Member>) negate_literals(*node.base);
        if constexpr (std::is_same_v<T, Binary>) {
          negate_literals(*node.lhs);
          negate_literals(*node.rhs);
        }
        if constexpr (std::is_same_v<T, Conditional>) {
          negate_literals(*node.cond);
          negate_literals(*node.then_expr);
          negate_literals(*node.else_expr);
        }
        if constexpr (std::is_same_v<T, Call>)
          for (auto& a : node.args) negate_literals(*a);
        if constexpr (std::is_same_v<T, VectorLit>)
          for (auto& a : node.elems) negate_literals(*a);
      },
      e.node);
}

TEST(Printer, RandomTreesReadBackUnchanged) {
  std::mt19937 rng(2024);
  for (int k = 0; k < 3000; ++k) {
    ExprPtr e = random_expr(rng, 5);
    std::string text = print_expr(*e);
    auto p = parse("const x = " + text + "\n");
    ASSERT_EQ(p->errors(), "") << text;
    const ExprPtr& back = item<GlobalDecl>(*p, 0).items[0].value;
    ASSERT_EQ(print_expr(*back), text) << dump(e);
    negate_literals(*e);
    ASSERT_EQ(dump(back), dump(e)) << text;
  }
}

TEST(Printer, WholeModule) {
  auto p = parse(doc_case());
  ASSERT_EQ(p->errors(), "");
  EXPECT_EQ(print_module(p->module),
            "// particle_damper.ntl\n"
            "dimensions 3\n"
            "\n"
            "use dem\n"
            "\n"
            "const R = 0.004\n"
            "const mass = 7850 * 4 / 3 * R ^ 3 * pi\n"
            "\n"
            "param mu = 0.1  // ./case --set mu=0.2 overrides it\n"
            "\n"
            "var dt = 5e-4, A = 0  // globals that may change during the run\n"
            "\n"
            "domain {\n"
            "  cell = 0.01\n"
            "  min = [-0.05, -0.05, -0.05]\n"
            "  max = [0.05, 0.05, 0.05]\n"
            "  boundary = symmetric  // or one per axis: [periodic, symmetric, cutoff]\n"
            "}\n"
            "\n"
            "particles spheres = lattice(origin = [-9 * R, -9 * R, -0.05], size = [18 * R, 18 * R, "
            "14 * R], spacing = 2 * R)\n"
            "\n"
            "field a : vector = 0\n"
            "field v : vector = [rand(-0.2, 0.2), rand(-0.2, 0.2), rand(-0.2, 0.2)]\n"
            "\n"
            "pair sfm(v, p0, v0, m, R, A, B, k, c, tau) : vector within cell {\n"
            "  let overlap = R[i] + R[j] - d_ij\n"
            "  sum -(A[i] * exp(overlap / B[i]) + k * max(overlap, 0) - (c[i] + c[j]) / 2) * "
            "n_ij / m[i]\n"
            "} plus (v0 * normalize(p0 - r) - v) / tau\n"
            "\n"
            "step {\n"
            "  contact: a = dem.hertz(v, om, R, mass, E, nu, mu) / mass\n"
            "  A = -dot(sum(a * mass), e_z) / M\n"
            "  v = euler(v, a, dt)\n"
            "  r = euler(r, v, dt)\n"
            "}\n"
            "\n"
            "run until t >= 1\n"
            "\n"
            "output every 10 * dt as vtk fields a, v\n");
}

TEST(Printer, ImporterStyleModule) {
  Module m;
  auto add = [&](ItemNode node, std::vector<std::string> comments = {}) {
    Item it;
    it.node = std::move(node);
    it.comments = std::move(comments);
    m.items.push_back(std::move(it));
  };
  add(Dimensions{2}, {"converted from case.xml", "line two\nline three"});
  GlobalDecl g;
  g.kind = GlobalKind::const_;
  Binding h;
  h.name.name = "h";
  h.value = n(0.025);
  g.items.push_back(std::move(h));
  add(std::move(g));
  ParticlesDecl pd;
  pd.name = {"p", {}};
  pd.source = SetSource::file;
  pd.path = "a \"b\".xyz";
  pd.gid = n(1);
  add(std::move(pd));
  StepDecl s;
  Equation e;
  e.name = Ident{"eq1", {}};
  e.lhs = {"v", {}};
  e.rhs = bin(B::add, id("v"), n(1e-3));
  e.where = bin(B::eq, id("gid"), n(1));
  e.comments = {"velocity"};
  s.equations.push_back(std::move(e));
  add(std::move(s));
  RunDecl r;
  r.kind = RunKind::steps;
  r.value = n(100);
  add(std::move(r));
  std::string text = print_module(m);
  EXPECT_EQ(text,
            "// converted from case.xml\n"
            "// line two\n"
            "// line three\n"
            "dimensions 2\n"
            "\n"
            "const h = 0.025\n"
            "\n"
            "particles p = file(\"a \\\"b\\\".xyz\") gid = 1\n"
            "\n"
            "step {\n"
            "  // velocity\n"
            "  eq1: v = v + 0.001 where gid == 1\n"
            "}\n"
            "\n"
            "run for 100 steps\n");
  auto p = parse(text);
  EXPECT_EQ(p->errors(), "");
  EXPECT_EQ(print_module(p->module), text);
  EXPECT_EQ(item<ParticlesDecl>(*p, 2).path, "a \"b\".xyz");
}

}  // namespace
}  // namespace naut::test
