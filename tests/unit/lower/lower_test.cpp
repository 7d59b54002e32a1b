#include <gtest/gtest.h>

#include "builder.hpp"
#include "lower/lower.hpp"

namespace naut {
namespace {

using ast::Side;
using lower::LoopKind;
using test::ProgramBuilder;
using B = ProgramBuilder;

struct Lowered {
  SourceManager sm;
  Diagnostics diags{sm};
  lower::LoopProgram lp;
};

std::unique_ptr<Lowered> lower_it(ProgramBuilder& b, bool fusion = true) {
  auto l = std::make_unique<Lowered>();
  LowerOptions o;
  o.fusion = fusion;
  l->lp = lower_program(b.done(), l->diags, o);
  return l;
}

/// "L(cells: rho, p) R G" style summary of the stages, for readable expectations.
std::string shape_of(const lower::LoopProgram& lp) {
  std::string s;
  for (const auto& st : lp.stages) {
    if (!s.empty()) s += " ";
    if (const auto* l = std::get_if<lower::Loop>(&st)) {
      s += l->kind == LoopKind::plain ? "plain(" : l->kind == LoopKind::cells ? "cells(" : "all(";
      s += std::to_string(l->sums.size()) + ":";
      for (std::size_t k = 0; k < l->body.size(); ++k)
        s += (k ? "," : "") + lp.program->symbols[l->body[k].symbol].name +
             (l->body[k].buffered ? "*" : "");
      s += ")";
    } else if (std::holds_alternative<lower::Reduce>(st)) {
      s += "reduce";
    } else if (const auto* g = std::get_if<lower::GlobalSet>(&st)) {
      s += "set(" + lp.program->symbols[g->assign.symbol].name + ")";
    } else {
      s += "rebuild";
    }
  }
  return s;
}

const lower::Loop& loop_at(const lower::LoopProgram& lp, std::size_t k) {
  return std::get<lower::Loop>(lp.stages.at(k));
}

TEST(Lower, IndependentParticleEquationsShareOneLoop) {
  B b;
  b.field("a");
  b.field("c");
  b.eq("a", B::add(b.name("a"), B::num(1)));
  b.eq("c", B::mul(b.name("a"), b.name("c")));  // reads the new a at i: fine in one loop
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "plain(0:a,c)");
  EXPECT_FALSE(l->diags.has_errors());
}

TEST(Lower, NoFusionGivesOneLoopPerEquation) {
  B b;
  b.field("a");
  b.field("c");
  b.field("m");
  b.eq("a", b.pair(b.at("m", Side::j)));
  b.eq("c", b.pair(b.at("m", Side::j)));
  auto l = lower_it(b, false);
  EXPECT_EQ(shape_of(l->lp), "cells(1:a) cells(1:c)");
}

TEST(Lower, NoFusionSplitsTheSumsOfOneEquation) {
  B b;
  b.field("a");
  b.field("m");
  b.eq("a", B::add(b.pair(b.at("m", Side::j)), b.pair(b.at("a", Side::j))));
  auto fused = lower_it(b);
  EXPECT_EQ(shape_of(fused->lp), "cells(2:a*)");
  B c;
  c.field("a");
  c.field("m");
  c.eq("a", B::add(c.pair(c.at("m", Side::j)), c.pair(c.at("a", Side::j))));
  auto split = lower_it(c, false);
  EXPECT_EQ(shape_of(split->lp), "cells(1:) cells(1:a)");
  // The first pass stores its sum; the equation's own pass reads a at j and so buffers it.
  EXPECT_TRUE(loop_at(split->lp, 0).sums[0].stored);
  EXPECT_TRUE(loop_at(split->lp, 1).body[0].buffered == false);
}

TEST(Lower, IndependentPairSumsShareOnePass) {
  B b;
  b.field("rho");
  b.field("q");
  b.field("m");
  b.field("p");
  b.eq("rho", b.pair(b.at("m", Side::j)));
  b.eq("q", b.pair(b.at("p", Side::j)));
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "cells(2:rho,q)");
  const auto& loop = loop_at(l->lp, 0);
  // r is read at j by every pair pass; m and p need their ghosts refreshed.
  std::vector<int> want = {b.p.find("m"), b.p.find("p")};
  EXPECT_EQ(loop.refresh, want);
}

TEST(Lower, PairSumReadingAnEarlierResultStartsANewPass) {
  B b;
  b.field("rho");
  b.field("p");
  b.field("a");
  b.field("m");
  b.eq("rho", b.pair(b.at("m", Side::j)));
  b.eq("p", B::mul(b.name("rho"), B::num(2)));  // plain, joins the pass tail
  b.eq("a", b.pair(b.at("p", Side::j)));        // reads p at j: a new pass
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "cells(1:rho,p) cells(1:a)");
  // p was written after the first pass: its ghosts are refreshed before the second.
  const auto& second = loop_at(l->lp, 1);
  EXPECT_EQ(second.refresh, std::vector<int>{b.p.find("p")});
}

TEST(Lower, EquationWritingWhatThePassReadsAtJIsNotFusedIntoIt) {
  B b;
  b.field("a", Shape::vector);
  b.field("v", Shape::vector);
  b.eq("a", b.pair(b.at("v", Side::j)));
  b.eq("v", B::add(b.name("v"), B::mul(b.name("a"), b.name("dt"))));
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "cells(1:a) plain(0:v)");
}

TEST(Lower, OwnLhsReadAtJIsBuffered) {
  B b;
  b.field("c");
  b.field("v");
  b.eq("c", B::add(b.name("c"), b.pair(b.at("c", Side::j))));  // c = c + L(c)
  b.eq("v", B::add(b.name("v"), b.name("c")));                 // in place
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "cells(1:c*,v)");
  EXPECT_TRUE(loop_at(l->lp, 0).body[0].buffered);
  EXPECT_FALSE(loop_at(l->lp, 0).body[1].buffered);
}

TEST(Lower, PlainSelfUpdateIsInPlace) {
  B b;
  b.field("v", Shape::vector);
  b.field("acc", Shape::vector);
  b.eq("v", B::add(b.name("v"), B::mul(b.name("acc"), b.name("dt"))));
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "plain(0:v)");
}

TEST(Lower, WritingPositionEndsTheLoopAndMarksARebuild) {
  B b;
  b.field("a", Shape::vector);
  b.field("v", Shape::vector);
  b.field("m");
  b.eq("a", b.pair(b.at("m", Side::j)));
  b.eq("v", B::add(b.name("v"), b.name("a")));
  // fused before the r write? v is not read at j by the first pass, so v joins it.
  b.eq("r", B::add(b.name("r"), B::mul(b.name("v"), b.name("dt"))));
  b.eq("m", B::mul(b.name("m"), B::num(1)));  // after r: a new loop, sees confined r
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "cells(1:a,v) plain(0:r) rebuild plain(0:m)");
  EXPECT_TRUE(l->lp.writes_r);
  EXPECT_TRUE(l->lp.has_pairs);
}

TEST(Lower, RebuildInvalidatesEveryGhost) {
  B b;
  b.field("a");
  b.field("c");
  b.field("m");
  b.eq("a", b.pair(b.at("m", Side::j)));
  b.eq("r", B::add(b.name("r"), b.name("r")));
  b.eq("c", b.pair(b.at("m", Side::j)));
  auto l = lower_it(b);
  ASSERT_EQ(shape_of(l->lp), "cells(1:a) plain(0:r) rebuild cells(1:c)");
  EXPECT_EQ(loop_at(l->lp, 3).refresh, std::vector<int>{b.p.find("m")});
}

TEST(Lower, BuiltinsAreNeverRefreshed) {
  B b;
  b.field("a");
  b.eq("a", b.pair(B::add(b.at("id", Side::j), b.at("gid", Side::j))));
  auto l = lower_it(b);
  EXPECT_TRUE(loop_at(l->lp, 0).refresh.empty());
  EXPECT_EQ(loop_at(l->lp, 0).reads_at_j.size(), 3u);  // r, id, gid
}

TEST(Lower, UnchangedFieldIsRefreshedOncePerStep) {
  B b;
  b.field("a");
  b.field("c");
  b.field("m");
  b.field("k");
  b.eq("a", b.pair(b.at("m", Side::j)));
  b.eq("k", B::add(b.name("a"), b.name("a")));
  b.eq("c", b.pair(B::add(b.at("m", Side::j), b.at("k", Side::j))));
  auto l = lower_it(b);
  ASSERT_EQ(shape_of(l->lp), "cells(1:a,k) cells(1:c)");
  EXPECT_EQ(loop_at(l->lp, 1).refresh, std::vector<int>{b.p.find("k")});  // m still fresh
}

TEST(Lower, AllPairsSumHasItsOwnLoopKindAndNoGhosts) {
  B b;
  b.field("f", Shape::vector);
  b.field("m");
  b.field("c");
  b.eq("f", b.pair(b.at("m", Side::j), ast::WithinKind::all));
  b.eq("c", b.pair(b.at("m", Side::j)));  // a cell-list pass: not fused with all-pairs
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "all(1:f) cells(1:c)");
  EXPECT_TRUE(loop_at(l->lp, 0).refresh.empty());
}

TEST(Lower, ReductionEndsTheLoopAndGlobalEquationIsASet) {
  B b;
  b.field("m");
  b.field("e");
  b.var("M");
  b.eq("m", B::add(b.name("m"), B::num(1)));
  b.eq("M", B::reduce("sum", b.name("m")));
  b.eq("e", B::mul(b.name("m"), b.name("M")));
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "plain(0:m) reduce set(M) plain(0:e)");
  EXPECT_EQ(l->lp.reductions.size(), 1u);
}

TEST(Lower, ReductionInsideAFieldEquationIsHoisted) {
  B b;
  b.field("c");
  b.field("d");
  b.eq("d", B::mul(b.name("d"), B::num(2)));
  b.eq("c", B::add(b.name("c"), B::reduce("mean", b.name("d"))));
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "plain(0:d) reduce plain(0:c)");
}

TEST(Lower, PairSumInsideAReductionIsStored) {
  B b;
  b.field("m");
  b.var("E");
  b.eq("E", B::reduce("sum", b.pair(b.at("m", Side::j))));
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "cells(1:) reduce set(E)");
  EXPECT_TRUE(loop_at(l->lp, 0).sums[0].stored);
  ASSERT_EQ(l->lp.sums.size(), 1u);
  EXPECT_TRUE(l->lp.sums.begin()->second.stored);
}

TEST(Lower, PairSumInAGlobalEquationIsAnError) {
  B b;
  b.field("m");
  b.var("E");
  b.eq("E", b.pair(b.at("m", Side::j)));
  auto l = lower_it(b);
  EXPECT_TRUE(l->diags.has_errors());
}

TEST(Lower, HistoryForCorrectorAndVerletV) {
  B b;
  b.field("x");
  b.field("xd");
  b.field("v", Shape::vector);
  b.field("a", Shape::vector);
  {
    std::vector<ast::ExprPtr> args;
    args.push_back(b.name("x"));
    args.push_back(b.name("xd"));
    args.push_back(b.name("dt"));
    b.eq("x", B::call("corrector", std::move(args), b.p.symbols[b.p.find("x")].type));
  }
  {
    std::vector<ast::ExprPtr> args;
    args.push_back(b.name("v"));
    args.push_back(b.name("a"));
    args.push_back(b.name("dt"));
    b.eq("v", B::call("verlet_v", std::move(args), b.p.symbols[b.p.find("v")].type));
  }
  b.eq("a", b.pair(b.at("v", Side::j)));
  auto l = lower_it(b);
  std::vector<int> want = {b.p.find("x"), b.p.find("a")};
  EXPECT_EQ(l->lp.history, want);
  EXPECT_TRUE(loop_at(l->lp, 0).body[0].history);   // x
  EXPECT_FALSE(loop_at(l->lp, 0).body[1].history);  // v
  EXPECT_FALSE(l->diags.has_errors());
}

TEST(Lower, CorrectorOfAnExpressionIsAnError) {
  B b;
  b.field("x");
  std::vector<ast::ExprPtr> args;
  args.push_back(B::add(b.name("x"), B::num(1)));
  args.push_back(B::num(0));
  args.push_back(b.name("dt"));
  b.eq("x", B::call("corrector", std::move(args), b.p.symbols[b.p.find("x")].type));
  auto l = lower_it(b);
  EXPECT_TRUE(l->diags.has_errors());
}

TEST(Lower, RandSitesAreNumberedOnceEach) {
  B b;
  b.field("u");
  b.field("w");
  b.eq("u", B::add(B::rand(0, 1), B::rand(0, 2)));
  b.eq("w", b.pair(B::mul(b.at("u", Side::j), B::rand(-1, 1))));
  auto l = lower_it(b);
  ASSERT_EQ(l->lp.rand_sites.size(), 3u);
  std::vector<int> sites;
  for (const auto& [call, site] : l->lp.rand_sites) sites.push_back(site);
  std::sort(sites.begin(), sites.end());
  EXPECT_EQ(sites, (std::vector<int>{0, 1, 2}));
}

TEST(Lower, GlobalEquationsAndDt) {
  B b;
  b.field("u");
  b.var("T");
  b.eq("u", B::add(b.name("u"), B::num(1)));
  b.eq("T", B::add(b.name("T"), b.name("dt")));
  b.eq("dt", B::mul(b.name("dt"), B::num(1.1)));
  b.eq("u", B::add(b.name("u"), b.name("T")));
  auto l = lower_it(b);
  EXPECT_EQ(shape_of(l->lp), "plain(0:u) set(T) set(dt) plain(0:u)");
  EXPECT_TRUE(l->lp.writes_dt);
  EXPECT_EQ(std::get<lower::GlobalSet>(l->lp.stages[2]).assign.kind, lower::TargetKind::dt);
}

TEST(Lower, LoopsHoldAtMost32Equations) {
  B b;
  b.field("u");
  for (int k = 0; k < 40; ++k) b.eq("u", B::add(b.name("u"), B::num(1)));
  auto l = lower_it(b);
  ASSERT_EQ(l->lp.stages.size(), 2u);
  EXPECT_EQ(loop_at(l->lp, 0).body.size(), 32u);
  EXPECT_EQ(loop_at(l->lp, 1).body.size(), 8u);
}

TEST(Lower, LabelsAreNamesOrLines) {
  B b;
  b.field("u");
  b.eq("u", B::num(1), nullptr, "contact");
  b.eq("u", B::num(2));
  auto l = lower_it(b);
  EXPECT_EQ(loop_at(l->lp, 0).body[0].label, "contact");
  EXPECT_EQ(loop_at(l->lp, 0).body[1].label, "line 11");
}

/// The names of LoopProgram::transient, for readable expectations.
std::string transient_of(const lower::LoopProgram& lp) {
  std::string s;
  for (int f : lp.transient) s += (s.empty() ? "" : " ") + lp.program->symbols[f].name;
  return s;
}

TEST(Lower, TransientFieldsAreAssignedEverywhereBeforeAnyRead) {
  B b;
  for (const char* f : {"m", "F", "M", "v", "c", "k", "a", "w", "q"}) b.field(f);
  b.eq("F", b.pair(b.at("m", Side::j)));        // first access: a full write
  b.eq("M", b.pair(b.at("F", Side::j)));        // reads F after F was written
  b.eq("v", B::add(b.name("v"), b.name("F")));  // reads itself: state
  b.eq("c", B::num(1), b.name("k"));            // only where k holds: state
  b.eq("a", b.name("F"));                       // written first, but ...
  std::vector<ast::ExprPtr> args;
  args.push_back(b.name("v"));
  args.push_back(b.name("a"));
  args.push_back(b.name("dt"));
  b.eq("v", B::call("verlet_v", std::move(args), b.name("v")->type));  // ... its old value is read
  b.eq("q", b.name("w"));  // w read before it is written: state
  b.eq("w", B::num(2));
  auto l = lower_it(b);
  EXPECT_FALSE(l->diags.has_errors());
  EXPECT_EQ(transient_of(l->lp), "F M q");
}

TEST(Lower, AFieldReadAtJBeforeItsAssignmentIsState) {
  B b;
  b.field("m");
  b.field("F");
  b.eq("m", b.pair(b.at("F", Side::j)));  // F's old value at the neighbours
  b.eq("F", B::num(1));
  auto l = lower_it(b);
  EXPECT_EQ(transient_of(l->lp), "m");
}

}  // namespace
}  // namespace naut
