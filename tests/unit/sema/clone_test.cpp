#include <gtest/gtest.h>

#include "ast/clone.hpp"

namespace naut::ast {

TEST(Clone, CopiesNodesRangesAndAnnotations) {
  SourceRange r{1, 2, 3, 2, 9};
  Call call;
  call.callee = "f";
  call.kind = CallKind::function;
  call.target = 4;
  call.args.push_back(make_expr(NameRef{"v", 7}, r));
  call.expansion = make_expr(
      Binary{BinaryOp::mul, make_expr(NumberLit{2, "2"}, r), make_expr(NameRef{"v", 7}, r)}, r);
  auto e = make_expr(std::move(call), r);
  e->type = Type::vector(3, Locality::per_particle);
  ExprPtr c = clone(*e);
  ASSERT_NE(c.get(), e.get());
  EXPECT_EQ(c->range.col, 3u);
  EXPECT_EQ(c->type, e->type);
  auto& cc = std::get<Call>(c->node);
  EXPECT_EQ(cc.callee, "f");
  EXPECT_EQ(cc.target, 4);
  ASSERT_EQ(cc.args.size(), 1u);
  EXPECT_EQ(std::get<NameRef>(cc.args[0]->node).symbol, 7);
  ASSERT_TRUE(cc.expansion);
  EXPECT_NE(cc.expansion.get(), std::get<Call>(e->node).expansion.get());
  EXPECT_EQ(std::get<NumberLit>(std::get<Binary>(cc.expansion->node).lhs->node).spelling, "2");
  // The copy is deep: changing it leaves the original alone.
  std::get<NameRef>(cc.args[0]->node).name.assign(1, 'w');
  EXPECT_EQ(std::get<NameRef>(std::get<Call>(e->node).args[0]->node).name, "v");
  EXPECT_EQ(clone(ExprPtr{}), nullptr);
}

TEST(Clone, CopiesEveryNodeKind) {
  SourceRange r{1, 1, 1, 1, 2};
  VectorLit v;
  v.elems.push_back(make_expr(Unary{UnaryOp::neg, make_expr(BoolLit{true}, r)}, r));
  v.elems.push_back(make_expr(PairRef{"m", Side::j, 3}, r));
  v.elems.push_back(make_expr(Member{make_expr(NameRef{"a"}, r), "x", r}, r));
  v.elems.push_back(
      make_expr(Conditional{make_expr(BoolLit{false}, r), make_expr(NumberLit{1, ""}, r),
                            make_expr(NumberLit{2, ""}, r)},
                r));
  auto e = make_expr(std::move(v), r);
  ExprPtr c = clone(*e);
  const auto& elems = std::get<VectorLit>(c->node).elems;
  ASSERT_EQ(elems.size(), 4u);
  EXPECT_TRUE(std::get<BoolLit>(std::get<Unary>(elems[0]->node).operand->node).value);
  EXPECT_EQ(std::get<PairRef>(elems[1]->node).side, Side::j);
  EXPECT_EQ(std::get<Member>(elems[2]->node).member, "x");
  EXPECT_EQ(std::get<NumberLit>(std::get<Conditional>(elems[3]->node).else_expr->node).value, 2);
}

}  // namespace naut::ast
