#include <gtest/gtest.h>

#include "diag/diagnostics.hpp"

namespace naut {

TEST(Diagnostics, RendersLocationLineAndCaret) {
  SourceManager sm;
  auto f = sm.add("case.ntl", "dimensions 3\nconst x = 1 +\n");
  Diagnostics d(sm);
  d.error({f, 2, 13, 2, 14}, "expected an expression after '+'");
  EXPECT_TRUE(d.has_errors());
  EXPECT_EQ(d.render(),
            "case.ntl:2:13: error: expected an expression after '+'\n"
            "  const x = 1 +\n"
            "              ^\n");
}

TEST(Diagnostics, CaretCoversRangeAndTabs) {
  SourceManager sm;
  auto f = sm.add("a.ntl", "\tvar abc = 1");
  Diagnostics d(sm);
  d.warning({f, 1, 6, 1, 9}, "unused variable 'abc'");
  EXPECT_EQ(d.render(),
            "a.ntl:1:6: warning: unused variable 'abc'\n"
            "   var abc = 1\n"
            "       ^~~\n");
  EXPECT_FALSE(d.has_errors());
  EXPECT_EQ(d.warning_count(), 1);
}

TEST(Diagnostics, FileLevelErrorAndLimit) {
  SourceManager sm;
  Diagnostics d(sm);
  d.set_error_limit(2);
  d.error_at_file("missing.ntl", "cannot open file");
  d.error({}, "second");
  d.error({}, "third is dropped");
  EXPECT_EQ(d.error_count(), 2);
  EXPECT_EQ(d.render(),
            "missing.ntl: error: cannot open file\n"
            "nautc: error: second\n"
            "nautc: note: too many errors; stopping here\n");
}

}  // namespace naut
